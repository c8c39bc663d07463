#include "campaign/runner.hpp"

#include "campaign/check.hpp"
#include "campaign/counterexample_traces.hpp"
#include "analysis/efficacy.hpp"
#include "analysis/falsification_table.hpp"
#include "campaign/engine.hpp"
#include "campaign/journal.hpp"
#include "campaign/measured_cost.hpp"
#include "campaign/model_step.hpp"
#include "campaign/plugin_folders.hpp"
#include "campaign/progress.hpp"
#include "campaign/proposal_worker.hpp"
#include "campaign/request_hand_out.hpp"
#include "campaign/run_journal.hpp"
#include "campaign/stall_watch.hpp"
#include "analysis/stats.hpp"
#include "campaign/system.hpp"
#include "common/errors.hpp"
#include "config/json_file.hpp"
#include "campaign/folder_lock.hpp"
#include "evaluation/make_evaluator.hpp"
#include "evaluation/thread_pool.hpp"
#include "evaluation/worker_pool.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <iomanip>
#include <limits>
#include <map>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

namespace mfal::campaign {

using nlohmann::json;

namespace {

// The registry opens libraries lazily and is not thread-safe: every use
// from the run threads goes through this lock.
std::mutex registry_mutex;

struct Job {
  const Campaign *campaign;
  const MethodSpec *method;
  uint64_t seed;
  std::filesystem::path out;  // the campaign's output folder
  RunRecord *record;
  size_t run;  // in the whole set of jobs (for the progress line)
  size_t campaign_index;      // in the suite
};

SystemInfo system_info(const System &system) {
  SystemInfo s;
  s.param_names = system.space().names;
  s.lower = system.space().lower;
  s.upper = system.space().upper;
  for (uint32_t l = 0; l < system.num_levels(); ++l) s.simulators.push_back(system.simulator_id(l));
  s.costs = system.costs();
  s.formula = system.specification().formula;
  s.predicate_texts = system.specification().predicate_texts;
  const auto &prefix = system.prefix_levels();
  if (std::find(prefix.begin(), prefix.end(), true) != prefix.end()) s.prefix_levels = prefix;
  return s;
}

// "MF-BO seed 3: evaluation 12 failed (level 0, x = [...], seed ...): crash: ...".
std::string failure_line(const std::string &label, uint64_t run_seed, const Evaluation &e, const Space &space) {
  std::ostringstream os;
  os << std::setprecision(17) << label << " seed " << run_seed << ": evaluation " << e.index << " failed (level "
     << e.request.level << ", x = {";
  for (size_t i = 0; i < e.request.x.size(); ++i) os << (i ? ", " : "") << space.names[i] << ": " << e.request.x[i];
  os << "}, evaluation seed " << e.request.seed << "): " << evaluation::to_string(e.result.failure->reason) << ": "
     << e.result.failure->message << "; the run goes on";
  return os.str();
}

// The evaluator of a run without MPI, with `workers` evaluations at once
// (at most q: more would idle): worker processes (the default isolation,
// make_evaluator), or with isolation "in-process" this process, on one
// thread (and System) per worker when there are several.
// Evaluations in this process stop at their next step when asked.
// `seen_times`: evaluation::Deadline::seen.
std::unique_ptr<evaluation::Evaluator> local_evaluator(const Campaign &c, const plugin::Registry &registry,
                                                       System &system, int workers, int batch,
                                                       evaluation::WorkerHub *hub, const std::atomic<bool> *stop,
                                                       std::vector<std::vector<double>> seen_times = {}) {
  const size_t n = static_cast<size_t>(std::clamp(workers, 1, batch));
  system.stop_when(stop);
  if (c.evaluation.isolation != Isolation::in_process || n == 1)
    return evaluation::make_evaluator(c, registry, system, n, hub, std::move(seen_times));
  std::vector<std::unique_ptr<System>> systems;
  std::lock_guard<std::mutex> lock(registry_mutex);
  while (systems.size() < n) {
    systems.push_back(std::make_unique<System>(c, registry));
    systems.back()->stop_when(stop);
  }
  return std::make_unique<evaluation::ThreadPoolEvaluator>(std::move(systems));
}

// "MF-BO seed 3: iteration 4: the proposal failed: ...; ...".
std::string proposal_failure_line(const std::string &label, uint64_t run_seed, const Request &r) {
  return label + " seed " + std::to_string(run_seed) + ": iteration " + std::to_string(r.iteration) +
         ": the proposal failed: " + r.proposal_failure +
         "; a uniform point on the top level was evaluated instead and the run goes on";
}

void throw_if_stopped(const RunOptions &options) {
  if (options.stop && options.stop->load()) throw Interrupted("interrupted");
}

void run_job(const Job &job, const plugin::Registry &registry, const RunOptions &options, Progress &progress) {
  throw_if_stopped(options);  // a run not started yet is not started
  const Campaign &c = *job.campaign;
  const MethodSpec &m = *job.method;
  std::unique_ptr<System> system;
  std::unique_ptr<Proposer> proposer;
  // With worker isolation the proposals (the acquisition plugin) run in a
  // worker process of their own, which loads its plugins itself.
  const bool isolated_proposals = m.kind != MethodKind::random && proposals_isolated(c);
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    system = std::make_unique<System>(c, registry);
    if (m.kind != MethodKind::random && !isolated_proposals)
      proposer = make_proposer(c, m, *system, registry, job.seed, options.stop);
  }
  if (isolated_proposals) proposer = make_isolated_proposer(c, m, system->costs(), registry, job.seed, options.stop);
  EngineConfig config = engine_config(c, m, job.seed, system->space().lower, system->space().upper, system->costs());
  config.prefix_levels = system->prefix_levels();
  Engine engine(std::move(config), std::move(proposer));

  const std::filesystem::path file = run_dir(job.out, m.label, job.seed) / "journal.jsonl";
  JournalRest rest;
  const auto writer = open_run_journal(file, c, m, job.seed, options.resume, engine, &rest);
  std::map<size_t, Evaluation> &recorded = rest.recorded;
  const std::map<size_t, Request> &requested = rest.requested;

  const uint32_t top = system->top_level();
  ProgressUpdate u;
  u.run = job.run;
  u.label = m.label;
  u.seed = job.seed;
  u.iterations = engine.config().budget.iterations;  // the method's own cap where it has one
  u.best = NAN;
  auto account = [&](const Evaluation &e) {
    if (e.request.level == top && e.result.ok() && (std::isnan(u.best) || e.result.robustness < u.best))
      u.best = e.result.robustness;
    if (e.request.phase != Phase::confirm) {
      u.cost += e.result.cost;
      u.counterexamples += is_counterexample(e.result, c.evaluation.on_failure);
    }
  };
  for (const auto &e : engine.evaluations()) account(e);
  progress.start(job.run, budget_spent(engine));
  const Space space = system->space();
  auto told = [&](const Evaluation &e) {
    engine.tell(e.request, e.result);
    if (e.result.failure) progress.note(failure_line(m.label, job.seed, e, space));
    if (!e.request.proposal_failure.empty()) progress.note(proposal_failure_line(m.label, job.seed, e.request));
    account(e);
    u.phase = e.request.phase;
    u.iteration = e.request.iteration;
    u.level = e.request.level;
    u.spent = budget_spent(engine);
    progress.update(u);
  };
  const auto evaluator = options.evaluators ? options.evaluators(job.campaign_index)
                                             : local_evaluator(c, registry, *system, options.workers, m.batch,
                                                               options.hub, options.stop);
  // Request lines only when several evaluations can be in flight: with one
  // at a time no result can follow a missing one, so a sequential journal
  // stays what it was before batches (evaluation lines only).
  const bool concurrent = std::min<size_t>(static_cast<size_t>(m.batch), evaluator->capacity()) > 1;
  RequestHandOut requests(*writer, *evaluator);
  for (;;) {
    throw_if_stopped(options);
    while (requests.room()) {
      std::vector<Request> asked;
      requests.asking();
      {
        // A proposal in this process runs the acquisition plugin here: it
        // gets a deadline that ends mfal (one in a worker meets its deadline
        // there; random search runs no plugin and decides in microseconds:
        // no watch thread for each).
        std::optional<StallWatch> watch;
        if (m.kind != MethodKind::random && !isolated_proposals)
          watch.emplace(m.label + " seed " + std::to_string(job.seed) + ": a proposal (acquisition '" + m.acquisition +
                            "')",
                        c.evaluation.proposal_timeout);
        asked = engine.ask(1);
      }
      if (asked.empty()) break;
      const Request &r = asked.front();
      auto expect_same = [&](const Request &was) {
        if (was.x != r.x || was.level != r.level || was.seed != r.seed || was.phase != r.phase)
          throw InputError(file.string() + ": request " + std::to_string(r.index) +
                           " is not what this run asks for at that point (was the journal edited?)");
      };
      if (const auto it = recorded.find(r.index); it != recorded.end()) {
        expect_same(it->second.request);
        told(it->second);
        recorded.erase(it);
        continue;
      }
      // Not recorded yet; if in flight when the journal stopped, run again
      // under its request line (never written twice).
      if (const auto was = requested.find(r.index); was != requested.end())
        expect_same(was->second);
      else if (concurrent)
        writer->append(r, JournalWriter::Sync::deferred);
      requests.decided(r);
    }
    requests.hand_out();
    if (engine.outstanding() == 0) break;  // nothing asked, nothing in flight: complete
    // Every outcome that is back, then one decision round for the free
    // workers: with many workers, results arrive faster than one fsync.
    std::optional<evaluation::Outcome> waited = evaluator->wait_any(options.stop);
    do {
      evaluation::Outcome o = std::move(*waited);
      const Evaluation e{o.ticket, requests.finished(o.ticket), std::move(o.result)};
      writer->append(e, JournalWriter::Sync::deferred);
      told(e);
    } while (evaluator->in_flight() > 0 && evaluator->has_ready() && (waited = evaluator->wait_for(evaluation::kStopPoll)));
  }
  writer->sync();
  u.finished = true;
  progress.update(u);
  *job.record = RunRecord{m.label, m.kind, job.seed, engine.evaluations()};
}

// Runs jobs on `jobs` threads; rethrows the first failure.
void run_jobs(const std::vector<Job> &jobs, const plugin::Registry &registry, const RunOptions &options,
              Progress &progress) {
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const size_t n = std::max<size_t>(1, std::min<size_t>(static_cast<size_t>(std::max(1, options.jobs)), jobs.size()));
  // Worker processes die with the thread that started them, and the hub
  // hands them to the next run on any thread: no run thread ends before
  // every run is done (worker_hub.hpp).
  size_t running = n;
  std::condition_variable all_done;
  auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (failure) break;
      }
      try {
        run_job(jobs[i], registry, options, progress);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
    std::unique_lock<std::mutex> lock(failure_mutex);
    if (--running == 0) all_done.notify_all();
    all_done.wait(lock, [&] { return running == 0; });
  };
  std::vector<std::thread> threads;
  for (size_t t = 1; t < n; ++t) threads.emplace_back(worker);
  worker();
  for (auto &t : threads) t.join();
  progress.finish();
  if (failure) std::rethrow_exception(failure);
}

// Prepares the output folder of one campaign: campaign.json, and the check
// that a resume continues the same campaign. `info`: what check_campaign
// built, described.
void prepare_output(const Campaign &c, const SystemInfo &info, const plugin::Registry &registry,
                    const std::filesystem::path &out, bool resume) {
  const auto file = out / "campaign.json";
  if (std::filesystem::exists(file) && !resume)
    throw InputError(out.string() + ": holds results already; pass --resume to continue them or choose another --out");
  if (resume) check_resumable(c, out);  // before campaign.json is replaced
  std::filesystem::create_directories(out);
  write_file_atomic(file, json{{"file", c.file.string()},
                               {"source", c.source},
                               {"system", to_json(info)},
                               {"manifests", resolved_manifests(c, registry)}}
                                  .dump(2) +
                              "\n");
}

// The measured costs of a campaign: on a resume, the figures its
// campaign.json recorded (the run repeats its decisions); else measured now.
json measured_costs_of(Campaign &c, const plugin::Registry &registry, const std::filesystem::path &out, bool resume) {
  const auto file = out / "campaign.json";
  if (resume && std::filesystem::exists(file)) {
    const json recorded = config::load_json_file(file);
    if (recorded.contains("system") && recorded.at("system").contains("calibration")) {
      apply_calibration(c, recorded.at("system").at("calibration"), file);
      return recorded.at("system").at("calibration");
    }
  }
  std::lock_guard<std::mutex> lock(registry_mutex);
  return calibrate_costs(c, registry);
}

// Per level, the wall times of each run's first kAutoDeadlineSamples
// successful evaluations of the level: a pool for the replays derives its
// automatic deadline from them as the runs' pools did (not from
// kAutoDeadlineBefore, ten minutes).
std::vector<std::vector<double>> first_evaluation_times(const CampaignRecord &rec) {
  std::vector<std::vector<double>> times(rec.system.costs.size());
  for (const auto &run : rec.runs) {
    std::vector<size_t> taken(times.size(), 0);
    for (const auto &e : run.evaluations)
      if (e.result.ok() && e.request.level < times.size() && taken[e.request.level]++ < evaluation::kAutoDeadlineSamples)
        times[e.request.level].push_back(e.result.wall_time);
  }
  return times;
}

// worst_trace.json and counterexample_traces.json (counterexample_traces.hpp):
// the replays go to the evaluator the runs used (worker processes with the
// campaign's timeout, unless it runs in process), so a plugin that crashes
// or hangs on one costs its trace; each failed replay is recorded with why
// and said on stderr.
void replay_traces(const CampaignRecord &rec, const plugin::Registry &registry, const std::filesystem::path &out,
                   const RunOptions &options) {
  const std::vector<Replay> replays = replays_of(rec);
  if (replays.empty()) return;
  auto say = [&](const std::string &line) {
    if (options.warn) options.warn(line);
    else if (!options.quiet) std::cerr << "mfal: warning: " << line << "\n";
  };
  std::unique_ptr<System> system;
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    system = std::make_unique<System>(rec.campaign, registry);
  }
  // The worst evaluation is most often a counterexample too: each
  // evaluation is replayed once (a top-level episode may take long).
  std::map<const Evaluation *, size_t> task_of;  // evaluation -> its task (ticket)
  std::vector<const Replay *> tasks;
  for (const Replay &r : replays)
    if (task_of.emplace(r.evaluation, tasks.size()).second) tasks.push_back(&r);
  std::vector<evaluation::Outcome> outcomes(tasks.size());
  try {
    const auto evaluator = local_evaluator(rec.campaign, registry, *system, options.workers,
                                           static_cast<int>(tasks.size()), options.hub, options.stop,
                                           first_evaluation_times(rec));
    size_t next = 0, done = 0;
    while (done < tasks.size()) {
      while (next < tasks.size() && evaluator->in_flight() < evaluator->capacity()) {
        evaluator->submit(replay_task(*tasks[next], next));
        ++next;
      }
      evaluation::Outcome o = evaluator->wait_any(options.stop);
      outcomes.at(o.ticket) = std::move(o);
      ++done;
    }
  } catch (const Interrupted &) {
    throw;
  } catch (const std::exception &e) {
    // No evaluator for the replays (the machine cannot start a worker).
    say(out.string() + ": the counterexamples' traces are not replayed: " + e.what());
    return;
  }
  std::vector<json> entries;
  for (const Replay &r : replays) entries.push_back(replay_entry(rec, r, outcomes[task_of.at(r.evaluation)]));
  for (const json &f : write_replayed_traces(replays, entries, out)) say(out.string() + ": " + replay_failure_line(f));
}

struct Prepared {
  Campaign own;  // the campaign with its measured costs, if any
  const Campaign *campaign;
  std::filesystem::path out;
  CampaignRecord record;
};

void finish(Prepared &p, const plugin::Registry &registry, const RunOptions &options) {
  write_results(p.record, p.out);
  replay_traces(p.record, registry, p.out, options);
}

std::vector<CampaignRecord> run_all(const std::vector<Campaign> &campaigns, const std::vector<std::filesystem::path> &outs,
                                    const plugin::Registry &registry, const RunOptions &options) {
  // Every check a run makes comes before anything is written: a bad
  // campaign leaves no results folder (taking the lock creates it).
  std::vector<SystemInfo> checked;
  for (const auto &c : campaigns) {
    std::lock_guard<std::mutex> lock(registry_mutex);
    const System system = check_campaign(c, registry);
    for (const auto &w : campaign_warnings(c, system, registry))
      if (options.warn) options.warn(w);
      else if (!options.quiet) std::cerr << "mfal: warning: " << w << "\n";
    checked.push_back(system_info(system));
  }
  // One run per results folder at a time, held until the results are written.
  std::vector<std::unique_ptr<FolderLock>> locks;
  for (const auto &out : outs) locks.push_back(std::make_unique<FolderLock>(out));
  std::vector<Prepared> prepared(campaigns.size());
  size_t runs = 0;
  for (size_t i = 0; i < campaigns.size(); ++i) {
    prepared[i].own = campaigns[i];
    Campaign &c = prepared[i].own;
    if (has_measured_costs(c)) {
      checked[i].calibration = measured_costs_of(c, registry, outs[i], options.resume);
      for (size_t l = 0; l < c.levels.size(); ++l)
        if (c.levels[l].measured_cost) checked[i].costs[l] = *c.levels[l].cost;
    }
    prepared[i].campaign = &c;
    prepared[i].out = outs[i];
    prepared[i].record.campaign = c;
    prepared[i].record.system = checked[i];
    prepare_output(c, checked[i], registry, outs[i], options.resume);
    prepared[i].record.runs.resize(c.methods.size() * c.seeds.size());
    runs += prepared[i].record.runs.size();
  }
  std::vector<Job> jobs;
  for (size_t i = 0; i < prepared.size(); ++i) {
    Prepared &p = prepared[i];
    size_t k = 0;
    for (const auto &m : p.campaign->methods)
      for (uint64_t seed : p.campaign->seeds)
        jobs.push_back({p.campaign, &m, seed, p.out, &p.record.runs[k++], jobs.size(), i});
  }
  Progress progress(runs, options.quiet);
  evaluation::WorkerHub suite_hub;  // ends the idle workers once every run and replay is done
  RunOptions shared = options;
  if (!shared.hub) shared.hub = &suite_hub;
  run_jobs(jobs, registry, shared, progress);
  std::vector<CampaignRecord> out;
  for (auto &p : prepared) {
    finish(p, registry, shared);  // the replays take the runs' idle workers of this thread
    out.push_back(std::move(p.record));
  }
  return out;
}

}  // namespace

CampaignRecord run_campaign(const Campaign &campaign, const plugin::Registry &registry,
                            const std::filesystem::path &out, const RunOptions &options) {
  return std::move(run_all({campaign}, {out}, registry, options).front());
}

std::vector<CampaignRecord> run_suite(const std::vector<Campaign> &campaigns, const plugin::Registry &registry,
                                      const std::filesystem::path &out, const RunOptions &options) {
  std::vector<std::filesystem::path> outs;
  std::map<std::string, std::string> names;
  for (const auto &c : campaigns) {
    if (names.count(c.name))
      throw InputError(c.file.string() + ": campaign name '" + c.name + "' is also used by " + names[c.name]);
    names[c.name] = c.file.string();
    outs.push_back(out / c.name);
  }
  return run_all(campaigns, outs, registry, options);
}

std::vector<std::filesystem::path> campaign_files(const std::filesystem::path &folder) {
  std::vector<std::filesystem::path> files;
  for (const auto &entry : std::filesystem::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(folder.string() + ": no campaign files (*.json) in this folder");
  return files;
}

namespace {

struct Row {
  std::string experiment, campaign, label;
  MethodKind method = MethodKind::mfbo;
  MeanStd paper, confirmed, top_evals, saved, cost, confirm_cost, min_rho;
  size_t seeds = 0;
};

std::vector<Row> table_rows(const std::vector<CampaignRecord> &records) {
  // The BO baseline's top-level evaluations per experiment (mean over seeds).
  std::map<std::string, double> bo_top;
  std::vector<Row> rows;
  for (const auto &rec : records) {
    const json s = campaign_summary(rec);
    for (const auto &m : s.at("methods")) {
      Row r;
      r.experiment = rec.campaign.experiment;
      r.campaign = rec.campaign.name;
      r.label = m.at("label");
      r.method = *parse_method_kind(m.at("method").get<std::string>());  // campaign_summary wrote it
      std::vector<double> paper, conf, top, cost, ccost, rho;
      for (const auto &run : s.at("runs")) {
        if (run.at("label") != r.label) continue;
        paper.push_back(run.at("paper_count").get<double>());
        conf.push_back(run.at("confirmed").get<double>());
        top.push_back(run.at("top_level_evaluations").get<double>());
        cost.push_back(run.at("cost").get<double>());
        ccost.push_back(run.at("confirmation").at("cost").get<double>());
        if (!run.at("min_top_robustness").is_null()) rho.push_back(run.at("min_top_robustness").get<double>());
      }
      r.seeds = paper.size();
      r.paper = mean_std(paper);
      r.confirmed = mean_std(conf);
      r.top_evals = mean_std(top);
      r.cost = mean_std(cost);
      r.confirm_cost = mean_std(ccost);
      r.min_rho = mean_std(rho);
      if (r.method == MethodKind::bo) bo_top[r.experiment] = r.top_evals.mean;
      rows.push_back(r);
    }
  }
  for (auto &r : rows)
    if (bo_top.count(r.experiment)) r.saved = {bo_top[r.experiment] - r.top_evals.mean, r.top_evals.std};
  return rows;
}

json ms_json(const MeanStd &m) {
  return {{"mean", std::isnan(m.mean) ? json() : json(m.mean)}, {"std", std::isnan(m.std) ? json() : json(m.std)}};
}

std::string ms_text(const MeanStd &m, int prec) {
  if (std::isnan(m.mean)) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << m.mean << " ± " << m.std;
  return os.str();
}

}  // namespace

json suite_json(const std::vector<CampaignRecord> &records) {
  json rows = json::array();
  for (const auto &r : table_rows(records))
    rows.push_back({{"experiment", r.experiment},
                    {"campaign", r.campaign},
                    {"label", r.label},
                    {"method", to_string(r.method)},
                    {"seeds", r.seeds},
                    {"paper_count", ms_json(r.paper)},
                    {"confirmed", ms_json(r.confirmed)},
                    {"top_level_evaluations", ms_json(r.top_evals)},
                    {"top_level_saved_vs_bo", ms_json(r.saved)},
                    {"cost", ms_json(r.cost)},
                    {"confirmation_cost", ms_json(r.confirm_cost)},
                    {"min_top_robustness", ms_json(r.min_rho)}});
  return {{"counts",
           {{"paper_count", "evaluations (any level) with robustness < 0, as the paper counts"},
            {"confirmed", "distinct top-level counterexamples"},
            {"top_level_evaluations", "top-level evaluations of the initial design and the search"},
            {"top_level_saved_vs_bo", "the experiment's BO top-level evaluations minus these"},
            {"cost", "cost of the initial design and the search"},
            {"confirmation_cost", "cost of the top-level confirmation runs"}}},
          {"rows", rows}};
}

std::string suite_table(const std::vector<CampaignRecord> &records) {
  std::ostringstream os;
  os << std::left << std::setw(14) << "experiment" << std::setw(20) << "method" << std::right << std::setw(15)
     << "paper count" << std::setw(14) << "confirmed" << std::setw(15) << "top evals" << std::setw(16)
     << "saved vs BO" << std::setw(17) << "cost" << std::setw(17) << "confirm cost" << std::setw(18) << "avg min rho"
     << "\n";
  std::string last;
  for (const auto &r : table_rows(records)) {
    os << std::left << std::setw(14) << (r.experiment == last ? "" : r.experiment) << std::setw(20) << r.label
       << std::right << pad(ms_text(r.paper, 1), 15) << pad(ms_text(r.confirmed, 1), 14)
       << pad(ms_text(r.top_evals, 1), 15) << pad(ms_text(r.saved, 1), 16) << pad(ms_text(r.cost, 1), 17)
       << pad(ms_text(r.confirm_cost, 1), 17) << pad(ms_text(r.min_rho, 3), 18) << "\n";
    last = r.experiment;
  }
  os << "mean ± std over seeds. paper count: evaluations with robustness < 0 on any level (the paper's count);\n"
        "confirmed: distinct top-level counterexamples; top evals, saved and cost: initial design + search;\n"
        "confirm cost: the top-level confirmation runs of lower-level counterexamples.\n";
  // Campaigns with a total-cost budget: the equal-spend efficacy figures.
  if (const std::string e = efficacy_table(records); !e.empty()) os << "\n" << e;
  // In the form falsification competitions report.
  os << "\n" << falsification_table(records);
  return os.str();
}

}  // namespace mfal::campaign
