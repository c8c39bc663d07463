// The journal of one run, opened for an engine: what `mfal run` and the
// Python ask/tell engine share, so a run resumes the same from either.
#pragma once

#include "campaign/engine.hpp"
#include "campaign/journal.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <memory>

namespace mfal::campaign {

// What a resumed journal holds beyond what the engine could be told: with
// several evaluations in flight when the run stopped, the results after the
// first missing one (told when the engine asks for their requests again,
// never run twice) and the request lines (the evaluations that were in
// flight: run again, their request not written twice).
struct JournalRest {
  std::map<size_t, Evaluation> recorded;
  std::map<size_t, Request> requested;
};

// Creates `file` (and its folder) with `header`, or — when it exists and
// `resume` is set — tells `engine` every evaluation it holds up to the first
// missing one and continues it (a journal torn before its header ends holds
// nothing: it starts again). The rest goes to `rest`; without one, a journal
// with results after a gap is refused. header["hash"] identifies the run
// (run_hash). Throws InputError when the file exists without resume, or
// holds another run's journal.
std::unique_ptr<JournalWriter> open_run_journal(const std::filesystem::path &file, const nlohmann::json &header,
                                                bool resume, Engine &engine, JournalRest *rest = nullptr);

}  // namespace mfal::campaign
