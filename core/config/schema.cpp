#include "config/schema.hpp"

#include "common/errors.hpp"
#include "common/nearest.hpp"
#include "config/json_file.hpp"

#include <cctype>
#include <cmath>
#include <set>

namespace mfal::config {
namespace {

using nlohmann::json;

std::string escape_token(const std::string &key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}
std::string child(const std::string &pointer, const std::string &key) { return pointer + "/" + escape_token(key); }
std::string child(const std::string &pointer, size_t index) { return pointer + "/" + std::to_string(index); }

bool is_integral(const json &v) {
  if (v.is_number_integer()) return true;
  if (!v.is_number_float()) return false;
  const double d = v.get<double>();
  return std::isfinite(d) && std::floor(d) == d;
}

bool has_type(const json &v, const std::string &type) {
  if (type == "null") return v.is_null();
  if (type == "boolean") return v.is_boolean();
  if (type == "object") return v.is_object();
  if (type == "array") return v.is_array();
  if (type == "string") return v.is_string();
  if (type == "number") return v.is_number();
  if (type == "integer") return is_integral(v);
  return false;
}

std::string type_name(const json &v) {
  if (v.is_number_integer()) return "integer";
  if (v.is_number()) return "number";
  return v.type_name();  // null, boolean, string, array, object
}

// Length in Unicode code points (what minLength/maxLength count).
size_t code_points(const std::string &s) {
  size_t n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}

// A count's bounds (minItems/maxItems, minProperties/maxProperties,
// minLength/maxLength on `counted`): a violation for each it breaks;
// whether it is over the maximum.
bool check_count(const json &s, size_t n, const char *min_key, const char *max_key, const char *counted,
                 const std::string &at, std::vector<SchemaViolation> &out) {
  if (auto m = s.find(min_key); m != s.end() && n < m->get<double>())
    out.push_back({at, "must have at least " + m->dump() + " " + counted});
  if (auto m = s.find(max_key); m != s.end() && n > m->get<double>()) {
    out.push_back({at, "must have at most " + m->dump() + " " + counted});
    return true;
  }
  return false;
}

std::string short_dump(const json &v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

std::string percent_decode(const std::string &s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// The target of a local $ref, or nullptr if it does not resolve.
const json *resolve(const json &root, const std::string &ref) {
  if (ref == "#") return &root;
  if (ref.rfind("#/", 0) != 0) return nullptr;
  try {
    const json::json_pointer pointer(percent_decode(ref.substr(1)));
    return root.contains(pointer) ? &root.at(pointer) : nullptr;
  } catch (const json::exception &) {
    return nullptr;
  }
}

const std::set<std::string> &annotations() {
  static const std::set<std::string> a = {"$schema", "$comment", "title", "description", "default", "examples"};
  return a;
}
const std::set<std::string> &keywords() {
  static const std::set<std::string> k = {
      "type", "enum", "const", "properties", "required", "additionalProperties", "minProperties",
      "maxProperties", "items", "minItems", "maxItems", "minLength", "maxLength", "pattern", "minimum",
      "maximum", "exclusiveMinimum", "exclusiveMaximum", "allOf", "anyOf", "oneOf", "not", "if", "then",
      "else", "$ref", "definitions", "$defs"};
  return k;
}

// Load-time check: every keyword supported, every $ref resolvable, every
// pattern compiles.
class SchemaWalker {
 public:
  SchemaWalker(const json &root, const std::string &name, std::map<std::string, std::regex> &patterns)
      : root_(root), name_(name), patterns_(patterns) {}

  void walk(const json &s, const std::string &at, bool is_root) {
    if (s.is_boolean()) return;
    if (!s.is_object()) fail(at, "a schema must be an object or a boolean");
    for (const auto &[key, value] : s.items()) {
      if (annotations().count(key) || (is_root && key == "$id")) continue;
      if (!keywords().count(key)) fail(at, "unsupported JSON Schema keyword '" + key + "'");
      const std::string here = child(at, key);
      if (key == "properties" || key == "definitions" || key == "$defs") {
        if (!value.is_object()) fail(here, "must be an object of schemas");
        for (const auto &[name, sub] : value.items()) walk(sub, child(here, name), false);
      } else if (key == "additionalProperties" || key == "not" || key == "if" || key == "then" || key == "else") {
        walk(value, here, false);
      } else if (key == "items") {
        if (value.is_array())
          for (size_t i = 0; i < value.size(); ++i) walk(value[i], child(here, i), false);
        else
          walk(value, here, false);
      } else if (key == "allOf" || key == "anyOf" || key == "oneOf") {
        if (!value.is_array() || value.empty()) fail(here, "must be a non-empty array of schemas");
        for (size_t i = 0; i < value.size(); ++i) walk(value[i], child(here, i), false);
      } else if (key == "$ref") {
        if (!value.is_string() || !resolve(root_, value.get<std::string>()))
          fail(here, "only local references (\"#\" or \"#/json/pointer\") that resolve are supported");
      } else if (key == "pattern") {
        if (!value.is_string()) fail(here, "must be a string");
        try {
          patterns_.emplace(value.get<std::string>(), std::regex(value.get<std::string>(), std::regex::ECMAScript));
        } catch (const std::regex_error &e) {
          fail(here, std::string("invalid regular expression: ") + e.what());
        }
      } else if (key == "required") {
        if (!value.is_array()) fail(here, "must be an array of strings");
        for (const auto &r : value)
          if (!r.is_string()) fail(here, "must be an array of strings");
      } else if (key == "type") {
        const json types = value.is_array() ? value : json::array({value});
        static const std::set<std::string> known = {"null", "boolean", "object", "array", "string", "number", "integer"};
        for (const auto &t : types)
          if (!t.is_string() || !known.count(t.get<std::string>()))
            fail(here, "unknown type " + short_dump(t));
      } else if (key == "enum") {
        if (!value.is_array()) fail(here, "must be an array");
      } else if (key != "const") {
        if (!value.is_number()) fail(here, "must be a number");
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string &at, const std::string &message) const {
    throw InputError(name_ + ": " + display_pointer(at) + ": " + message);
  }
  const json &root_;
  const std::string &name_;
  std::map<std::string, std::regex> &patterns_;
};

class Validator {
 public:
  Validator(const json &root, const std::map<std::string, std::regex> &patterns) : root_(root), patterns_(patterns) {}

  void validate(const json &s, const json &doc, const std::string &at, std::vector<SchemaViolation> &out,
                int depth = 0) const {
    if (depth > 256) {
      out.push_back({at, "schema references nest too deeply"});
      return;
    }
    if (s.is_boolean()) {
      if (!s.get<bool>()) out.push_back({at, "no value is allowed here"});
      return;
    }
    if (auto ref = s.find("$ref"); ref != s.end()) {  // draft-07: siblings of $ref are ignored
      validate(*resolve(root_, ref->get<std::string>()), doc, at, out, depth + 1);
      return;
    }
    if (auto t = s.find("type"); t != s.end()) {
      const json types = t->is_array() ? *t : json::array({*t});
      bool ok = false;
      std::string expected;
      for (const auto &type : types) {
        ok = ok || has_type(doc, type.get<std::string>());
        expected += (expected.empty() ? "" : " or ") + type.get<std::string>();
      }
      if (!ok) {
        out.push_back({at, "expected " + expected + ", got " + type_name(doc)});
        return;  // the other keywords would only repeat the mismatch
      }
    }
    if (auto e = s.find("enum"); e != s.end()) {
      bool ok = false;
      std::string allowed;
      for (const auto &v : *e) {
        ok = ok || v == doc;
        allowed += (allowed.empty() ? "" : ", ") + v.dump();
      }
      if (!ok) out.push_back({at, "must be one of " + allowed + " (got " + short_dump(doc) + ")"});
    }
    if (auto c = s.find("const"); c != s.end() && *c != doc)
      out.push_back({at, "must be " + short_dump(*c) + " (got " + short_dump(doc) + ")"});
    if (doc.is_number()) numbers(s, doc, at, out);
    if (doc.is_string()) strings(s, doc.get_ref<const std::string &>(), at, out);
    if (doc.is_object()) objects(s, doc, at, out, depth);
    if (doc.is_array()) arrays(s, doc, at, out, depth);
    combinators(s, doc, at, out, depth);
  }

 private:
  static void numbers(const json &s, const json &doc, const std::string &at, std::vector<SchemaViolation> &out) {
    const double x = doc.get<double>();
    auto bound = [&](const char *key, auto violates, const char *relation) {
      if (auto b = s.find(key); b != s.end() && violates(x, b->template get<double>()))
        out.push_back({at, std::string("must be ") + relation + " " + b->dump() + " (got " + doc.dump() + ")"});
    };
    bound("minimum", [](double v, double b) { return v < b; }, ">=");
    bound("maximum", [](double v, double b) { return v > b; }, "<=");
    bound("exclusiveMinimum", [](double v, double b) { return v <= b; }, ">");
    bound("exclusiveMaximum", [](double v, double b) { return v >= b; }, "<");
  }

  void strings(const json &s, const std::string &str, const std::string &at, std::vector<SchemaViolation> &out) const {
    const size_t n = code_points(str);
    const bool too_long = check_count(s, n, "minLength", "maxLength", "characters", at, out);
    if (auto p = s.find("pattern"); p != s.end() && !too_long) {
      // std::regex's matcher recurses once per character: a long enough
      // string overflows the stack, so none reaches it.
      if (str.size() > kMaxPatternSubject) {
        out.push_back({at, "is " + std::to_string(n) + " characters long, too long to match the pattern " + p->dump() +
                               " (at most " + std::to_string(kMaxPatternSubject) + " bytes are matched)"});
        return;
      }
      const std::regex &re = patterns_.at(p->get<std::string>());
      if (!std::regex_search(str, re))
        out.push_back({at, "must match the pattern " + p->dump() + " (got " + json(str).dump() + ")"});
    }
  }

  void objects(const json &s, const json &doc, const std::string &at, std::vector<SchemaViolation> &out,
               int depth) const {
    if (auto r = s.find("required"); r != s.end())
      for (const auto &name : *r)
        if (!doc.contains(name.get<std::string>()))
          out.push_back({child(at, name.get<std::string>()), "required property is missing"});
    const auto props = s.find("properties");
    if (props != s.end())
      for (const auto &[name, sub] : props->items())
        if (auto v = doc.find(name); v != doc.end()) validate(sub, *v, child(at, name), out, depth + 1);
    if (auto extra = s.find("additionalProperties"); extra != s.end()) {
      for (const auto &[name, value] : doc.items()) {
        if (props != s.end() && props->contains(name)) continue;
        if (extra->is_boolean() && !extra->get<bool>()) {
          std::string allowed;
          std::vector<std::string> known;
          if (props != s.end())
            for (const auto &p : props->items()) {
              allowed += (allowed.empty() ? "" : ", ") + p.key();
              known.push_back(p.key());
            }
          const auto near = nearest(name, known);
          out.push_back({child(at, name), "unknown property" + (near ? "; did you mean '" + *near + "'?" : "") +
                                              (allowed.empty() ? "" : " (allowed: " + allowed + ")")});
        } else {
          validate(*extra, value, child(at, name), out, depth + 1);
        }
      }
    }
    check_count(s, doc.size(), "minProperties", "maxProperties", "properties", at, out);
  }

  void arrays(const json &s, const json &doc, const std::string &at, std::vector<SchemaViolation> &out,
              int depth) const {
    if (auto items = s.find("items"); items != s.end()) {
      const size_t n = items->is_array() ? std::min(items->size(), doc.size()) : doc.size();
      for (size_t i = 0; i < n; ++i)
        validate(items->is_array() ? (*items)[i] : *items, doc[i], child(at, i), out, depth + 1);
    }
    check_count(s, doc.size(), "minItems", "maxItems", "items", at, out);
  }

  void combinators(const json &s, const json &doc, const std::string &at, std::vector<SchemaViolation> &out,
                   int depth) const {
    if (auto all = s.find("allOf"); all != s.end())
      for (const auto &sub : *all) validate(sub, doc, at, out, depth + 1);
    for (const char *key : {"anyOf", "oneOf"}) {
      auto alts = s.find(key);
      if (alts == s.end()) continue;
      size_t matches = 0;
      std::vector<SchemaViolation> closest;
      // The closest alternative: one whose type fits the value, then the one
      // with the fewest violations.
      auto distance = [&](const std::vector<SchemaViolation> &v) {
        const bool type_mismatch = v.front().pointer == at && v.front().message.rfind("expected ", 0) == 0;
        return v.size() + (type_mismatch ? 1000000u : 0u);
      };
      for (const auto &sub : *alts) {
        std::vector<SchemaViolation> v;
        validate(sub, doc, at, v, depth + 1);
        if (v.empty()) ++matches;
        else if (closest.empty() || distance(v) < distance(closest)) closest = v;
      }
      if (matches == 0)
        out.push_back({at, "matches none of the " + std::to_string(alts->size()) + " alternatives of " + key +
                               " (closest: " + display_pointer(closest.front().pointer) + ": " +
                               closest.front().message + ")"});
      else if (matches > 1 && std::string(key) == "oneOf")
        out.push_back({at, "matches " + std::to_string(matches) + " alternatives of oneOf, exactly one is allowed"});
    }
    if (auto n = s.find("not"); n != s.end()) {
      std::vector<SchemaViolation> v;
      validate(*n, doc, at, v, depth + 1);
      if (v.empty()) out.push_back({at, "must not match the schema under 'not'"});
    }
    if (auto cond = s.find("if"); cond != s.end()) {
      std::vector<SchemaViolation> v;
      validate(*cond, doc, at, v, depth + 1);
      const char *branch = v.empty() ? "then" : "else";
      if (auto b = s.find(branch); b != s.end()) validate(*b, doc, at, out, depth + 1);
    }
  }

  const json &root_;
  const std::map<std::string, std::regex> &patterns_;
};

}  // namespace

std::string display_pointer(const std::string &pointer) { return pointer.empty() ? "(root)" : pointer; }

Schema::Schema(nlohmann::json schema, std::string name) : root_(std::move(schema)), name_(std::move(name)) {
  auto patterns = std::make_shared<std::map<std::string, std::regex>>();
  SchemaWalker(root_, name_, *patterns).walk(root_, "", true);
  patterns_ = std::move(patterns);
}

Schema Schema::load(const std::filesystem::path &file) { return Schema(load_json_file(file), file.string()); }

std::vector<SchemaViolation> Schema::violations(const nlohmann::json &document) const {
  std::vector<SchemaViolation> out;
  Validator(root_, *patterns_).validate(root_, document, "", out);
  return out;
}

void Schema::check(const nlohmann::json &document, const std::string &where) const {
  const auto v = violations(document);
  if (!v.empty()) throw InputError(where + ": " + display_pointer(v.front().pointer) + ": " + v.front().message);
}

}  // namespace mfal::config
