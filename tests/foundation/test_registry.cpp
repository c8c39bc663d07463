// The registry: search path, recursive scan, duplicate ids, lookups, the
// merge of config overrides and the lazy, cached opening of libraries.
#include "fixtures.hpp"
#include "plugin/registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

namespace mfal::plugin {
namespace {

std::vector<std::string> ids(const Registry &r) {
  std::vector<std::string> out;
  for (const auto &m : r.manifests()) out.push_back(m.id);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Registry, ScansFoldersRecursively) {
  Registry r({std::filesystem::path(MFAL_FIXTURE_DIR) / "good"});
  EXPECT_EQ(ids(r), (std::vector<std::string>{"fx-c-counter", "fx-integrator", "fx-integrator-offset",
                                               "fx-min-signal", "fx-neg-mean", "fx-proportional"}));
  EXPECT_TRUE(r.problems().empty());
}

TEST(Registry, ScanningTheSameFolderTwiceIsNotADuplicate) {
  const auto good = std::filesystem::path(MFAL_FIXTURE_DIR) / "good";
  Registry r({good, good});
  EXPECT_EQ(r.manifests().size(), 6u);
  EXPECT_TRUE(r.problems().empty());
}

TEST(Registry, BrokenManifestsAreProblemsNotFatal) {
  Registry r({std::filesystem::path(MFAL_TESTDATA_DIR) / "foundation" / "manifests"});
  // library-not-found is a valid manifest (the library is opened lazily),
  // and the first of the two twins is registered.
  EXPECT_EQ(ids(r), (std::vector<std::string>{"library-not-found", "twin"}));
  ASSERT_EQ(r.problems().size(), 6u);
  const auto dir = std::filesystem::absolute(std::filesystem::path(MFAL_TESTDATA_DIR) / "foundation" / "manifests")
                       .lexically_normal();
  const std::string dup = r.problems()[0];  // duplicates/ sorts first
  EXPECT_EQ(dup, (dir / "duplicates" / "b.plugin.json").string() + ": /id: duplicate plugin id 'twin', already defined by " +
                     (dir / "duplicates" / "a.plugin.json").string());
}

TEST(Registry, AddManifestRefusesADuplicateNamingBothFiles) {
  Registry r;
  r.add_manifest(test::good_fixture("fx_integrator", "fx-integrator"));
  try {
    r.add_manifest(test::good_fixture("fx_integrator", "fx-integrator"));
    FAIL() << "duplicate accepted";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("duplicate plugin id 'fx-integrator', already defined by"), std::string::npos);
  }
}

// Among many ids only the nearest few are suggested (edit distance).
TEST(Registry, UnknownIdSuggestsTheNearest) {
  Registry r({std::filesystem::path(MFAL_PLUGIN_DIR)});  // the bundled manifests
  try {
    r.find("forrester-hihg", "simulator");
    FAIL();
  } catch (const InputError &e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("unknown simulator 'forrester-hihg'; did you mean 'forrester-high' or 'forrester-low'? (", 0), 0u)
        << what;
    EXPECT_NE(what.find("MFAL_PLUGIN_PATH"), std::string::npos) << what;
  }
}

TEST(Registry, FindNamesWhatIsKnown) {
  Registry r({std::filesystem::path(MFAL_FIXTURE_DIR) / "good"});
  EXPECT_EQ(r.find("fx-neg-mean").kind, "acquisition");
  try {
    r.find("nope", "controller");
    FAIL();
  } catch (const InputError &e) {
    EXPECT_STREQ(e.what(),
                 "unknown controller 'nope'; known: 'fx-proportional' (`mfal plugins list` shows all 1; plugins in "
                 "other folders: list them in the campaign's \"plugins\" or in MFAL_PLUGIN_PATH)");
  }
  try {
    r.find("fx-neg-mean", "simulator");
    FAIL();
  } catch (const InputError &e) {
    EXPECT_STREQ(e.what(), "plugin 'fx-neg-mean' is an acquisition, not a simulator");
  }
}

TEST(Registry, MergedConfigIsAnRfc7386MergePatch) {
  Manifest m;
  m.id = "x";
  m.config = {{"a", 1}, {"b", {{"c", 2}, {"d", 3}}}, {"e", 4}};
  const auto merged = Registry::merged_config(m, {{"b", {{"c", nullptr}, {"f", 5}}}, {"e", "x"}});
  EXPECT_EQ(merged, (nlohmann::json{{"a", 1}, {"b", {{"d", 3}, {"f", 5}}}, {"e", "x"}}));
  EXPECT_EQ(Registry::merged_config(m, nullptr), m.config);
}

TEST(Registry, LibrariesAreOpenedOnceAndOnlyWhenNeeded) {
  Registry r({std::filesystem::path(MFAL_TESTDATA_DIR) / "foundation" / "manifests",
              std::filesystem::path(MFAL_FIXTURE_DIR) / "good"});
  // Listing never opened library-not-found's (missing) library.
  const auto a = r.library(r.find("fx-integrator"));
  EXPECT_EQ(a, r.library(r.find("fx-integrator")));
  EXPECT_NE(a, r.library(r.find("fx-integrator-offset")));  // same .so, its own manifest
  EXPECT_THROW(r.library(r.find("library-not-found")), InputError);
}

TEST(Registry, DefaultSearchPathIsRelativeToTheExecutableThenTheEnvironment) {
  setenv("MFAL_PLUGIN_PATH", "/a:/b/c::", 1);
  const auto path = Registry::default_search_path();
  unsetenv("MFAL_PLUGIN_PATH");
  const auto bin = std::filesystem::read_symlink("/proc/self/exe").parent_path();
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[0], (bin / ".." / "plugins").lexically_normal());
  EXPECT_EQ(path[1], (bin / ".." / "lib" / "mfal" / "plugins").lexically_normal());
  EXPECT_EQ(path[2], "/a");
  EXPECT_EQ(path[3], "/b/c");
  EXPECT_EQ(Registry::default_search_path().size(), 2u);
}

}  // namespace
}  // namespace mfal::plugin
