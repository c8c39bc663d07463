// The journal of one run, opened for an engine: what `mfal run` and the
// Python ask/tell engine share, so a run resumes the same from either.
#pragma once

#include "campaign/campaign.hpp"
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

// The journal header of a run: its hash (run_hash), the inputs it hashes (so
// that a later campaign can be told what changed), seed, campaign name,
// method and where the method is in the campaign file.
nlohmann::json run_header(const Campaign &c, const MethodSpec &m, uint64_t seed);

// Creates `file` (and its folder) with run_header, or — when it exists and
// `resume` is set — tells `engine` every evaluation it holds up to the first
// missing one and continues it (a journal torn before its header ends holds
// nothing: it starts again). The rest goes to `rest`; without one, a journal
// with results after a gap is refused.
// A journal of the same run under a smaller budget is continued under the
// larger one: its header is rewritten, and with confirm "end" its
// confirmations are dropped, to run again after the longer search, so the
// run is the one the larger budget makes from the start. Throws InputError
// when the file exists without resume, or holds another run's journal
// (naming what changed, as check_resumable does).
std::unique_ptr<JournalWriter> open_run_journal(const std::filesystem::path &file, const Campaign &c,
                                                const MethodSpec &m, uint64_t seed, bool resume, Engine &engine,
                                                JournalRest *rest = nullptr);

// Throws the InputError open_run_journal would for any run of `c` whose
// journal in the results folder `out` another campaign wrote: checked before
// anything in the folder is rewritten.
void check_resumable(const Campaign &c, const std::filesystem::path &out);

}  // namespace mfal::campaign
