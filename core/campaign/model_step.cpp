#include "campaign/model_step.hpp"

#include "acquisition/next_point.hpp"
#include "campaign/seeds.hpp"
#include "campaign/tree_surrogate.hpp"
#include "common/errors.hpp"
#include "model/fit.hpp"
#include "model/fit_subset.hpp"
#include "model/level_cut.hpp"
#include "model/level_scale_choice.hpp"
#include "model/refit_gain.hpp"
#include "model/sparse_gp.hpp"

#include <mfal/cpp/errors.hpp>
#include "model/model_api.hpp"
#include "model/multifidelity_gp.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <numeric>
#include <optional>

namespace mfal::campaign {

namespace {

using Clock = std::chrono::steady_clock;

// Every this many scheduled refits of the sparse model, one from the full
// start set instead of the previous optimum (docs/sparse-model.md).
constexpr int kFullFitEvery = 10;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The distinct confirmed counterexamples the acquisition sees (ABI 1.1):
// top-level (and prefix-level) evaluations with robustness < 0 in journal
// order, a point within the campaign's distinct_tolerance of an earlier one
// skipped (the rule of counterexamples.json).
model::ConfirmedSet confirmed_set(const Observations &data, uint32_t top, const EngineConfig &rule) {
  model::ConfirmedSet set;
  set.distinct_tolerance = rule.distinct_tolerance;
  for (size_t i = 0; i < data.size(); ++i) {
    if ((data.level[i] != top && !rule.is_prefix_level(data.level[i])) || !(data.y[i] < 0.0)) continue;
    bool fresh = true;
    for (const auto &p : set.x) fresh = fresh && !same_point(p, data.x[i], rule);
    if (!fresh) continue;
    set.x.push_back(data.x[i]);
    set.y.push_back(data.y[i]);
  }
  return set;
}

// The flat-acquisition fallback explores as widely as the campaign asked:
// the acquisition's own kappa when it has one (lcb, entropy search's LCB
// proposal), else next_point's default.
double configured_kappa(const MethodSpec &m) {
  const auto kappa = m.acquisition_config.find("kappa");
  return kappa != m.acquisition_config.end() && kappa->is_number() ? kappa->get<double>()
                                                                   : acquisition::NextPointOptions{}.fallback_kappa;
}

class BoProposer final : public Proposer {
 public:
  BoProposer(const Campaign &c, const MethodSpec &m, const ProposerSpace &space,
             plugin::AcquisitionInstance acquisition, uint64_t seed, const std::atomic<bool> *stop)
      : multi_(m.kind == MethodKind::mfbo), top_(static_cast<uint32_t>(space.costs.size() - 1)), seed_(seed), stop_(stop),
        lower_(space.lower), upper_(space.upper),
        kernel_(c.model.kernel),
        refit_(c.model.refit), refit_every_(c.model.refit_every), restarts_(c.model.restarts),
        refit_gain_(c.model.refit_gain), approximation_(c.model.approximation),
        sparse_above_(static_cast<size_t>(c.model.sparse_above)),
        inducing_points_(static_cast<size_t>(c.model.inducing_points)),
        fit_points_(static_cast<size_t>(c.model.fit_points)),
        priors_(c.model.fit == HyperparameterFit::map), per_predicate_(c.model.type == ModelType::per_predicate),
        tree_(space.tree), num_predicates_(space.num_predicates), acquisition_(std::move(acquisition)),
        optimizer_(m.optimizer), fallback_kappa_(configured_kappa(m)), batch_(static_cast<size_t>(m.batch)) {
    distinct_rule_.lower = lower_;
    distinct_rule_.upper = upper_;
    distinct_rule_.distinct_tolerance = c.distinct_tolerance;
    if (multi_) distinct_rule_.prefix_levels = space.prefix_levels;
    const auto &all = space.costs;
    costs_ = multi_ ? all : std::vector<double>{all.back()};
    width_.resize(static_cast<long>(lower_.size()));
    for (size_t k = 0; k < lower_.size(); ++k) width_[static_cast<long>(k)] = upper_[k] - lower_[k];
    // "auto" starts every fit from the constant form and may end in the linear one.
    level_scale_.kind =
        c.model.level_scale == model::LevelScaleSetting::linear ? model::LevelScale::linear : model::LevelScale::constant;
    for (size_t k = 0; k < lower_.size(); ++k) {
      level_scale_.centre.push_back(0.5 * (lower_[k] + upper_[k]));
      level_scale_.width.push_back(upper_[k] - lower_[k]);
    }
    choose_scale_ = multi_ && c.model.level_scale == model::LevelScaleSetting::automatic;
    level_cut_ = multi_ ? c.model.level_cut : model::LevelCut::none;
    if (per_predicate_ && num_predicates_ == 0)
      throw InputError(c.file.string() + ": /model/type: the specification has no predicates to model one by one");
  }

  Proposal propose(const Observations &data, int iteration, uint64_t seed) override {
    try {
      return decide(data, iteration, seed);
    } catch (const model::FitStopped &) {
      throw Interrupted("interrupted");  // Ctrl-C during a fit: nothing of it is cached or recorded
    } catch (const acquisition::SearchStopped &) {
      throw Interrupted("interrupted");  // or during the acquisition search
    }
  }

 private:
  Proposal decide(const Observations &data, int iteration, uint64_t seed) {
    // The rows the model sees (bo: the top level only, as its level 0).
    std::vector<size_t> rows;
    for (size_t i = 0; i < data.size(); ++i)
      if (multi_ || data.level[i] == top_) rows.push_back(i);
    const uint32_t levels = multi_ ? top_ + 1 : 1;
    const size_t d = lower_.size();
    // The last scheduled refit iteration (refit "always": the iteration whose
    // data the hyperparameters are fitted to).
    const int refit_at = iteration - (iteration - 1) % refit_every_;
    model::RowMatrix x(static_cast<long>(rows.size()), static_cast<long>(d));
    std::vector<uint32_t> lv;
    for (size_t r = 0; r < rows.size(); ++r) {
      for (size_t k = 0; k < d; ++k) x(static_cast<long>(r), static_cast<long>(k)) = data.x[rows[r]][k];
      lv.push_back(multi_ ? data.level[rows[r]] : 0);
    }
    auto target = [&](size_t component, size_t row) {
      return per_predicate_ ? data.predicates[rows[row]].at(component) : data.y[rows[row]];
    };

    const auto t_fit = Clock::now();
    const size_t num_components = per_predicate_ ? num_predicates_ : 1;
    std::vector<std::shared_ptr<const model::Surrogate>> gps;
    std::vector<Eigen::VectorXd> targets;
    std::vector<model::LevelScale> level_scales;  // "auto": the form each component's fit kept
    // The exact GP that fits the hyperparameters to the first `count` rows
    // of component comp: all of them, or for the sparse model the subset of
    // model/fit_subset.hpp (hyperparameters first: each setter factorises,
    // and the empty model's factorisation is free, so the data are
    // factorised once).
    auto model_of = [&](size_t comp, size_t count, const model::Ar1Hyperparameters *h) {
      std::vector<size_t> use(count);
      std::iota(use.begin(), use.end(), size_t{0});
      if (sparse_at(count))
        use = model::fit_subset(std::vector<uint32_t>(lv.begin(), lv.begin() + static_cast<long>(count)), levels,
                                fit_points_);
      model::MultiFidelityGp gp(d, levels, kernel_, h ? h->form : level_scale_);
      if (h) gp.set_hyperparameters(*h);
      model::RowMatrix xu(static_cast<long>(use.size()), static_cast<long>(d));
      std::vector<uint32_t> lu;
      Eigen::VectorXd y(static_cast<long>(use.size()));
      for (size_t r = 0; r < use.size(); ++r) {
        xu.row(static_cast<long>(r)) = x.row(static_cast<long>(use[r]));
        lu.push_back(lv[use[r]]);
        y[static_cast<long>(r)] = target(comp, use[r]);
      }
      gp.set_data(xu, lu, y);
      return gp;
    };
    // How many of the rows the proposal of iteration `it` saw (the
    // evaluations q or more requests before it: every evaluation before it
    // when q = 1).
    auto rows_seen_at = [&](int it) {
      const size_t cut = visible_to(data, it);
      size_t count = 0;
      while (count < rows.size() && data.index[rows[count]] < cut) ++count;
      return count;
    };
    // The fit of iteration `at`: the data it saw, seeded by it; from the
    // previous optimum alone when `previous` is given (model/fit.hpp:
    // from_previous_optimum), with the full start set should that fail.
    // Both paths fit with the level cut (level_cut.hpp; none: a plain fit),
    // so a warm refit decides the cut again rather than freeing a cut scale.
    auto fit_at = [&](int at, size_t comp, const model::Ar1Hyperparameters *previous) {
      if (previous) {
        try {
          model::MultiFidelityGp fit_gp = model_of(comp, rows_seen_at(at), previous);
          model::fit_cutting_levels(fit_gp, width_, model::from_previous_optimum(fit_options(at, comp)),
                                    distinct_rule_.prefix_levels, level_cut_);
          return fit_gp;
        } catch (const sdk::NumericalError &) {
        }
      }
      model::MultiFidelityGp fit_gp = model_of(comp, rows_seen_at(at), nullptr);
      if (choose_scale_) {
        model::LevelScaleForm linear = level_scale_;
        linear.kind = model::LevelScale::linear;
        return model::fit_either_level_scale(fit_gp, linear, width_, fit_options(at, comp));
      }
      model::fit_cutting_levels(fit_gp, width_, fit_options(at, comp), distinct_rule_.prefix_levels, level_cut_);
      return fit_gp;
    };
    // Whether the scheduled refit of iteration `at` starts from the
    // hyperparameters in use before it: the sparse model's refits once its
    // fit subset is a sample of the data (which then changes by a row or
    // two between refits; while every row is fitted, a new one moves the
    // likelihood's modes, and following one lost falsifications), but
    // every kFullFitEvery-th one from the full start set, which also
    // bounds what a resumed run replays to reach them.
    auto warm_refit = [&](int at) {
      if (choose_scale_ || at <= refit_every_ || ((at - 1) / refit_every_) % kFullFitEvery == 0) return false;
      const size_t before = rows_seen_at(at - refit_every_);
      return sparse_at(before) && before > fit_points_;
    };
    for (size_t comp = 0; comp < num_components; ++comp) {
      const model::Ar1Hyperparameters *h = nullptr;
      int fitted_at = refit_at;  // the iteration whose refit h is
      if (refit_ == RefitPolicy::when_moved) {
        const MovedState &s =
            moved_hyperparameters(iteration, refit_at, comp, fit_at, warm_refit, model_of, rows_seen_at);
        h = &s.h;
        fitted_at = s.fitted_at;
      } else {
        h = &scheduled_hyperparameters(refit_at, comp, fit_at, warm_refit);
      }
      if (choose_scale_) level_scales.push_back(h->form.kind);
      Eigen::VectorXd y(static_cast<long>(rows.size()));
      for (size_t r = 0; r < rows.size(); ++r) y[static_cast<long>(r)] = target(comp, r);
      if (sparse_at(rows.size()))
        gps.push_back(grown_sparse(comp, fitted_at, rows_seen_at(fitted_at), x, lv, y, *h));
      else
        gps.push_back(model_for(false, x, lv, y, *h));
      targets.push_back(std::move(y));
    }
    std::shared_ptr<const model::Surrogate> surrogate;
    if (per_predicate_) {
      std::vector<double> whole;
      for (size_t r : rows) whole.push_back(data.y[r]);
      surrogate = std::make_shared<TreeSurrogate>(gps, tree_, x, lv, whole);
    } else {
      surrogate = gps.front();
    }
    const Pending pending = pending_rows(data);
    if (!pending.levels.empty()) surrogate = believe(gps, targets, surrogate, x, lv, pending);
    Proposal p;
    p.fit_time = seconds_since(t_fit);
    if (choose_scale_) p.level_scales = std::move(level_scales);

    const auto t_acq = Clock::now();
    // The acquisition may keep the table until its next prepare (model.h),
    // so the table outlives this call: the previous one is released only
    // after the acquisition has been prepared on the new one.
    auto host = std::make_unique<model::HostModel>(surrogate, costs_, lower_, upper_,
                                                   confirmed_set(data, top_, distinct_rule_));
    acquisition_.set_pending(pending.x.data(), d, pending.levels.data(), pending.levels.size());
    acquisition::NextPointOptions o;
    o.seed = seed;
    o.num_candidates = static_cast<size_t>(optimizer_.candidates);
    o.num_starts = static_cast<size_t>(optimizer_.starts);
    o.max_evaluations = static_cast<size_t>(optimizer_.max_evals);
    o.fallback_kappa = fallback_kappa_;
    o.stop = stop_;
    bool prepared = false;
    o.prepared = &prepared;
    // A failure here costs the iteration (the engine names it and falls back);
    // the table the acquisition was last prepared with is kept either way.
    const auto next = [&] {
      try {
        return acquisition::next_point(*host->api(), acquisition_, o);
      } catch (...) {
        if (prepared) host_ = std::move(host);
        throw;
      }
    }();
    host_ = std::move(host);
    p.acq_time = seconds_since(t_acq);
    p.x = next.x;
    p.level = multi_ ? next.level : top_;
    return p;
  }

  bool multi_;
  uint32_t top_;
  uint64_t seed_;
  const std::atomic<bool> *stop_;  // Ctrl-C: breaks off a fit (model/fit.hpp)
  std::vector<double> lower_, upper_, costs_;
  Eigen::VectorXd width_;
  model::KernelType kernel_;
  model::LevelScaleForm level_scale_;  // the form fits start from
  bool choose_scale_ = false;          // "auto": each refit keeps the form BIC prefers
  model::LevelCut level_cut_ = model::LevelCut::none;  // level_cut.hpp, at every refit
  RefitPolicy refit_;
  int refit_every_, restarts_;
  double refit_gain_;
  ModelApproximation approximation_;
  size_t sparse_above_, inducing_points_, fit_points_;
  bool priors_;  // MAP; false: plain maximum likelihood
  bool per_predicate_;
  std::vector<sdk::SpecNode> tree_;
  size_t num_predicates_;
  // Declared before the acquisition, so it is destroyed after it.
  std::unique_ptr<model::HostModel> host_;  // the table the acquisition was last prepared with
  plugin::AcquisitionInstance acquisition_;
  OptimizerSpec optimizer_;
  EngineConfig distinct_rule_;  // the box and distinct_tolerance, for same_point
  double fallback_kappa_;
  size_t batch_;

  // How many requests the decision of search iteration `it` saw: the ones
  // at least q before its own (failed evaluations included, so the count
  // does not move when one fails).
  size_t visible_to(const Observations &data, int it) const {
    const size_t k = static_cast<size_t>(it - 1);
    const size_t index = k < data.search_index.size() ? data.search_index[k] : data.asking;
    return index + 1 >= batch_ ? index + 1 - batch_ : 0;
  }

  struct Pending {
    std::vector<double> x;  // n x d, row-major
    std::vector<uint32_t> levels;
  };
  // The pending requests the model sees (bo: the top-level ones, as level 0).
  Pending pending_rows(const Observations &data) const {
    Pending p;
    for (const auto &r : data.pending)
      if (multi_ || r.level == top_) {
        p.x.insert(p.x.end(), r.x.begin(), r.x.end());
        p.levels.push_back(multi_ ? r.level : 0);
      }
    return p;
  }

  // Kriging believer (Ginsbourger, Le Riche & Carraro 2010): the pending
  // points join the data with the posterior mean as their value, so the
  // mean is unchanged and the variance collapses where an evaluation is
  // already on its way. It needs nothing from the acquisition, so every
  // plugin (entropy search, MES, EI, LCB, random, third-party ones built for
  // 1.0) handles batches through the same optimiser step; local penalisation
  // would need a Lipschitz constant and a positive acquisition, which
  // entropy search's and LCB's values are not in general. The fantasies are
  // the last rows of the model's data.
  std::shared_ptr<const model::Surrogate> believe(const std::vector<std::shared_ptr<const model::Surrogate>> &gps,
                                                  const std::vector<Eigen::VectorXd> &targets,
                                                  const std::shared_ptr<const model::Surrogate> &real,
                                                  const model::RowMatrix &x, const std::vector<uint32_t> &lv,
                                                  const Pending &pending) const {
    const long n = static_cast<long>(x.rows()), m = static_cast<long>(pending.levels.size()), d = x.cols();
    model::RowMatrix xs(n + m, d);
    xs.topRows(n) = x;
    for (long i = 0; i < m; ++i)
      for (long k = 0; k < d; ++k) xs(n + i, k) = pending.x[static_cast<size_t>(i * d + k)];
    std::vector<uint32_t> ls = lv;
    ls.insert(ls.end(), pending.levels.begin(), pending.levels.end());
    auto fantasy = [&](const model::Surrogate &s, const Eigen::VectorXd &observed) {
      Eigen::VectorXd y(n + m);
      y.head(n) = observed;
      for (long i = 0; i < m; ++i) {
        double mean, var;
        s.predict(&pending.x[static_cast<size_t>(i * d)], pending.levels[static_cast<size_t>(i)], mean, var, nullptr,
                  nullptr);
        y[n + i] = mean;
      }
      return y;
    };
    // The model of the observations grows by the pending rows, without a
    // refactorisation (model/multifidelity_gp.hpp, model/sparse_gp.hpp:
    // appended): O(n² m) for the exact GP, O(n k m) for the sparse one,
    // where a pending point nothing explains becomes an inducing point.
    std::vector<std::shared_ptr<const model::Surrogate>> believed;
    for (size_t c = 0; c < gps.size(); ++c) {
      const Eigen::VectorXd y = fantasy(*gps[c], targets[c]).tail(m);
      if (const auto exact = std::dynamic_pointer_cast<const model::MultiFidelityGp>(gps[c]))
        believed.push_back(exact->appended(xs.bottomRows(m), pending.levels, y));
      else
        believed.push_back(std::dynamic_pointer_cast<const model::SparseGp>(gps[c])->appended(xs.bottomRows(m),
                                                                                               pending.levels, y));
    }
    if (!per_predicate_) return believed.front();
    Eigen::VectorXd whole(n);
    for (long r = 0; r < n; ++r) {
      uint32_t level;
      double y;
      std::vector<double> xr(static_cast<size_t>(d));
      real->observation(static_cast<size_t>(r), xr.data(), level, y);
      whole[r] = y;
    }
    const Eigen::VectorXd w = fantasy(*real, whole);
    return std::make_shared<TreeSurrogate>(believed, tree_, xs, ls, std::vector<double>(w.data(), w.data() + w.size()));
  }
  // The sparse model between refits: built on the rows the refit of
  // iteration `fitted_at` saw (the first `anchor_rows`), then grown by the
  // rows since (model::SparseGp::appended: O(n m) per row, not the build's
  // O(n m²)). A function of the data and the refit iteration alone, so a
  // resumed run that appends every later row at once gets the same model
  // bit for bit; the cache lets the next iteration append only its own.
  struct GrownSparse {
    int fitted_at = 0;
    std::vector<double> h;  // packed hyperparameters
    std::shared_ptr<const model::SparseGp> model;
  };
  std::shared_ptr<const model::SparseGp> grown_sparse(size_t comp, int fitted_at, size_t anchor_rows,
                                                      const model::RowMatrix &x, const std::vector<uint32_t> &lv,
                                                      const Eigen::VectorXd &y, const model::Ar1Hyperparameters &h) {
    std::vector<double> packed(h.packed_size());
    h.pack(packed.data());
    GrownSparse &c = grown_[comp];
    const long n = x.rows();
    bool reuse = c.model && c.fitted_at == fitted_at && c.h == packed && c.model->num_observations() <= static_cast<size_t>(n);
    for (long r = 0; reuse && r < static_cast<long>(c.model->num_observations()); ++r) {
      std::vector<double> xr(static_cast<size_t>(x.cols()));
      uint32_t level;
      double yr;
      c.model->observation(static_cast<size_t>(r), xr.data(), level, yr);
      reuse = level == lv[static_cast<size_t>(r)] && yr == y[r] &&
              std::equal(xr.begin(), xr.end(), x.row(r).data());
    }
    if (!reuse) {
      const long a = std::min(static_cast<long>(anchor_rows), n);
      std::vector<uint32_t> la(lv.begin(), lv.begin() + a);
      c = {fitted_at, packed,
           std::static_pointer_cast<const model::SparseGp>(model_for(true, x.topRows(a), la, y.head(a), h))};
    }
    const long have = static_cast<long>(c.model->num_observations());
    if (have < n)
      c.model = c.model->appended(x.bottomRows(n - have), std::vector<uint32_t>(lv.begin() + have, lv.end()),
                                  y.tail(n - have));
    return c.model;
  }
  std::map<size_t, GrownSparse> grown_;  // per component

  // Whether the model of `count` observations is the sparse GP.
  bool sparse_at(size_t count) const {
    return approximation_ == ModelApproximation::sparse ||
           (approximation_ == ModelApproximation::automatic && count > sparse_above_);
  }
  // The model of the data at the given hyperparameters (set first: each
  // setter rebuilds, and the empty model's build is free).
  std::shared_ptr<const model::Surrogate> model_for(bool sparse, const model::RowMatrix &x,
                                                    const std::vector<uint32_t> &lv, const Eigen::VectorXd &y,
                                                    const model::Ar1Hyperparameters &h) const {
    const size_t d = static_cast<size_t>(x.cols());
    const uint32_t levels = h.num_levels();
    if (sparse) {
      model::SparseOptions so;
      so.max_inducing = inducing_points_;
      auto gp = std::make_shared<model::SparseGp>(d, levels, kernel_, so);
      gp->set_hyperparameters(h);
      gp->set_data(x, lv, y);
      return gp;
    }
    auto gp = std::make_shared<model::MultiFidelityGp>(d, levels, kernel_, h.form);
    gp->set_hyperparameters(h);
    gp->set_data(x, lv, y);
    return gp;
  }
  model::FitOptions fit_options(int at, size_t comp) const {
    model::FitOptions fo;
    fo.optimised_starts = static_cast<unsigned>(restarts_);
    fo.priors = priors_;
    fo.polish_evaluations = model::FitOptions::kCampaignPolishEvaluations;  // the stop is the optimum's, not the path's
    fo.seed = derive_seed(seed_, Stream::Fit, static_cast<uint64_t>(at) * 1024 + comp);
    fo.stop = stop_;
    return fo;
  }

  // Refit "always": the hyperparameters of the scheduled refit of iteration
  // `at`, from the one before it when warm_refit(at) (replayed, when not
  // cached, back to the last refit from the full start set), so they are a
  // function of the data and the iteration alone, resumed or not.
  template <class FitAt, class WarmRefit>
  const model::Ar1Hyperparameters &scheduled_hyperparameters(int at, size_t comp, FitAt &fit_at,
                                                             WarmRefit &warm_refit) {
    const auto key = std::make_pair(at, comp);
    if (const auto found = hypers_.find(key); found != hypers_.end()) return found->second;
    std::optional<model::Ar1Hyperparameters> previous;
    if (warm_refit(at)) previous = scheduled_hyperparameters(at - refit_every_, comp, fit_at, warm_refit);
    const model::MultiFidelityGp fitted = fit_at(at, comp, previous ? &*previous : nullptr);
    for (auto it = hypers_.begin(); it != hypers_.end();)  // this component's older refits
      it = it->first.second == comp && it->first.first < at ? hypers_.erase(it) : std::next(it);
    return hypers_.emplace(key, fitted.hyperparameters()).first->second;
  }

  // Refit "when-moved": the hyperparameters of the last refit and the
  // objective's curvature there (model/refit_gain.hpp), as of `iteration`.
  struct MovedState {
    int iteration;
    model::Ar1Hyperparameters h;
    Eigen::MatrixXd curvature;
    int fitted_at;  // the refit iteration h comes from
  };
  // The state at `iteration`: from the state of the previous iteration when
  // it is cached (the usual case: one gain evaluation), else replayed from
  // the last scheduled refit (`scheduled`), so the result is a function of
  // the data and the iteration alone, resumed or not.
  // A scheduled refit with warm_refit starts from the state of the
  // iteration before it (replayed back to the last full refit when not
  // cached); a refit because the data moved the optimum is the full start
  // set.
  template <class FitAt, class WarmRefit, class ModelOf, class RowsSeenAt>
  const MovedState &moved_hyperparameters(int iteration, int scheduled, size_t comp, FitAt &fit_at,
                                          WarmRefit &warm_refit, ModelOf &model_of, RowsSeenAt &rows_seen_at) {
    auto refit = [&](int at, const model::Ar1Hyperparameters *previous) {
      const model::MultiFidelityGp fitted = fit_at(at, comp, previous);
      MovedState s{at, fitted.hyperparameters(), {}, at};
      try {
        s.curvature = model::objective_curvature(fitted, width_, fit_options(at, comp));
      } catch (const sdk::NumericalError &) {
        // Unknown curvature: the floor's (refit_gain.hpp), i.e. gain ½|g|².
        const long p = static_cast<long>(s.h.packed_size());
        s.curvature = Eigen::MatrixXd::Zero(p, p);
      }
      return s;
    };
    auto found = moved_.find(comp);
    if (found == moved_.end() || found->second.iteration < scheduled || found->second.iteration > iteration) {
      std::optional<model::Ar1Hyperparameters> previous;
      if (warm_refit(scheduled))
        previous = found != moved_.end() && found->second.iteration == scheduled - 1
                       ? found->second.h
                       : moved_hyperparameters(scheduled - 1, scheduled - refit_every_, comp, fit_at, warm_refit,
                                               model_of, rows_seen_at)
                             .h;
      found = moved_.insert_or_assign(comp, refit(scheduled, previous ? &*previous : nullptr)).first;
    }
    MovedState &s = found->second;
    for (int it = s.iteration + 1; it <= iteration; ++it) {
      const model::MultiFidelityGp now = model_of(comp, rows_seen_at(it), &s.h);
      if (model::expected_refit_gain(now, width_, fit_options(it, comp), s.curvature) > refit_gain_)
        s = refit(it, nullptr);
      else
        s.iteration = it;
    }
    return s;
  }

  // Hyperparameters by (refit iteration, component): a cache of a pure
  // function of the data, so dropping it changes nothing.
  std::map<std::pair<int, size_t>, model::Ar1Hyperparameters> hypers_;
  std::map<size_t, MovedState> moved_;  // refit "when-moved", per component (a cache too)
};

}  // namespace

ProposerSpace proposer_space(const System &system) {
  return {system.space().lower, system.space().upper, system.costs(), system.specification().nodes,
          system.num_predicates(), system.prefix_levels()};
}

std::unique_ptr<Proposer> make_proposer(const Campaign &c, const MethodSpec &m, const System &system,
                                        const plugin::Registry &registry, uint64_t seed, const std::atomic<bool> *stop) {
  return make_proposer(c, m, proposer_space(system), registry, seed, stop);
}

std::unique_ptr<Proposer> make_proposer(const Campaign &c, const MethodSpec &m, const ProposerSpace &space,
                                        const plugin::Registry &registry, uint64_t seed, const std::atomic<bool> *stop) {
  try {
    registry.find(m.acquisition, "acquisition");
  } catch (const InputError &e) {
    throw InputError(c.file.string() + ": " + m.pointer + "/acquisition: " + e.what());
  }
  auto acquisition = [&] {
    try {
      return registry.create_acquisition(m.acquisition, m.acquisition_config);
    } catch (const InputError &e) {
      const std::string at = m.acquisition_config.empty() ? "/acquisition" : "/acquisition_config";
      throw InputError(c.file.string() + ": " + m.pointer + at + ": " + e.what());
    }
  }();
  return std::make_unique<BoProposer>(c, m, space, std::move(acquisition), seed, stop);
}

}  // namespace mfal::campaign
