// The report's SVG charts parsed back for the tests: every <svg> of an HTML
// fragment, each as its elements in document order.
#pragma once

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace mfal::test {

struct SvgElement {
  std::string name;
  boost::property_tree::ptree node;
  std::string attr(const std::string &a) const { return node.get<std::string>("<xmlattr>." + a, ""); }
  double num(const std::string &a) const { return std::stod(attr(a)); }
};

inline void flatten(const boost::property_tree::ptree &tree, std::vector<SvgElement> &out) {
  for (const auto &[name, child] : tree) {
    if (name == "<xmlattr>" || name == "<xmlcomment>") continue;
    out.push_back({name, child});
    flatten(child, out);
  }
}

// Throws when `html` is not well-formed XML.
inline std::vector<std::vector<SvgElement>> svgs_of(const std::string &html) {
  std::istringstream in("<root>" + html + "</root>");
  boost::property_tree::ptree tree;
  boost::property_tree::read_xml(in, tree);
  std::vector<SvgElement> all;
  flatten(tree, all);
  std::vector<std::vector<SvgElement>> out;
  for (const auto &e : all)
    if (e.name == "svg") {
      out.emplace_back();
      flatten(e.node, out.back());
    }
  return out;
}

}  // namespace mfal::test
