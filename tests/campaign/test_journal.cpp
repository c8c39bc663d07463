// The journal: what is written reads back bit for bit, a torn last line
// (a kill in the middle of a write) is dropped and cut on resume, a corrupt
// line elsewhere is an error naming the file and the line.
#include "campaign/journal.hpp"
#include "common/errors.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mfal::campaign {
namespace {

Evaluation sample(size_t index) {
  Evaluation e;
  e.index = index;
  e.request.phase = index == 0 ? Phase::initial : Phase::search;
  e.request.iteration = static_cast<int>(index);
  e.request.level = static_cast<uint32_t>(index % 2);
  e.request.x = {0.1 * static_cast<double>(index) + 1.0 / 3.0, -std::sqrt(2.0)};
  e.request.seed = 0xfedcba9876543210ULL + index;
  if (index == 2) e.request.confirms = 1;
  e.result.robustness = std::exp(-static_cast<double>(index)) - 0.5;
  e.result.predicates = {e.result.robustness, 1e-300};
  e.result.steps = 400 + index;
  e.result.cost = 5;
  e.result.wall_time = 0.25;
  return e;
}

TEST(Journal, RoundTripsBitForBitAndCutsATornLine) {
  const auto file = test::scratch_dir("journal") / "journal.jsonl";
  {
    JournalWriter w(file, nlohmann::json{{"hash", "abc"}, {"seed", 3}});
    for (size_t i = 0; i < 3; ++i) w.append(sample(i));
  }
  EXPECT_THROW(JournalWriter(file, nlohmann::json::object()), RuntimeError);  // never overwrites
  auto j = read_journal(file);
  EXPECT_EQ(j.header.at("hash"), "abc");
  ASSERT_EQ(j.evaluations.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const Evaluation e = sample(i);
    EXPECT_EQ(j.evaluations[i].request.x, e.request.x);
    EXPECT_EQ(j.evaluations[i].request.seed, e.request.seed);
    EXPECT_EQ(j.evaluations[i].request.confirms, e.request.confirms);
    EXPECT_EQ(j.evaluations[i].result.robustness, e.result.robustness);
    EXPECT_EQ(j.evaluations[i].result.predicates, e.result.predicates);
  }
  const uint64_t size = std::filesystem::file_size(file);
  EXPECT_EQ(j.valid_bytes, size);
  test::write_text(file, test::read_text(file) + R"({"type":"evaluation","ind)");
  j = read_journal(file);
  EXPECT_EQ(j.evaluations.size(), 3u);
  EXPECT_EQ(j.valid_bytes, size);
  {
    JournalWriter w(file, j.valid_bytes);
    w.append(sample(3));
  }
  j = read_journal(file);
  ASSERT_EQ(j.evaluations.size(), 4u);
  EXPECT_EQ(j.evaluations[3].result.steps, 403u);
}

TEST(Journal, CorruptLinesNameFileAndLine) {
  const auto dir = test::scratch_dir("journal-bad");
  {
    JournalWriter w(dir / "j.jsonl", nlohmann::json{{"hash", "h"}});
    w.append(sample(0));
    w.append(sample(1));
  }
  std::string text = test::read_text(dir / "j.jsonl");
  const size_t second = text.find('\n') + 1;
  text.replace(second, 1, "[");
  test::write_text(dir / "k.jsonl", text);
  try {
    read_journal(dir / "k.jsonl");
    FAIL() << "no error";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("k.jsonl:2: corrupt journal line"), std::string::npos) << e.what();
  }
  // A phase the engine never writes is corrupt too (phases are an enum past the reader).
  text = test::read_text(dir / "j.jsonl");
  const size_t phase = text.find("\"search\"");
  ASSERT_NE(phase, std::string::npos);
  test::write_text(dir / "p.jsonl", text.replace(phase, 8, "\"probe\""));
  try {
    read_journal(dir / "p.jsonl");
    FAIL() << "no error";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("p.jsonl:3: corrupt journal line: unknown phase 'probe'"), std::string::npos)
        << e.what();
  }
  // An evaluation missing in the middle with no request line saying it was
  // in flight (a lost line) is refused too.
  text = test::read_text(dir / "j.jsonl");
  const size_t third = text.find('\n', second) + 1;
  test::write_text(dir / "m.jsonl", text.substr(0, second) + text.substr(third));
  EXPECT_THROW(read_journal(dir / "m.jsonl"), InputError);
  // An empty file holds nothing acknowledged: it reads as empty (a full disk
  // must not block --resume), not as corrupt.
  test::write_text(dir / "n.jsonl", "");
  EXPECT_TRUE(read_journal(dir / "n.jsonl").header.is_null());
}

}  // namespace
}  // namespace mfal::campaign
