#include "campaign/run_journal.hpp"

#include "common/errors.hpp"

namespace mfal::campaign {

std::unique_ptr<JournalWriter> open_run_journal(const std::filesystem::path &file, const nlohmann::json &header,
                                                bool resume, Engine &engine, JournalRest *rest) {
  // A journal without its header holds nothing: start it again.
  if (resume && std::filesystem::exists(file) && read_journal(file).valid_bytes == 0) std::filesystem::remove(file);
  if (!std::filesystem::exists(file)) {
    std::filesystem::create_directories(file.parent_path());
    return std::make_unique<JournalWriter>(file, header);
  }
  if (!resume)
    throw InputError(file.string() + ": a journal exists already; pass --resume to continue it or choose another --out");
  const std::string hash = header.value("hash", std::string());
  JournalContents j = read_journal(file);
  if (j.header.value("hash", std::string()) != hash)
    throw InputError(file.string() + ": the journal belongs to another campaign (hash " +
                     j.header.value("hash", std::string("?")) + ", this campaign's run is " + hash + ")");
  JournalRest kept;
  for (auto &r : j.requests) kept.requested.emplace(r.index, std::move(r));
  for (auto &e : j.evaluations) {
    if (kept.recorded.empty() && e.index == engine.evaluations().size())
      engine.tell(e.request, e.result);
    else
      kept.recorded.emplace(e.index, std::move(e));
  }
  if (!rest && !kept.recorded.empty())
    throw InputError(file.string() + ": evaluation " + std::to_string(engine.evaluations().size()) +
                     " was in flight when the run stopped and later ones are recorded; resume it with `mfal run --resume`");
  if (rest) *rest = std::move(kept);
  return std::make_unique<JournalWriter>(file, j.valid_bytes);
}

}  // namespace mfal::campaign
