#include "acquisition/next_point.hpp"

#include "acquisition/local_search.hpp"
#include "acquisition/space_filling.hpp"
#include "common/errors.hpp"

#include <mfal/cpp/model_view.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <list>
#include <numeric>
#include <random>
#include <string>
#include <utility>

namespace mfal::acquisition {
namespace {

struct Point {
  std::vector<double> u;  // unit-cube coordinates
  uint32_t level;
  double value;
  bool perturbed;
};

struct Box {
  std::vector<double> lower, width;
  void to_x(const double *u, double *x) const {
    for (size_t j = 0; j < lower.size(); ++j) x[j] = std::clamp(lower[j] + u[j] * width[j], lower[j], lower[j] + width[j]);
  }
  std::vector<double> to_x(const std::vector<double> &u) const {
    std::vector<double> x(u.size());
    to_x(u.data(), x.data());
    return x;
  }
  std::vector<double> to_u(const std::vector<double> &x) const {
    std::vector<double> u(x.size());
    for (size_t j = 0; j < x.size(); ++j) u[j] = std::clamp((x[j] - lower[j]) / width[j], 0.0, 1.0);
    return u;
  }
};

struct Observed {
  std::vector<double> u;
  uint32_t level;
  double y;
};

bool is_duplicate(const std::vector<double> &u, uint32_t level, const std::vector<Observed> &data, double tol) {
  for (const auto &o : data) {
    if (o.level != level) continue;
    double dist = 0.0;
    for (size_t j = 0; j < u.size(); ++j) dist = std::max(dist, std::abs(u[j] - o.u[j]));
    if (dist <= tol) return true;
  }
  return false;
}

std::vector<uint32_t> allowed_levels(const mfal::sdk::ModelView &model, const plugin::AcquisitionInstance &acq,
                                     const NextPointOptions &options) {
  const uint32_t top = model.top_level();
  std::vector<uint32_t> levels = options.levels;
  if (levels.empty())
    for (uint32_t l = 0; l <= top; ++l) levels.push_back(l);
  for (uint32_t l : levels)
    if (l > top)
      throw InputError("acquisition: level " + std::to_string(l) + " is out of range (the model has " +
                       std::to_string(top + 1) + " levels)");
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  if (acq.top_level_only()) {
    if (std::find(levels.begin(), levels.end(), top) == levels.end())
      throw InputError("acquisition '" + acq.manifest().id + "' evaluates the top level only, which is not allowed here");
    levels = {top};
  }
  return levels;
}

// The objective at `count` unit-cube points (row-major) in one call, or
// empty when the plugin has no batched evaluate (then f runs per point).
using UnitBatch = std::function<void(const std::vector<double> &us, size_t count, double *values)>;

// One level: the objective on a seeded Latin hypercube of num_candidates
// points (one batched call when offered), then local maximisations from the
// best num_starts of them and from the best observed points; returns the
// local results, then the candidates.
std::vector<Point> search_level(const UnitObjective &f, const UnitBatch &batch, bool gradient, uint32_t level,
                                size_t dim, const std::vector<Observed> &data,
                                const std::vector<size_t> &observed_starts, const NextPointOptions &options) {
  const std::vector<double> lhs = latin_hypercube(options.num_candidates, dim, derive_seed(options.seed, 1 + level));
  std::vector<double> values(options.num_candidates);
  if (batch) batch(lhs, options.num_candidates, values.data());
  std::vector<Point> candidates;
  for (size_t i = 0; i < options.num_candidates; ++i) {
    std::vector<double> u(lhs.begin() + i * dim, lhs.begin() + (i + 1) * dim);
    const double v = batch ? values[i] : f(u, nullptr);
    candidates.push_back({std::move(u), level, v, false});
  }
  std::vector<size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return candidates[a].value > candidates[b].value; });
  // The starts and their values under f, bit for bit: a candidate's value
  // is that when f computed it; a batched one may differ by rounding (and
  // would change the local search's path), so it is computed again.
  std::vector<std::pair<std::vector<double>, double>> starts;
  for (size_t i = 0; i < std::min(options.num_starts, order.size()); ++i) {
    const Point &c = candidates[order[i]];
    starts.emplace_back(c.u, batch ? f(c.u, nullptr) : c.value);
  }
  for (size_t i : observed_starts) starts.emplace_back(data[i].u, f(data[i].u, nullptr));
  std::vector<Point> points;
  for (const auto &[u0, value0] : starts) {
    const LocalResult r = maximise_locally(f, gradient, u0, value0, options.max_evaluations);
    points.push_back({r.u, level, r.value, false});
  }
  points.insert(points.end(), candidates.begin(), candidates.end());
  return points;
}

using LevelObjective = std::function<double(const std::vector<double> &u, uint32_t level)>;

// The first of `points` (best first) that duplicates no observation; a
// duplicate is replaced by a seeded perturbation, which competes with the
// rest by its own value under f.
Point first_new_point(std::vector<Point> points, const LevelObjective &f, const std::vector<Observed> &data,
                      const NextPointOptions &options) {
  std::list<Point> queue(points.begin(), points.end());
  std::mt19937_64 rng(derive_seed(options.seed, 1u << 20));
  const double tol = options.duplicate_tolerance;
  while (!queue.empty()) {
    Point p = std::move(queue.front());
    queue.pop_front();
    if (!is_duplicate(p.u, p.level, data, tol)) return p;
    if (p.perturbed) continue;
    // Move every axis by 2..10 tolerances (away from a box face if need be),
    // so the max-norm distance to the observation exceeds the tolerance.
    for (size_t j = 0; j < p.u.size(); ++j) {
      const uint64_t bits = rng();
      double step = (2.0 + 8.0 * static_cast<double>(bits >> 12) * 0x1.0p-52) * tol;
      if (bits & 1u) step = -step;
      if (p.u[j] + step < 0.0 || p.u[j] + step > 1.0) step = -step;
      p.u[j] = std::clamp(p.u[j] + step, 0.0, 1.0);
    }
    p.value = f(p.u, p.level);
    p.perturbed = true;
    auto at = std::find_if(queue.begin(), queue.end(), [&](const Point &q) { return q.value < p.value; });
    queue.insert(at, std::move(p));
  }
  throw RuntimeError("acquisition: every candidate point duplicates an observation");
}

}  // namespace

Proposal next_point(const mfal_model_api &model_api, plugin::AcquisitionInstance &acquisition,
                    const NextPointOptions &options) {
  const mfal::sdk::ModelView model(&model_api);
  const size_t d = model.dim();
  Box box;
  std::vector<double> upper;
  model.bounds(box.lower, upper);
  box.width.resize(d);
  for (size_t j = 0; j < d; ++j) {
    box.width[j] = upper[j] - box.lower[j];
    if (!(box.width[j] > 0.0)) throw InputError("acquisition: the search box is empty along axis " + std::to_string(j));
  }
  const std::vector<uint32_t> levels = allowed_levels(model, acquisition, options);

  std::vector<Observed> data(model.num_observations());
  for (size_t i = 0; i < data.size(); ++i) {
    std::vector<double> x;
    model.observation(i, x, data[i].level, data[i].y);
    data[i].u = box.to_u(x);
  }
  // The best observed points (lowest y at any level) seed local searches.
  std::vector<size_t> by_y(data.size());
  std::iota(by_y.begin(), by_y.end(), 0);
  std::stable_sort(by_y.begin(), by_y.end(), [&](size_t a, size_t b) { return data[a].y < data[b].y; });
  by_y.resize(std::min(by_y.size(), options.num_observed_starts));

  const auto throw_if_stopped = [&] {
    if (options.stop && options.stop->load(std::memory_order_relaxed)) throw SearchStopped();
  };
  acquisition.prepare(model_api, derive_seed(options.seed, 0));
  if (options.prepared) *options.prepared = true;
  auto acquisition_at = [&](uint32_t level) -> UnitObjective {
    return [&, level](const std::vector<double> &u, double *grad) {
      throw_if_stopped();
      const std::vector<double> x = box.to_x(u);
      const double v = acquisition.evaluate(x.data(), d, level, grad);
      if (grad)
        for (size_t j = 0; j < d; ++j) grad[j] *= box.width[j];  // d/du = d/dx · width
      return v;
    };
  };
  auto acquisition_batch_at = [&](uint32_t level) -> UnitBatch {
    if (!acquisition.has_batch() || !options.batched_candidates) return {};
    return [&, level](const std::vector<double> &us, size_t count, double *values) {
      throw_if_stopped();
      std::vector<double> xs(count * d);
      for (size_t i = 0; i < count; ++i) box.to_x(us.data() + i * d, xs.data() + i * d);
      const std::vector<uint32_t> at(count, level);
      acquisition.evaluate_batch(xs.data(), count, d, at.data(), values, nullptr);
    };
  };
  std::vector<Point> points;
  for (uint32_t level : levels) {
    std::vector<Point> p = search_level(acquisition_at(level), acquisition_batch_at(level), acquisition.has_gradient(),
                                        level, d, data, by_y, options);
    points.insert(points.end(), p.begin(), p.end());
  }

  // A flat acquisition (one that does not tell the points apart: entropy
  // search reports a confident model's negligible information as 0) says
  // nothing about where or on which level to look; then take the highest
  // allowed level's point of lowest LCB mean - kappa sd (Srinivas et al.
  // 2010), which still explores. Flatness is the spread of the values
  // relative to their magnitude, so it does not depend on the unit of y (EI
  // and LCB are in y's unit) or of the costs (a cost-aware value is compared
  // before its division by the level's cost).
  const bool per_cost = acquisition.flags() & MFAL_ACQ_COST_AWARE;
  double highest = -HUGE_VAL, lowest = HUGE_VAL;
  for (const auto &p : points) {
    const double v = p.value * (per_cost ? model.cost(p.level) : 1.0);
    highest = std::max(highest, v);
    lowest = std::min(lowest, v);
  }
  const double magnitude = std::max(std::abs(highest), std::abs(lowest));
  if (options.flat_tolerance >= 0.0 && highest - lowest <= options.flat_tolerance * magnitude) {
    const uint32_t level = levels.back();
    const UnitObjective lcb = [&, level](const std::vector<double> &u, double *) {
      throw_if_stopped();
      const std::vector<double> x = box.to_x(u);
      double mean, var;
      model.predict(x.data(), level, mean, var);
      return -(mean - options.fallback_kappa * std::sqrt(std::max(var, 0.0)));
    };
    std::vector<Point> fallback = search_level(lcb, {}, false, level, d, data, by_y, options);
    std::stable_sort(fallback.begin(), fallback.end(), [](const Point &a, const Point &b) { return a.value > b.value; });
    const Point p = first_new_point(
        std::move(fallback), [&](const std::vector<double> &u, uint32_t) { return lcb(u, nullptr); }, data, options);
    const std::vector<double> x = box.to_x(p.u);
    return {x, level, acquisition.evaluate(x.data(), d, level, nullptr)};
  }

  // Levels whose best values are within level_tie_tolerance (relative) of
  // the best overall count as tied: the highest of them wins, since a
  // top-level evaluation is the one that can falsify.
  std::stable_sort(points.begin(), points.end(), [](const Point &a, const Point &b) {
    return a.value > b.value || (a.value == b.value && a.level > b.level);
  });
  const double tie = points.front().value - options.level_tie_tolerance * std::abs(points.front().value);
  for (size_t i = 1; i < points.size() && points[i].value >= tie; ++i)
    if (points[i].level > points.front().level) std::rotate(points.begin(), points.begin() + i, points.begin() + i + 1);
  const Point p = first_new_point(
      std::move(points), [&](const std::vector<double> &u, uint32_t level) { return acquisition_at(level)(u, nullptr); },
      data, options);
  return {box.to_x(p.u), p.level, p.value};
}

}  // namespace mfal::acquisition
