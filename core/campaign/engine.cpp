#include "campaign/engine.hpp"

#include "campaign/seeds.hpp"
#include "common/errors.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace mfal::campaign {

EngineConfig engine_config(const Campaign &c, const MethodSpec &m, uint64_t seed, const std::vector<double> &lower,
                           const std::vector<double> &upper, const std::vector<double> &costs) {
  EngineConfig e;
  e.method = m.kind;
  e.seed = seed;
  e.lower = lower;
  e.upper = upper;
  e.costs = costs;
  e.initial = initial_of(c, m);
  e.budget = c.budget;
  if (m.iterations) e.budget.iterations = *m.iterations;
  if (!e.budget.total_cost && m.total_cost_top_runs && !costs.empty())
    e.budget.total_cost = *m.total_cost_top_runs * costs.back();
  if (m.iterations_until_spent && e.budget.total_cost && !costs.empty()) {
    const double cheapest = *std::min_element(costs.begin(), costs.end());
    if (cheapest > 0.0)  // the design's cost counts too, so this many can never all be paid for
      e.budget.iterations = static_cast<int>(
          std::min(std::ceil(*e.budget.total_cost / cheapest) + 1.0, static_cast<double>(m.max_iterations_until_spent)));
  }
  e.confirm = confirm_of(c, m);
  e.distinct_tolerance = c.distinct_tolerance;
  e.confirm_limit = c.confirm_limit;
  e.batch = static_cast<size_t>(m.batch);
  e.on_failure = c.evaluation.on_failure;
  return e;
}

bool is_counterexample(const EvalResult &r, evaluation::OnFailure rule) {
  return r.ok() ? r.robustness < 0.0 : rule == evaluation::OnFailure::counterexample;
}

namespace {

// n points in [lower, upper]: a Latin hypercube (one point per stratum of
// every axis, McKay et al. 1979) or independent uniform draws.
std::vector<std::vector<double>> design_points(size_t n, const EngineConfig &cfg, uint64_t seed, bool lhs) {
  const size_t d = cfg.lower.size();
  std::mt19937_64 gen(seed);
  std::vector<std::vector<double>> pts(n, std::vector<double>(d));
  for (size_t k = 0; k < d; ++k) {
    std::vector<size_t> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    for (size_t i = n; i-- > 1;) std::swap(perm[i], perm[gen() % (i + 1)]);
    for (size_t i = 0; i < n; ++i) {
      const double u = unit_double(gen());
      const double t = lhs ? (static_cast<double>(perm[i]) + u) / static_cast<double>(n) : u;
      pts[i][k] = cfg.lower[k] + t * (cfg.upper[k] - cfg.lower[k]);
    }
  }
  return pts;
}

// The random method's point of a search iteration: uniform in the box,
// drawn from the iteration's own stream.
std::vector<double> uniform_point(const EngineConfig &cfg, int iteration) {
  std::mt19937_64 gen(derive_seed(cfg.seed, Stream::Random, static_cast<uint64_t>(iteration)));
  std::vector<double> x;
  for (size_t k = 0; k < cfg.lower.size(); ++k) x.push_back(cfg.lower[k] + unit_double(gen()) * (cfg.upper[k] - cfg.lower[k]));
  return x;
}

}  // namespace

std::vector<std::pair<uint32_t, std::vector<double>>> initial_design(const EngineConfig &cfg) {
  const bool lhs = cfg.initial.design == InitialDesign::lhs;
  const uint32_t top = cfg.top_level();
  std::vector<std::pair<uint32_t, std::vector<double>>> out;
  if (cfg.method != MethodKind::mfbo) {
    for (auto &x : design_points(cfg.initial.points.at(top), cfg, derive_seed(cfg.seed, Stream::Initial, top), lhs))
      out.emplace_back(top, std::move(x));
    return out;
  }
  std::vector<std::vector<double>> shared;
  if (cfg.initial.nested)
    shared = design_points(cfg.initial.points.at(0), cfg, derive_seed(cfg.seed, Stream::Initial, 0), lhs);
  for (uint32_t level = 0; level <= top; ++level) {
    const size_t n = cfg.initial.points.at(level);
    const auto pts = cfg.initial.nested ? shared
                                        : design_points(n, cfg, derive_seed(cfg.seed, Stream::Initial, level), lhs);
    for (size_t i = 0; i < n; ++i) out.emplace_back(level, pts[i]);
  }
  return out;
}

double initial_design_cost(const EngineConfig &cfg) {
  double cost = 0.0;
  for (const auto &point : initial_design(cfg)) cost += cfg.costs.at(point.first);
  return cost;
}

bool same_point(const std::vector<double> &a, const std::vector<double> &b, const EngineConfig &cfg) {
  for (size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > cfg.distinct_tolerance * (cfg.upper[i] - cfg.lower[i])) return false;
  return true;
}

Engine::Engine(EngineConfig config, std::unique_ptr<Proposer> proposer)
    : config_(std::move(config)), proposer_(std::move(proposer)) {
  if (config_.method != MethodKind::random && !proposer_) throw RuntimeError(std::string("engine: method '") + to_string(config_.method) + "' needs a proposer");
  if (config_.costs.empty()) throw RuntimeError("engine: no levels");
  if (config_.batch == 0) throw RuntimeError("engine: batch must be at least 1");
  design_ = initial_design(config_);
}

Engine::~Engine() = default;

double Engine::search_cost() const {
  double c = 0.0;
  for (const auto &e : evaluations_)
    if (e.request.phase != Phase::confirm) c += e.result.cost;
  return c;
}

double Engine::total_cost() const {
  double c = 0.0;
  for (const auto &e : evaluations_) c += e.result.cost;
  return c;
}

bool Engine::affordable(double cost, bool search, size_t horizon) const {
  constexpr double slack = 1e-12;  // costs are sums of decimals
  if (search && config_.budget.cost && committed_cost(horizon, false) + cost > *config_.budget.cost + slack)
    return false;
  return !config_.budget.total_cost || committed_cost(horizon, true) + cost <= *config_.budget.total_cost + slack;
}

int Engine::iterations_done() const {
  int n = 0;
  for (const auto &e : evaluations_) n += e.request.phase == Phase::search;
  return n;
}

Observations Engine::observations(size_t horizon) const {
  Observations o;
  o.asking = requests_.size();
  for (const auto &r : requests_)
    if (r.phase == Phase::search) o.search_index.push_back(r.index);
  for (size_t i = 0; i < horizon; ++i) {
    const Evaluation &e = evaluations_[i];  // every request before the horizon is told
    if (!e.result.ok()) continue;           // never a number for the model
    o.index.push_back(e.index);
    o.x.push_back(e.request.x);
    o.level.push_back(e.request.level);
    o.y.push_back(e.result.robustness);
    o.predicates.push_back(e.result.predicates);
    o.phase.push_back(e.request.phase);
    o.iteration.push_back(e.request.iteration);
  }
  o.pending.assign(requests_.begin() + static_cast<long>(horizon), requests_.end());
  return o;
}

double Engine::committed_cost(size_t horizon, bool with_confirmations) const {
  double c = 0.0;
  for (size_t i = 0; i < requests_.size(); ++i)
    if (with_confirmations || requests_[i].phase != Phase::confirm)
      c += i < horizon ? evaluations_[i].result.cost : config_.costs.at(requests_[i].level);
  return c;
}

// The most negative lower-level counterexample (among the results before the
// horizon) whose point no top-level request (search or confirmation, asked
// so far) has looked at yet, within distinct_tolerance. Taking the most
// negative first and skipping points near one already asked on the top
// level confirms each distinct counterexample once (greedy, so the choice is
// a pure function of the evaluations); at most confirm_limit confirmations
// per run. A prefix level's counterexamples are real already: never confirmed.
std::optional<Request> Engine::next_confirmation(size_t horizon) const {
  const uint32_t top = config_.top_level();
  size_t done = 0;
  for (const auto &r : requests_) done += r.phase == Phase::confirm;
  if (config_.confirm_limit && done >= *config_.confirm_limit) return std::nullopt;
  if (!affordable(config_.costs.at(top), false, horizon)) return std::nullopt;
  // Failures that count as counterexamples come first (they are as bad as it gets).
  auto rank = [](const Evaluation &e) { return e.result.ok() ? e.result.robustness : -INFINITY; };
  const Evaluation *best = nullptr;
  for (size_t i = 0; i < horizon; ++i) {
    const Evaluation &e = evaluations_[i];
    if (e.request.level == top || config_.is_prefix_level(e.request.level) || e.request.phase == Phase::confirm ||
        !is_counterexample(e.result, config_.on_failure))
      continue;
    if (best && !(rank(e) < rank(*best))) continue;  // ties: the earlier one
    bool seen = false;
    for (const auto &t : requests_)
      if (t.level == top && (t.confirms == e.index || same_point(t.x, e.request.x, config_))) {
        seen = true;
        break;
      }
    if (!seen) best = &e;
  }
  if (!best) return std::nullopt;
  Request r;
  r.phase = Phase::confirm;
  r.iteration = best->request.iteration;
  r.level = top;
  r.x = best->request.x;
  r.seed = derive_seed(config_.seed, Stream::Confirm, best->index);
  r.confirms = best->index;
  return r;
}

std::optional<Request> Engine::decide(size_t index, size_t horizon) {
  const bool confirming = config_.method == MethodKind::mfbo && config_.num_levels() > 1;

  // The initial design first (in design order).
  size_t initial_asked = 0, search_asked = 0;
  for (const auto &r : requests_) {
    initial_asked += r.phase == Phase::initial;
    search_asked += r.phase == Phase::search;
  }
  if (initial_asked < design_.size()) {
    Request r;
    r.phase = Phase::initial;
    r.level = design_[initial_asked].first;
    r.x = design_[initial_asked].second;
    r.seed = derive_seed(config_.seed, Stream::Evaluation, index);
    return r;
  }
  if (confirming && config_.confirm == ConfirmWhen::immediately)
    if (auto r = next_confirmation(horizon)) return r;

  const int iteration = static_cast<int>(search_asked) + 1;
  if (!search_over_ && iteration <= config_.budget.iterations) {
    const double cheapest = config_.method == MethodKind::mfbo ? *std::min_element(config_.costs.begin(), config_.costs.end())
                                                     : config_.costs.back();
    if (affordable(cheapest, true, horizon)) {
      Request r;
      r.phase = Phase::search;
      r.iteration = iteration;
      r.seed = derive_seed(config_.seed, Stream::Evaluation, index);
      if (config_.method == MethodKind::random) {
        r.level = config_.top_level();
        r.x = uniform_point(config_, iteration);
      } else {
        try {
          const Proposal p = proposer_->propose(observations(horizon), iteration,
                                                derive_seed(config_.seed, Stream::Acquisition, static_cast<uint64_t>(iteration)));
          r.x = p.x;
          r.level = p.level;
          r.fit_time = p.fit_time;
          r.acq_time = p.acq_time;
          r.level_scales = p.level_scales;
        } catch (const Interrupted &) {
          throw;  // a stop request (Ctrl-C), not a failed proposal: nothing is recorded
        } catch (const std::exception &e) {
          // A failed proposal (a fit that breaks down, an acquisition
          // returning NaN) costs its iteration, never the run: the random
          // method's point for this iteration is evaluated instead, and the
          // reason goes to the journal. Deterministic, so a resume repeats it.
          r.level = config_.top_level();
          r.x = uniform_point(config_, iteration);
          r.proposal_failure = e.what();
        }
      }
      if (affordable(config_.costs.at(r.level), true, horizon)) return r;
    }
    search_over_ = true;  // the cost budget cannot pay for the next evaluation
  }
  search_over_ = true;
  if (confirming && config_.confirm != ConfirmWhen::never)
    if (auto r = next_confirmation(horizon)) return r;
  return std::nullopt;
}

std::vector<Request> Engine::ask(size_t max) {
  std::vector<Request> out;
  while (out.size() < max) {
    const size_t index = requests_.size();
    const size_t horizon = index + 1 >= config_.batch ? index + 1 - config_.batch : 0;
    if (!std::all_of(told_.begin(), told_.begin() + static_cast<long>(horizon), [](bool t) { return t; })) break;
    std::optional<Request> r = decide(index, horizon);
    if (!r && horizon < index) {
      // Nothing by the window's rule: decide again once everything is told.
      if (outstanding() > 0) break;
      r = decide(index, index);
    }
    if (!r) break;
    r->index = index;
    requests_.push_back(*r);
    told_.push_back(false);
    out.push_back(std::move(*r));
  }
  return out;
}

std::optional<Request> Engine::ask() {
  for (size_t i = 0; i < requests_.size(); ++i)
    if (!told_[i]) return requests_[i];
  auto next = ask(1);
  if (next.empty()) return std::nullopt;
  return next.front();
}

size_t Engine::outstanding() const { return static_cast<size_t>(std::count(told_.begin(), told_.end(), false)); }

void Engine::tell(const Request &request, const EvalResult &result) {
  if (request.level >= config_.num_levels())
    throw RuntimeError("engine: level " + std::to_string(request.level) + " out of range");
  if (request.index > requests_.size())
    throw RuntimeError("engine: request " + std::to_string(request.index) + " told before request " +
                       std::to_string(requests_.size()) + " was asked");
  if (request.index == requests_.size()) {  // read back from a journal
    requests_.push_back(request);
    told_.push_back(false);
  }
  if (told_[request.index]) throw RuntimeError("engine: request " + std::to_string(request.index) + " told twice");
  told_[request.index] = true;
  Evaluation e;
  e.index = request.index;
  e.request = requests_[request.index];
  e.result = result;
  const auto at = std::upper_bound(evaluations_.begin(), evaluations_.end(), e.index,
                                   [](size_t i, const Evaluation &x) { return i < x.index; });
  evaluations_.insert(at, std::move(e));
  // A confirmation after the search means the search had ended.
  if (request.phase == Phase::confirm && config_.confirm == ConfirmWhen::end) search_over_ = true;
}

}  // namespace mfal::campaign
