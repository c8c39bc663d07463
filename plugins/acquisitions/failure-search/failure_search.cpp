// Failure search: a falsification-aware multi-fidelity acquisition. Its
// value at (x, level) is the expected number of NEW distinct confirmed
// (top-level) counterexamples per unit of cost that evaluating there buys:
//
//   top level T:   phi(x) P_T(x) / c_T,       P_T = P(f_T(x) < 0)
//   lower level l: phi(x) R_l(x) / (c_l + c_T G_l(x))
//
// where (R_l, G_l) is the one-step lookahead "probe level l at x, then
// evaluate the top level at x iff the updated P_T is at least
// confirm_threshold" (lookahead.hpp): a lower level earns value only through
// what it tells about the TOP level's sign at x (its posterior correlation
// with f_T under the AR1 model), so an uninformative or lying level is
// worth less than going to the top directly, and a confirmation is just a
// top-level candidate valued like any other. phi(x) = prod_j (1 -
// w exp(-|x - c_j|^2 / 2 r^2)) penalises the neighbourhood of every confirmed
// counterexample c_j (distances in fractions of the box widths, r =
// penalty_radius; local penalisation, Gonzalez et al. 2016), so later picks
// go to other failure modes. Why this and not mfEGRA's two stages: see
// README.md. Deterministic (no random draw), invariant under y -> a y.
//
// The evidence gate (with lower levels only): a top-level run directly at x
// is worth phi P_T e(x) / c_T, e(x) = f + (1 - f) max_i exp(-|x - x_i|^2 /
// 2 d s^2) over the FAILING observations x_i of any level (box fractions, d
// dimensions: s = evidence_radius is an RMS distance per dimension; f =
// evidence_floor). Before any observed failure, and far from every one, the
// fit's P_T is an extrapolation (cart-pole, 7-D, from 4 cheap points: means
// below the smallest robustness observed, P ~ 1 at box corners that run safe
// at +0.9); the probe-then-confirm plan is not gated, so there the cheap
// level is asked first, and the plan's confirmation (the top level within the
// campaign's distinct tolerance of a lower-level observation) has e = 1. The
// floor keeps the rest of the box reachable when no level ever fails.
// Measured in README.md.
// Config: confirm_threshold (0.5, in [0.5, 0.99]), penalty_radius (0.2),
// penalty_depth w (1: nothing left at a confirmed point; below 1 a share of
// the value stays, trading regions for counterexamples per cost),
// quadrature_intervals (48, even), evidence_radius (1; 0: no gate),
// evidence_floor (0.05, in [0, 1]), trust_radius (0.2; 0: trust the model
// alone) and trust_prior (2): level_trust.hpp, phase ("coverage", the
// default: this value throughout; "auto": phase.hpp's rule, a search for any
// failure before the first one is seen, the falsify preset's; "search": the
// search value throughout; search_balance, true: phase.hpp's spend balance
// in the search phase; probe_lead, false: its other side, the falsify
// preset's), region_discount (0, off;
// in [0, 1]: region_discount.hpp), probe_cost_floor (1/30: a lower level's
// cost counts as at least this share of the top level's, probe_cost),
// skip_refuted (false; the falsify preset's true: refuted.hpp), trust_share
// (0, no cap: level_share.hpp), explore_share (0, off; the falsify preset's
// 0.25: exploration.hpp), explore_doubt (0.8: exploration.hpp's level rule),
// evidence_trust (false; true: a lower level's failures weigh on the gate
// by its confirmed and refuted counterexamples, level_evidence.hpp).
// A level whose counterexamples the host counts as found (a prefix level)
// is valued by prefix_levels.hpp's rule once it has one.
#include <mfal/cpp/config.hpp>
#include "exploration.hpp"
#include "level_share.hpp"
#include "level_trust.hpp"
#include "lookahead.hpp"
#include "phase.hpp"
#include "prefix_levels.hpp"
#include "refuted.hpp"
#include "region_discount.hpp"
#include "predictive.hpp"

#include <mfal/plugin.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mfal::plugins::failure_search {

class FailureSearch : public mfal::sdk::Acquisition {
 public:
  explicit FailureSearch(const mfal::sdk::CreateContext &ctx) {
    const mfal::sdk::Config c(ctx.config_json(),
                                              {"confirm_threshold", "penalty_radius", "penalty_depth", "quadrature_intervals",
                                               "evidence_radius", "evidence_floor", "trust_radius", "trust_prior",
                                               "phase", "search_balance", "probe_lead", "region_discount", "probe_cost_floor",
                                               "skip_refuted", "trust_share", "explore_share", "explore_doubt",
                                               "evidence_trust"});
    threshold_ = c.number("confirm_threshold", 0.5, 0.5, 0.99);
    quantile_ = normal_quantile(threshold_);
    radius_ = c.number("penalty_radius", 0.2, 0.0, 10.0);
    depth_ = c.number("penalty_depth", 1.0, 0.0, 1.0);
    evidence_radius_ = c.number("evidence_radius", 1.0, 0.0, 10.0);
    evidence_floor_ = c.number("evidence_floor", 0.05, 0.0, 1.0);
    intervals_ = static_cast<int>(c.count("quadrature_intervals", 48, 2, 100000));
    trust_ = LevelTrust(c.number("trust_radius", 0.2, 0.0, 10.0), c.number("trust_prior", 2.0, 0.01, 1e6));
    if (intervals_ % 2) throw mfal::sdk::InvalidArgument("config: /quadrature_intervals must be even");
    phase_rule_ = parse_phase_rule(c.text("phase", "coverage"));
    balance_ = c.flag("search_balance", true);
    lead_ = c.flag("probe_lead", false);
    region_ = RegionDiscount(c.number("region_discount", 0.0, 0.0, 1.0));
    probe_floor_ = c.number("probe_cost_floor", 1.0 / 30.0, 0.0, 1.0);
    refuted_ = RefutedPoints(c.flag("skip_refuted", false));
    share_ = LevelShare(c.number("trust_share", 0.0, 0.0, 1.0));
    explore_share_ = c.number("explore_share", 0.0, 0.0, 100.0);
    explore_doubt_ = c.number("explore_doubt", 0.8, 0.5, 1.0);
    if (explore_doubt_ <= 0.5)  // 1/2 is the chance with no evidence: every level would stop at once
      throw mfal::sdk::InvalidArgument("config: /explore_doubt must be above 0.5");
    evidence_trust_ = c.flag("evidence_trust", false);
  }
  uint32_t flags() const override { return MFAL_ACQ_COST_AWARE; }

  void prepare(const mfal::sdk::ModelView &model, uint64_t /*seed: nothing is drawn*/) override {
    model_ = model;
    top_ = model.top_level();
    model.bounds(lower_, width_);
    for (size_t k = 0; k < width_.size(); ++k) width_[k] -= lower_[k];
    trust_.prepare(model, width_);
    const std::vector<FailureEvidence> answered = trust_.failures();  // per level, level_evidence.hpp
    explorable_ = explorable_levels(answered, explore_doubt_);
    share_.prepare(model, trust_.decisive());
    refuted_.prepare(model, width_);
    prefix_.prepare(model);
    confirmed_.clear();
    failures_.clear();
    failure_weight_.clear();
    gated_ = model.num_levels() > 1 && evidence_radius_ > 0.0 && trust_.any_uncut();
    std::vector<double> x;
    double y;
    probed_.clear();
    if (gated_) {
      uint32_t level;
      for (size_t i = 0; i < model.num_observations(); ++i) {
        model.observation(i, x, level, y);
        if (level != top_ && trust_.cut(level)) continue;  // level_trust.hpp: a level cut by the model is absent
        if (y < 0.0) {
          failures_.push_back(x);
          failure_weight_.push_back(evidence_trust_ && level != top_ ? failure_evidence_weight(answered[level]) : 1.0);
        }
        else if (level != top_) probed_.push_back(x);
      }
      tolerance_ = model.distinct_tolerance();
    }
    if (model.has_confirmed()) {
      for (size_t i = 0; i < model.num_confirmed(); ++i) {
        model.confirmed(i, x, y);
        confirmed_.push_back(x);
      }
    } else {  // a 1.0 host: every failing top-level observation
      uint32_t level;
      for (size_t i = 0; i < model.num_observations(); ++i) {
        model.observation(i, x, level, y);
        if (level == top_ && y < 0.0) confirmed_.push_back(x);
      }
    }
    // Gated, failures_ holds every failure of a level not cut already.
    bool failure_seen = !confirmed_.empty() || !failures_.empty();
    for (size_t i = 0; i < model.num_observations() && !failure_seen && !gated_; ++i) {
      uint32_t level;
      model.observation(i, x, level, y);
      failure_seen = y < 0.0 && !trust_.cut(level);  // a cut level's failures are absent too
    }
    phase_ = phase_of(phase_rule_, failure_seen);
    overspent_.assign(model.num_levels(), false);
    if (phase_ == Phase::search && balance_)
      overspent_ = overspent_levels(model, probe_floor_);
    const bool top_waits = phase_ == Phase::search && lead_ && model.num_levels() > 1 &&
                 top_waits_for_probes(model, [this](uint32_t l) { return probe_cost(l); }, [this](uint32_t l) {
                   return !trust_.cut(l) && !overspent_[l] && share_.allows(l);
                 });
    exploration_ = phase_ == Phase::coverage && model.num_levels() > 1 && trust_.any_uncut()
                       ? exploration_due(model, explore_share_, width_, [this](uint32_t level) { return probe_cost(level); })
                       : Exploration::off;
    if (exploration_ == Exploration::due && !any_explorable()) exploration_ = Exploration::spent;
    top_held_ = exploration_ == Exploration::due || top_waits;  // exploration.hpp; phase.hpp's probe lead
  }

  double evaluate(const double *x, uint32_t level, double * /*no gradient*/) override {
    if (level == top_ && top_held_) return 0.0;
    const double penalty = neighbourhood_penalty(x);
    if (penalty == 0.0) return 0.0;
    if (level != top_) return lower_level_value(x, level, penalty);
    double mean, var;
    model_.predict(x, top_, mean, var);
    return top_level_value(x, penalty, mean, var);
  }

  // The batch's top-level points take one batched prediction (matrix
  // products on a 1.2 host: predict's values up to rounding). A lower-level
  // point takes its own joint call, as in evaluate, so its value is
  // evaluate's bit for bit: the batched calls have no pairwise form, and
  // cross_covariance_batch's full n x n block costs more than n joints.
  void evaluate_batch(const double *xs, size_t n, const uint32_t *levels, double *values, double * /*gradients*/,
                      size_t dim) override {
    batch_xs_.clear();
    batch_index_.clear();
    for (size_t i = 0; i < n; ++i) {
      const double *x = xs + i * dim;
      if (levels[i] == top_ && top_held_) {
        values[i] = 0.0;
        continue;
      }
      values[i] = neighbourhood_penalty(x);  // the penalty until the value replaces it
      if (values[i] == 0.0) continue;
      if (levels[i] != top_) {
        values[i] = lower_level_value(x, levels[i], values[i]);
      } else {
        batch_xs_.insert(batch_xs_.end(), x, x + dim);
        batch_index_.push_back(i);
      }
    }
    const size_t m = batch_index_.size();
    if (m == 0) return;
    batch_levels_.assign(m, top_);
    batch_mean_.resize(m);
    batch_var_.resize(m);
    model_.predict_batch(batch_xs_.data(), batch_levels_.data(), m, batch_mean_.data(), batch_var_.data());
    for (size_t t = 0; t < m; ++t) {
      const size_t i = batch_index_[t];
      values[i] = top_level_value(xs + i * dim, values[i], batch_mean_[t], batch_var_[t]);
    }
  }

 private:
  // phi P_T e / c_T from the top level's posterior at x (search phase: phase.hpp).
  double top_level_value(const double *x, double penalty, double mean, double var) const {
    const double sd = std::sqrt(std::max(var, 0.0));
    if (phase_ == Phase::search)
      return search_value(std::log(penalty * evidence(x)) + search_log_top(mean, sd, model_.cost(top_)));
    return penalty * evidence(x) * failure_probability(mean, sd) / model_.cost(top_);
  }

  // phi R_l / (c_l + c_T G_l), f_l(x) and f_T(x) from one joint posterior.
  double lower_level_value(const double *x, uint32_t level, double penalty) {
    if (trust_.cut(level)) return 0.0;  // level_trust.hpp
    if (overspent_[level]) return 0.0;  // phase.hpp: the spend balance (search phase only)
    if (!share_.allows(level)) return 0.0;  // level_share.hpp
    if (exploration_ != Exploration::off && !prefix_.counts(level))  // exploration.hpp
      return exploration_ == Exploration::due && explorable(level) ? exploration_value(x, level, penalty) : 0.0;
    joint_.compute(model_, x, level);
    const double sd = std::sqrt(std::max(joint_.var_top, 0.0));
    const double observed_var = std::max(joint_.var_level, 0.0) + std::max(model_.noise_variance(level), 0.0);
    const double beta =
        observed_var > 0.0 ? trust_.skill(x, level) * joint_.cov / std::sqrt(observed_var) : 0.0;  // level_trust.hpp
    const double cost = probe_cost(level);
    if (phase_ == Phase::search)
      return search_value(std::log(penalty) +
                          std::max(search_log_probe(joint_.mean_top, sd, beta, threshold_, quantile_, intervals_,
                                                    cost, model_.cost(top_)),
                                   search_log_level_failure(joint_.mean_level, observed_var, cost,
                                                            model_.cost(top_))));
    const ProbeOutcome probe = probe_then_confirm(joint_.mean_top, sd, beta, threshold_, quantile_, intervals_);
    // Evaluated in this order (penalty * reward, then / cost) on every other
    // level: another rounding breaks near-ties otherwise and moves runs.
    if (!prefix_.counts(level)) return penalty * probe.reward / (cost + model_.cost(top_) * probe.go);
    const double plan = probe.reward / (cost + model_.cost(top_) * probe.go);
    const double found = failure_probability(joint_.mean_level, std::sqrt(std::max(joint_.var_level, 0.0))) / cost;
    return penalty * std::max(plan, found);  // prefix_levels.hpp
  }

  // exploration.hpp: whether the share may spend on `level`, and on some level.
  bool explorable(uint32_t level) const { return level >= explorable_.size() || explorable_[level]; }
  bool any_explorable() const {
    for (uint32_t l = 0; l < top_; ++l)
      if (!trust_.cut(l) && share_.allows(l) && explorable(l)) return true;
    return false;
  }

  // exploration.hpp: a probe's own failure chance away from the found
  // regions, in the log domain (never 0 where the penalty is not).
  double exploration_value(const double *x, uint32_t level, double penalty) {
    double mean, var;
    model_.predict(x, level, mean, var);
    const double observed_var = std::max(var, 0.0) + std::max(model_.noise_variance(level), 0.0);
    const double away = penalty * unconnected_.factor(model_, top_, x, confirmed_, width_) * trust_.skill(x, level);
    return search_value(std::log(away) +
                        search_log_level_failure(mean, observed_var, probe_cost(level), model_.cost(top_)));
  }

  // A lower level's cost as the value counts it: at least probe_cost_floor
  // times the top level's. Every probe is one more observation for the
  // model's fit, whose cost grows with the data; at a cost ratio of 1:100
  // the value without the floor spends a total cost of 30 top-level runs
  // on hundreds to thousands of probes (README.md, "The probe cost floor").
  double probe_cost(uint32_t level) const {
    return std::max(model_.cost(level), probe_floor_ * model_.cost(top_));
  }

  // phi(x), times the region discount where it is on; 0 at a refuted point.
  double neighbourhood_penalty(const double *x) {
    if (refuted_.near(x)) return 0.0;
    double penalty = 1.0;
    if (radius_ > 0.0)
      for (const auto &c : confirmed_) penalty *= 1.0 - depth_ * std::exp(-0.5 * box_distance2(x, c, radius_));
    if (penalty == 0.0) return 0.0;
    return penalty * region_.factor(model_, top_, x, confirmed_, width_);
  }

  // e(x) of the evidence gate (1 when it is off or with one level).
  double evidence(const double *x) const {
    if (!gated_) return 1.0;
    for (const auto &p : probed_)  // the probe-then-confirm plan's confirmation
      if (within_tolerance(x, p)) return 1.0;
    const double spread = 2.0 * static_cast<double>(width_.size()) * evidence_radius_ * evidence_radius_;
    double e = 0.0;
    if (!evidence_trust_) {
      double nearest = INFINITY;
      for (const auto &f : failures_) nearest = std::min(nearest, box_distance2(x, f, 1.0));
      e = std::exp(-nearest / spread);
    } else {  // level_evidence.hpp: each failure at its level's weight
      for (size_t i = 0; i < failures_.size(); ++i)
        e = std::max(e, failure_weight_[i] * std::exp(-box_distance2(x, failures_[i], 1.0) / spread));
    }
    return evidence_floor_ + (1.0 - evidence_floor_) * e;
  }

  // |x_k - p_k| <= tolerance * width_k in every dimension.
  bool within_tolerance(const double *x, const std::vector<double> &p) const {
    for (size_t k = 0; k < p.size(); ++k)
      if (std::abs(x[k] - p[k]) > tolerance_ * width_[k]) return false;
    return true;
  }

  // |x - c|^2 in units of scale times each box width.
  double box_distance2(const double *x, const std::vector<double> &c, double scale) const {
    double d2 = 0.0;
    for (size_t k = 0; k < c.size(); ++k) {
      const double u = (x[k] - c[k]) / (scale * width_[k]);
      d2 += u * u;
    }
    return d2;
  }

  double threshold_ = 0.5, quantile_ = 0.0, radius_ = 0.2, depth_ = 1.0, evidence_radius_ = 1.0,
         evidence_floor_ = 0.05;
  double tolerance_ = 0.0;  // the campaign's distinct tolerance (box fractions)
  bool gated_ = false;
  int intervals_ = 48;
  PhaseRule phase_rule_ = PhaseRule::coverage;
  Phase phase_ = Phase::coverage;
  bool balance_ = true;          // phase.hpp's spend balance in the search phase
  bool lead_ = false;            // phase.hpp's probe lead (config probe_lead)
  bool top_held_ = false;        // a top-level run is worth 0 this iteration (exploring, or the lead)
  double explore_share_ = 0.0;   // exploration.hpp
  double explore_doubt_ = 0.8;   // exploration.hpp: explorable_levels
  std::vector<bool> explorable_;  // per lower level
  Exploration exploration_ = Exploration::off;  // exploration.hpp: off, due (this iteration probes) or spent
  RegionDiscount unconnected_{1.0};  // exploration.hpp's 1 - connected(x)
  std::vector<bool> overspent_;  // per level, in the search phase
  mfal::sdk::ModelView model_;
  uint32_t top_ = 0;
  std::vector<double> lower_, width_;
  std::vector<std::vector<double>> confirmed_;
  std::vector<std::vector<double>> failures_;  // failing observations of any level, when gated
  std::vector<double> failure_weight_;         // each one's weight for the gate (evidence_trust)
  bool evidence_trust_ = false;                // level_evidence.hpp's weights on the gate
  std::vector<std::vector<double>> probed_;    // the other lower-level observations, when gated
  LevelTrust trust_{0.0, 1.0};  // the constructor sets the configured one
  PrefixLevels prefix_;
  RegionDiscount region_{0.0};
  RefutedPoints refuted_{false};
  LevelShare share_{0.0};
  double probe_floor_ = 1.0 / 30.0;
  acquisition::LevelAndTop joint_;
  std::vector<double> batch_xs_, batch_mean_, batch_var_;  // evaluate_batch's top-level points
  std::vector<size_t> batch_index_;
  std::vector<uint32_t> batch_levels_;
};

}  // namespace mfal::plugins::failure_search

MFAL_PLUGIN(mfal::plugins::failure_search::FailureSearch, "failure-search", "1.0.0",
            "Expected new distinct confirmed counterexamples per unit cost: top-level failure probability, "
            "lower levels through a probe-then-confirm lookahead, confirmed neighbourhoods penalised")
