// The results folder's files: written through unpredictable temporary names
// (a planted symlink redirects nothing), a journal whose header never made
// it to disk does not block --resume, and the replay command survives the
// shell.
#include "campaign/journal.hpp"
#include "campaign/results.hpp"
#include "common/errors.hpp"
#include "plugin/manifest.hpp"
#include "scratch.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <csignal>

#include <sys/resource.h>
#include <unistd.h>

namespace mfal::campaign {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string &name) { return test::scratch_dir("reliability-" + name); }

std::string read(const fs::path &file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AtomicWrite, PlantedSymlinkAtTheOldTemporaryNameRedirectsNothing) {
  const auto dir = scratch("symlink");
  const auto victim = dir / "victim.txt";
  std::ofstream(victim) << "precious";
  fs::create_symlink(victim, dir / "summary.json.tmp");
  write_file_atomic(dir / "summary.json", "{}\n");
  EXPECT_EQ(read(victim), "precious");
  EXPECT_EQ(read(dir / "summary.json"), "{}\n");
  // Nothing else is left behind: the planted link and the two files.
  size_t entries = 0;
  for ([[maybe_unused]] const auto &e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 3u);
  fs::remove_all(dir);
}

TEST(AtomicWrite, SymlinkAtTheTargetIsReplacedNotFollowed) {
  const auto dir = scratch("target-link");
  const auto victim = dir / "victim.txt";
  std::ofstream(victim) << "precious";
  fs::create_symlink(victim, dir / "report.html");
  write_file_atomic(dir / "report.html", "<html>");
  EXPECT_EQ(read(victim), "precious");
  EXPECT_FALSE(fs::is_symlink(dir / "report.html"));
  EXPECT_EQ(read(dir / "report.html"), "<html>");
  fs::remove_all(dir);
}

TEST(AtomicWrite, UnwritableFolderIsARuntimeErrorNamingTheFile) {
  try {
    write_file_atomic("/proc/mfal-no-such/summary.json", "{}");
    FAIL();
  } catch (const RuntimeError &e) {
    EXPECT_NE(std::string(e.what()).find("/proc/mfal-no-such/summary.json"), std::string::npos) << e.what();
  }
}

TEST(Journal, FileWithoutACompleteHeaderReadsAsEmpty) {
  const auto dir = scratch("empty-journal");
  for (const std::string text : {"", "{\"type\":\"header\",\"ha"}) {
    std::ofstream(dir / "journal.jsonl", std::ios::trunc) << text;
    const JournalContents j = read_journal(dir / "journal.jsonl");
    EXPECT_TRUE(j.header.is_null());
    EXPECT_EQ(j.valid_bytes, 0u);
    EXPECT_TRUE(j.evaluations.empty());
  }
  // One complete line that is not a header is still corrupt.
  std::ofstream(dir / "journal.jsonl", std::ios::trunc) << "{\"type\":\"evaluation\"}\n";
  EXPECT_THROW(read_journal(dir / "journal.jsonl"), InputError);
  fs::remove_all(dir);
}

TEST(Journal, FailedHeaderWriteLeavesNoJournalBehind) {
  // A file size limit of 0 makes the header's write fail as a full disk
  // does (EFBIG instead of ENOSPC). In this process, not a forked child (a
  // fork of a test with other threads can hang): only the soft limit is
  // lowered, SIGXFSZ ignored meanwhile, and both are restored.
  const auto dir = scratch("full-disk");
  const auto file = dir / "journal.jsonl";
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  const rlimit none{0, old.rlim_max};
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &none), 0);
  bool refused = false;
  try {
    JournalWriter w(file, nlohmann::json{{"hash", "h"}});
  } catch (const RuntimeError &) {
    refused = true;
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(refused) << "the write was not refused";
  EXPECT_FALSE(fs::exists(file)) << "a headerless journal was left behind";
  fs::remove_all(dir);
}

TEST(Manifest, AbiVersionBeyondRangeIsRefusedNotWrapped) {
  const auto dir = scratch("abi-range");
  std::ofstream(dir / "x.plugin.json") << R"({"id": "x", "kind": "simulator", "library": "libx.so",
    "abi": {"major": 1099511627776, "minor": 0}, "description": "d", "fidelity": 0, "cost": 1})";
  try {
    plugin::load_manifest(dir / "x.plugin.json");
    FAIL() << "accepted abi.major 2^40";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("/abi/major"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mfal::campaign
