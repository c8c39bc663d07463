// The journal: what is written reads back bit for bit, a torn last line
// (a kill in the middle of a write) is dropped and cut on resume, a corrupt
// line elsewhere is an error naming the file and the line, and so is a line
// changed in place that still parses (its checksum); a journal written
// before checksums still reads.
#include "campaign/journal.hpp"
#include "common/errors.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include "common/crc32.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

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
  if (index == 1) e.request.level_scales = {model::LevelScale::linear, model::LevelScale::constant};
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
    EXPECT_EQ(j.evaluations[i].request.level_scales, e.request.level_scales);
    EXPECT_EQ(j.evaluations[i].result.robustness, e.result.robustness);
    EXPECT_EQ(j.evaluations[i].result.predicates, e.result.predicates);
  }
  // The forms "auto" kept, only where there are any.
  const std::string text = test::read_text(file);
  EXPECT_NE(text.find(R"("level_scale":["linear","constant"])"), std::string::npos);
  EXPECT_EQ(text.find("level_scale"), text.rfind("level_scale"));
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
  // A phase the engine never writes is corrupt too (phases are an enum past
  // the reader), even on a line whose checksum was made to match.
  text = test::read_text(dir / "j.jsonl");
  const size_t third_line = text.find('\n', second) + 1;
  nlohmann::json edited = nlohmann::json::parse(text.substr(third_line, text.find('\n', third_line) - third_line));
  ASSERT_EQ(edited.at("phase"), "search");
  edited["phase"] = "probe";
  edited.erase("crc");
  test::write_text(dir / "p.jsonl", text.substr(0, third_line) + journal_line(edited) + "\n");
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

// The lines of a journal file (without their newlines).
std::vector<std::string> lines_of(const std::filesystem::path &file) {
  std::vector<std::string> lines;
  std::istringstream in(test::read_text(file));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joined(const std::vector<std::string> &lines) {
  std::string text;
  for (const auto &l : lines) text += l + "\n";
  return text;
}

TEST(Journal, EveryLineEndsInTheCrc32OfTheRest) {
  const auto file = test::scratch_dir("journal-crc") / "j.jsonl";
  {
    JournalWriter w(file, nlohmann::json{{"hash", "h"}});
    w.append(sample(0));
  }
  const auto lines = lines_of(file);
  ASSERT_EQ(lines.size(), 2u);
  const auto header = nlohmann::json::parse(lines[0]);
  EXPECT_EQ(header.at("journal_format"), kJournalFormat);
  // The CRC is the standard CRC-32: its published check value.
  EXPECT_EQ(crc32("123456789"), 0xcbf43926u);
  for (const auto &line : lines) {
    const size_t at = line.rfind(",\"crc\":\"");
    ASSERT_NE(at, std::string::npos) << line;
    const std::string body = line.substr(0, at) + "}";
    char hex[9];
    std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(crc32(body)));
    EXPECT_EQ(line.substr(at), std::string(",\"crc\":\"") + hex + "\"}") << line;
    // The line without the checksum is the JSON that was meant.
    auto parsed = nlohmann::json::parse(line);
    parsed.erase("crc");
    EXPECT_EQ(parsed, nlohmann::json::parse(body));
  }
}

TEST(Journal, ALineChangedInPlaceIsCorruptByItsChecksum) {
  const auto dir = test::scratch_dir("journal-flip");
  {
    JournalWriter w(dir / "j.jsonl", nlohmann::json{{"hash", "h"}});
    for (size_t i = 0; i < 3; ++i) w.append(sample(i));
  }
  const auto lines = lines_of(dir / "j.jsonl");
  ASSERT_EQ(lines.size(), 4u);
  // One digit of the robustness flipped, on a middle line and on the last
  // complete one: still valid JSON, still a plausible value.
  for (const size_t line : {size_t{2}, size_t{3}}) {
    auto edited = lines;
    const std::string key = "\"robustness\":";
    const size_t digit = edited[line].find(key) + key.size() + 3;
    ASSERT_TRUE(std::isdigit(static_cast<unsigned char>(edited[line][digit]))) << edited[line];
    edited[line][digit] = edited[line][digit] == '7' ? '8' : '7';
    EXPECT_TRUE(nlohmann::json::parse(edited[line]).is_object());
    test::write_text(dir / "f.jsonl", joined(edited));
    try {
      read_journal(dir / "f.jsonl");
      FAIL() << "a changed line " << line + 1 << " was accepted";
    } catch (const InputError &e) {
      EXPECT_NE(std::string(e.what()).find("f.jsonl:" + std::to_string(line + 1) +
                                           ": corrupt journal line: its checksum does not match"),
                std::string::npos)
          << e.what();
    }
  }
  // A line of a checksummed journal whose checksum was cut off is corrupt too.
  auto cut = lines;
  cut[1] = cut[1].substr(0, cut[1].rfind(",\"crc\":")) + "}";
  EXPECT_TRUE(nlohmann::json::parse(cut[1]).is_object());
  test::write_text(dir / "c.jsonl", joined(cut));
  try {
    read_journal(dir / "c.jsonl");
    FAIL() << "a line without its checksum was accepted";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("c.jsonl:2: corrupt journal line: it has no checksum"), std::string::npos)
        << e.what();
  }
}

TEST(Journal, AJournalWrittenBeforeChecksumsStillReadsAndResumes) {
  const auto dir = test::scratch_dir("journal-v1");
  {
    JournalWriter w(dir / "j.jsonl", nlohmann::json{{"hash", "h"}});
    for (size_t i = 0; i < 2; ++i) w.append(sample(i));
  }
  // The same journal as format 1 wrote it: no "journal_format", no checksums.
  std::vector<std::string> old;
  for (const auto &line : lines_of(dir / "j.jsonl")) {
    auto j = nlohmann::json::parse(line);
    j.erase("crc");
    j.erase("journal_format");
    old.push_back(j.dump());
  }
  test::write_text(dir / "old.jsonl", joined(old));
  auto j = read_journal(dir / "old.jsonl");
  ASSERT_EQ(j.evaluations.size(), 2u);
  EXPECT_EQ(j.evaluations[1].result.robustness, sample(1).result.robustness);
  {
    JournalWriter w(dir / "old.jsonl", j.valid_bytes);  // a resume appends checksummed lines
    w.append(sample(2));
  }
  j = read_journal(dir / "old.jsonl");
  ASSERT_EQ(j.evaluations.size(), 3u);
  // ... and checks them: a flipped digit in the appended line is caught.
  auto lines = lines_of(dir / "old.jsonl");
  const size_t digit = lines[3].find("\"steps\":") + 8;
  ASSERT_EQ(lines[3][digit], '4') << lines[3];
  lines[3][digit] = '5';
  test::write_text(dir / "old.jsonl", joined(lines));
  EXPECT_THROW(read_journal(dir / "old.jsonl"), InputError);
}

}  // namespace
}  // namespace mfal::campaign
