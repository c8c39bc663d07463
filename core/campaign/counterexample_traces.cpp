#include "campaign/counterexample_traces.hpp"

namespace mfal::campaign {

using nlohmann::json;

std::vector<Replay> replays_of(const CampaignRecord &rec) {
  std::vector<Replay> out;
  const uint32_t top = static_cast<uint32_t>(rec.system.costs.size() - 1);
  Replay worst{nullptr, nullptr, std::nullopt};
  for (const auto &r : rec.runs)
    for (const auto &e : r.evaluations)
      if (e.request.level == top && e.result.ok() &&
          (!worst.evaluation || e.result.robustness < worst.evaluation->result.robustness))
        worst = {&r, &e, std::nullopt};
  if (!worst.evaluation) return out;
  out.push_back(worst);
  size_t id = 0;  // the counterexample's id in counterexamples.json
  size_t traced = 0;
  for (const auto &run : rec.runs)
    for (const auto &c : counterexamples(run, rec)) {
      const size_t this_id = id++;
      if (!c.distinct_top || traced >= kTracedCounterexamples) continue;
      const size_t at = c.confirmation ? *c.confirmation : c.index;
      if (at >= run.evaluations.size()) continue;
      out.push_back({&run, &run.evaluations[at], this_id});
      ++traced;
    }
  return out;
}

evaluation::Task replay_task(const Replay &r, uint64_t ticket) {
  const Request &q = r.evaluation->request;
  return {ticket, q.x, q.level, q.seed, /*trace=*/true};
}

json replay_entry(const CampaignRecord &rec, const Replay &r, const evaluation::Outcome &replayed) {
  const Evaluation &e = *r.evaluation;
  json j{{"label", r.run->label},         {"seed", r.run->seed},
         {"evaluation", e.index},         {"level", e.request.level},
         {"robustness", e.result.robustness}, {"formula", rec.system.formula},
         {"predicates", rec.system.predicate_texts}};
  if (r.counterexample) j["counterexample"] = *r.counterexample;
  if (const auto &f = replayed.result.failure)
    j["replay_failure"] = {{"reason", evaluation::to_string(f->reason)}, {"message", f->message}};
  else {
    j["replayed_robustness"] = replayed.result.robustness;
    j["trace"] = replayed.trace;
  }
  return j;
}

std::string replay_failure_line(const json &entry) {
  const std::string what = entry.contains("counterexample")
                               ? "counterexample " + std::to_string(entry.at("counterexample").get<size_t>())
                               : std::string("the worst top-level evaluation");
  const json &f = entry.at("replay_failure");
  return what + " (" + entry.at("label").get<std::string>() + " seed " +
         std::to_string(entry.at("seed").get<uint64_t>()) + ", evaluation " +
         std::to_string(entry.at("evaluation").get<size_t>()) + "): its replay failed: " +
         f.at("reason").get<std::string>() + ": " + f.at("message").get<std::string>() + "; it has no trace";
}

std::vector<json> write_replayed_traces(const std::vector<Replay> &replays, const std::vector<json> &entries,
                                        const std::filesystem::path &out) {
  std::vector<json> failed;
  json traces = json::array();
  for (size_t k = 0; k < replays.size() && k < entries.size(); ++k) {
    if (entries[k].contains("replay_failure")) failed.push_back(entries[k]);
    if (replays[k].counterexample) traces.push_back(entries[k]);
    else write_file_atomic(out / "worst_trace.json", entries[k].dump() + "\n");
  }
  if (!traces.empty()) write_file_atomic(out / "counterexample_traces.json", traces.dump() + "\n");
  return failed;
}

}  // namespace mfal::campaign
