// The journal: the only record of a run's progress. Append-only JSON lines:
// a header {"type":"header", "hash", "seed", "campaign", "method", ...}
// followed, in the order things happen, by a {"type":"request", ...} line
// when an evaluation is handed to a worker and an {"type":"evaluation", ...}
// line (same "index") when its result is back; each line is fsync'ed before
// the run goes on. With several workers results come back in any order. A
// run killed at any moment loses only the evaluations in flight (requests
// without a result: a resume runs them again); a torn last line is dropped
// on reading. Journals of sequential runs may have no request lines.
//
// Format 2 (the header's "journal_format": 2): every line ends in its own
// checksum, `,"crc":"<8 hex digits>"}`, the CRC-32 (crc32.hpp) of the line
// without that member: its JSON text up to it, then "}". A line changed
// after it was written (a flipped digit that is still JSON) is then a
// corrupt line like one that does not parse. Journals without
// "journal_format" (format 1) have no checksums and still read; a line of
// theirs that carries one (appended by a resume) is checked all the same.
#pragma once

#include "campaign/system.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mfal::campaign {

// What the engine asks for: serialisable, so that evaluations can run
// anywhere.
struct Request {
  Phase phase = Phase::initial;
  int iteration = 0;      // search iteration (1-based); 0 for the initial design
  uint32_t level = 0;
  std::vector<double> x;  // searched parameters
  uint64_t seed = 0;      // the evaluation seed
  std::optional<size_t> confirms;  // confirm: index of the evaluation it confirms
  double fit_time = 0.0;  // seconds spent fitting / optimising the acquisition for it
  double acq_time = 0.0;
  // Level scale "auto": the form the model of each component had (written only then).
  std::vector<model::LevelScale> level_scales;
  // search: why the proposer failed (empty: it did not); x and level are
  // then the engine's fallback, a uniform point on the top level.
  std::string proposal_failure;
  size_t index = 0;       // position in the run: the order the engine asked in (last, so
                          // positional initialisers of the fields above still work)
};

// One journal entry: the request and its result.
struct Evaluation {
  size_t index = 0;  // position in the journal
  Request request;
  EvalResult result;
};

nlohmann::json to_json(const Evaluation &e);
Evaluation evaluation_from_json(const nlohmann::json &j);
nlohmann::json to_json(const Request &r);  // a "request" line
Request request_from_json(const nlohmann::json &j);

inline constexpr int kJournalFormat = 2;

// One line's text (without the newline), its checksum appended.
std::string journal_line(const nlohmann::json &j);
// The header line of `header`: its "type" and "journal_format" set.
std::string header_line(nlohmann::json header);

struct JournalContents {
  nlohmann::json header;
  std::vector<Evaluation> evaluations;  // sorted by index (there may be gaps: evaluations in flight)
  std::vector<Request> requests;        // the request lines, in file order
  uint64_t valid_bytes = 0;  // length of the complete lines
};

// Reads a journal; throws InputError naming the file and line for a corrupt
// line that is not the (torn) last one: one that does not parse, or whose
// checksum does not match (or is missing in a format-2 journal). A file without one complete line
// (the header was never written in full) reads as empty: null header,
// valid_bytes 0.
JournalContents read_journal(const std::filesystem::path &file);

class JournalWriter {
 public:
  // Creates the file with `header` (fails if it exists), or, with `resume`,
  // cuts it to `valid_bytes` (dropping a torn last line) and appends.
  JournalWriter(const std::filesystem::path &file, const nlohmann::json &header);
  JournalWriter(const std::filesystem::path &file, uint64_t valid_bytes);
  ~JournalWriter();
  JournalWriter(const JournalWriter &) = delete;
  JournalWriter &operator=(const JournalWriter &) = delete;

  // A line is on disk (fsync'ed) when append returns, or, deferred,
  // written now and made durable by the next sync() or immediate append:
  // one fsync for many lines (a run with hundreds of workers would
  // otherwise spend its time in fsync). The destructor syncs what is left.
  enum class Sync { now, deferred };
  void append(const Evaluation &e, Sync sync = Sync::now);
  void append(const Request &r, Sync sync = Sync::now);
  // Makes every deferred line durable (nothing to do when none waits).
  void sync();

 private:
  void write_line(const std::string &line, Sync sync);
  std::filesystem::path file_;
  int fd_ = -1;
  bool unsynced_ = false;
};

}  // namespace mfal::campaign
