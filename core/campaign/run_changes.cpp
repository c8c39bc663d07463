#include "campaign/run_changes.hpp"

#include <optional>
#include <sstream>

namespace mfal::campaign {

using nlohmann::json;

namespace {

struct Leaf {
  std::vector<std::string> path;  // tokens into run_inputs
  std::optional<json> was, now;   // nullopt: absent
};

void diff(const json *a, const json *b, std::vector<std::string> &path, std::vector<Leaf> &out) {
  if (a && b && *a == *b) return;
  if (a && b && a->is_object() && b->is_object()) {
    json keys = json::object();  // the union, sorted
    for (const auto &[k, v] : a->items()) keys[k] = true;
    for (const auto &[k, v] : b->items()) keys[k] = true;
    for (const auto &[k, v] : keys.items()) {
      path.push_back(k);
      diff(a->contains(k) ? &a->at(k) : nullptr, b->contains(k) ? &b->at(k) : nullptr, path, out);
      path.pop_back();
    }
    return;
  }
  if (a && b && a->is_array() && b->is_array() && a->size() == b->size()) {
    for (size_t i = 0; i < a->size(); ++i) {
      path.push_back(std::to_string(i));
      diff(&a->at(i), &b->at(i), path, out);
      path.pop_back();
    }
    return;
  }
  out.push_back({path, a ? std::optional<json>(*a) : std::nullopt, b ? std::optional<json>(*b) : std::nullopt});
}

std::string escaped(const std::string &token) {
  std::string out;
  for (char ch : token) out += ch == '~' ? "~0" : ch == '/' ? "~1" : std::string(1, ch);
  return out;
}

std::string joined(std::vector<std::string>::const_iterator from, std::vector<std::string>::const_iterator to) {
  std::string out;
  for (auto it = from; it != to; ++it) out += "/" + escaped(*it);
  return out;
}

// The parameter at position `index` of /space/params in either document.
std::string param_name(const json &recorded, const json &current, const std::string &index) {
  const size_t k = std::stoul(index);
  for (const json *doc : {&current, &recorded}) {
    const json &params = doc->at("space").at("params");
    if (k < params.size()) return params.at(k).at("name").get<std::string>();
  }
  return index;
}

// run_inputs' layout mapped onto the campaign file's.
std::string campaign_pointer(const std::vector<std::string> &p, const json &recorded, const json &current,
                             const std::string &method_pointer) {
  auto is = [&](std::initializer_list<const char *> prefix) {
    if (p.size() < prefix.size()) return false;
    size_t i = 0;
    for (const char *t : prefix)
      if (p[i++] != t) return false;
    return true;
  };
  if (is({"method"})) return method_pointer + joined(p.begin() + 1, p.end());
  if (is({"system", "specification", "config", "formula"})) return "/system/specification/formula";
  if (is({"system", "levels"}) && p.size() == 4 && p[3] == "simulator") return joined(p.begin(), p.begin() + 3);
  if (is({"system", "controller", "id"})) return "/system/controller";
  if (is({"space", "params"}) && p.size() >= 3) {
    if (p.size() == 3 || p[3] == "name") return "/space/params";  // a parameter added, removed or renamed
    return "/space/params/" + escaped(param_name(recorded, current, p[2])) + joined(p.begin() + 3, p.end());
  }
  return joined(p.begin(), p.end());
}

bool grew(const Leaf &l) {
  if (l.path.size() != 2 || l.path[0] != "budget" || !l.was || !l.was->is_number()) return false;
  const std::string &key = l.path[1];
  if (key == "iterations") return l.now && l.now->is_number() && l.now->get<double>() > l.was->get<double>();
  if (key == "cost" || key == "total_cost")  // lifted (null, or absent for total_cost) or raised
    return !l.now || l.now->is_null() || (l.now->is_number() && l.now->get<double>() > l.was->get<double>());
  return false;
}

std::string shown(const std::optional<json> &v) {
  if (!v) return "absent";
  std::string text = v->dump();
  if (text.size() > 80) text = text.substr(0, 77) + "...";
  return text;
}

}  // namespace

std::vector<InputChange> input_changes(const json &recorded, const json &current, const std::string &method_pointer) {
  std::vector<Leaf> leaves;
  std::vector<std::string> path;
  diff(&recorded, &current, path, leaves);
  std::vector<InputChange> out;
  for (const auto &l : leaves)
    out.push_back({campaign_pointer(l.path, recorded, current, method_pointer), shown(l.was), shown(l.now), grew(l)});
  return out;
}

bool only_budgets_grew(const std::vector<InputChange> &changes) {
  for (const auto &c : changes)
    if (!c.budget_growth) return false;
  return !changes.empty();
}

std::string describe(const std::vector<InputChange> &changes, const std::string &campaign_file) {
  std::ostringstream os;
  for (const auto &c : changes) {
    os << "  " << campaign_file << ":" << c.pointer << ": was " << c.was << ", now " << c.now;
    if (c.pointer.rfind("/budget/", 0) == 0) os << (c.budget_growth ? " (a larger budget)" : " (a smaller budget)");
    os << "\n";
  }
  return os.str();
}

}  // namespace mfal::campaign
