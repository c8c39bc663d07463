// The journal of one run, opened for an engine: what `mfal run` and the
// Python ask/tell engine share, so a run resumes the same from either.
#pragma once

#include "campaign/engine.hpp"
#include "campaign/journal.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>

namespace mfal::campaign {

// Creates `file` (and its folder) with `header`, or — when it exists and
// `resume` is set — tells `engine` every evaluation it holds and continues
// it (a journal torn before its header ends holds nothing: it starts again).
// header["hash"] identifies the run (run_hash). Throws InputError when the
// file exists without resume, or holds another run's journal.
std::unique_ptr<JournalWriter> open_run_journal(const std::filesystem::path &file, const nlohmann::json &header,
                                                bool resume, Engine &engine);

}  // namespace mfal::campaign
