// The validator's messages (JSON pointer + reason), what it refuses to load,
// and mfal's own schemas.
#include "common/errors.hpp"
#include "config/json_file.hpp"
#include "config/schema.hpp"
#include "config/schemas.hpp"

#include <gtest/gtest.h>

#include <iostream>

namespace mfal::config {
namespace {

using nlohmann::json;

std::vector<std::string> messages(const Schema &s, const json &doc) {
  std::vector<std::string> out;
  for (const auto &v : s.violations(doc)) out.push_back(display_pointer(v.pointer) + ": " + v.message);
  return out;
}

const Schema &example() {
  static const Schema s(json::parse(R"({
    "type": "object",
    "required": ["name", "levels"],
    "additionalProperties": false,
    "properties": {
      "name": {"type": "string", "minLength": 2, "pattern": "^[a-z]+$"},
      "levels": {"type": "array", "minItems": 1, "items": {"$ref": "#/definitions/level"}},
      "a/b~c": {"const": 1}
    },
    "definitions": {
      "level": {
        "type": "object",
        "required": ["cost"],
        "properties": {"cost": {"type": "number", "exclusiveMinimum": 0}, "kind": {"enum": ["low", "high"]}}
      }
    }
  })"),
                        "example");
  return s;
}

TEST(Schema, AcceptsAValidDocument) {
  EXPECT_TRUE(example().accepts(json::parse(R"({"name": "ab", "levels": [{"cost": 1, "kind": "low"}]})")));
}

TEST(Schema, ReportsEveryViolationWithItsPointer) {
  const auto doc = json::parse(R"({"name": "A", "levels": [{"cost": 1}, {"cost": 0, "kind": "mid"}, 3],
                                   "extra": true, "a/b~c": 2})");
  EXPECT_EQ(messages(example(), doc),
            (std::vector<std::string>{
                "/a~1b~0c: must be 1 (got 2)",  // properties in name order, pointer escaped
                "/levels/1/cost: must be > 0 (got 0)",
                "/levels/1/kind: must be one of \"low\", \"high\" (got \"mid\")",
                "/levels/2: expected object, got integer",
                "/name: must have at least 2 characters",
                "/name: must match the pattern \"^[a-z]+$\" (got \"A\")",
                "/extra: unknown property (allowed: a/b~c, levels, name)",
            }));
}

TEST(Schema, MissingAndWrongTypeAtTheRoot) {
  EXPECT_EQ(messages(example(), json::object()),
            (std::vector<std::string>{"/name: required property is missing", "/levels: required property is missing"}));
  EXPECT_EQ(messages(example(), json::array()), (std::vector<std::string>{"(root): expected object, got array"}));
}

TEST(Schema, CheckThrowsTheFirstViolationNamingTheFile) {
  try {
    example().check(json::parse(R"({"name": "ab", "levels": []})"), "camp.json");
    FAIL();
  } catch (const InputError &e) {
    EXPECT_STREQ(e.what(), "camp.json: /levels: must have at least 1 items");
  }
}

// Each count bound: a document at the bound passes, one past it is refused
// with the bound's own message (strings count code points: "\u00e9\u00e9" is 2).
TEST(Schema, EveryCountBoundHasItsMessage) {
  struct Row {
    const char *schema, *at_bound, *past, *message;
  };
  const Row rows[] = {
      {R"({"minItems": 2})", "[1, 2]", "[1]", "(root): must have at least 2 items"},
      {R"({"maxItems": 2})", "[1, 2]", "[1, 2, 3]", "(root): must have at most 2 items"},
      {R"({"minProperties": 2})", R"({"a": 1, "b": 2})", R"({"a": 1})", "(root): must have at least 2 properties"},
      {R"({"maxProperties": 2})", R"({"a": 1, "b": 2})", R"({"a": 1, "b": 2, "c": 3})",
       "(root): must have at most 2 properties"},
      {R"({"minLength": 2})", R"("\u00e9\u00e9")", R"("\u00e9")", "(root): must have at least 2 characters"},
      {R"({"maxLength": 2})", R"("\u00e9\u00e9")", R"("abc")", "(root): must have at most 2 characters"},
  };
  for (const Row &r : rows) {
    const Schema s(json::parse(r.schema), "bounds");
    EXPECT_EQ(messages(s, json::parse(r.at_bound)), std::vector<std::string>{}) << r.schema;
    EXPECT_EQ(messages(s, json::parse(r.past)), std::vector<std::string>{r.message}) << r.schema;
  }
}

TEST(Schema, CombinatorsExplainTheirFailure) {
  const Schema s(json::parse(R"({"anyOf": [{"type": "integer"}, {"type": "string", "maxLength": 1}],
                                 "not": {"const": 5}})"),
                 "s");
  EXPECT_EQ(messages(s, "abc"), (std::vector<std::string>{"(root): matches none of the 2 alternatives of anyOf "
                                                          "(closest: (root): must have at most 1 characters)"}));
  EXPECT_EQ(messages(s, 5), (std::vector<std::string>{"(root): must not match the schema under 'not'"}));
  const Schema one(json::parse(R"({"oneOf": [{"minimum": 0}, {"maximum": 10}]})"), "one");
  EXPECT_EQ(messages(one, 5), (std::vector<std::string>{"(root): matches 2 alternatives of oneOf, exactly one is allowed"}));
  EXPECT_TRUE(one.accepts(-3));
}

TEST(Schema, RefusesWhatItCannotEnforce) {
  auto load_error = [](const char *text) -> std::string {
    try {
      Schema(json::parse(text), "s.json");
    } catch (const InputError &e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(load_error(R"({"properties": {"a": {"uniqueItems": true}}})"),
            "s.json: /properties/a: unsupported JSON Schema keyword 'uniqueItems'");
  EXPECT_EQ(load_error(R"({"$ref": "other.json#/x"})"),
            "s.json: /$ref: only local references (\"#\" or \"#/json/pointer\") that resolve are supported");
  EXPECT_EQ(load_error(R"({"items": {"$ref": "#/definitions/missing"}})"),
            "s.json: /items/$ref: only local references (\"#\" or \"#/json/pointer\") that resolve are supported");
  EXPECT_EQ(load_error(R"({"pattern": "("})").rfind("s.json: /pattern: invalid regular expression", 0), 0u);
  EXPECT_EQ(load_error(R"({"type": "float"})"), "s.json: /type: unknown type \"float\"");
  EXPECT_EQ(load_error(R"({"$id": "root", "title": "t", "description": "d", "default": 1})"), "accepted");
}

TEST(Schema, MfalSchemasLoadFromTheirFolder) {
  EXPECT_TRUE(std::filesystem::exists(schema_dir() / "plugin-manifest.schema.json"));
  const Schema &manifest = schema("plugin-manifest");
  EXPECT_EQ(&manifest, &schema("plugin-manifest"));  // cached
  EXPECT_TRUE(manifest.accepts(json::parse(R"({"id": "a", "kind": "controller", "library": "liba.so",
                                               "abi": {"major": 1, "minor": 0}, "description": ""})")));
  EXPECT_FALSE(manifest.accepts(json::parse(R"({"id": "a b", "kind": "controller", "library": "liba.so",
                                                "abi": {"major": 1, "minor": 0}, "description": ""})")));
  // The campaign schema is tested with the campaign loader; here it must load
  // (only supported keywords) and want an object.
  EXPECT_FALSE(schema("campaign").accepts(json::array()));
  EXPECT_THROW(schema("no-such"), RuntimeError);
}

TEST(Schema, EveryManifestInTheRepositoryIsValid) {
  size_t n = 0;
  for (const auto &e : std::filesystem::recursive_directory_iterator(std::filesystem::path(MFAL_SOURCE_DIR) / "plugins")) {
    const std::string name = e.path().filename().string();
    if (name.size() < 12 || name.substr(name.size() - 12) != ".plugin.json") continue;
    ++n;
    try {
      const json manifest = load_json_file(e.path());
      schema("plugin-manifest").check(manifest, e.path().string());
      // A plugin with a config declares it, so the host catches a misspelt key.
      EXPECT_TRUE(!manifest.contains("config") || manifest.contains("config_schema")) << e.path() << ": no config_schema";
    } catch (const InputError &err) {
      ADD_FAILURE() << err.what();
    }
  }
  std::cout << n << " bundled manifests checked\n";
}

}  // namespace
}  // namespace mfal::config
