// The bundled acquisitions, each loaded from its own .so through the
// registry, evaluated on GP models with known structure.
#include "fixture.hpp"
#include "finite_difference.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <cmath>
#include <random>

using namespace mfal::acquisition::test;
using mfal::plugin::AcquisitionInstance;

namespace {

// Forrester high level observed at six points, with the minimiser (0.757)
// in the gap between 0.55 and 0.9, where the posterior is most uncertain.
const std::vector<double> kObserved = {0.0, 0.2, 0.4, 0.55, 0.9, 1.0};
FixedModel forrester_model(double noise = 1e-8, double output_scale = 1.0) {
  std::vector<Observation> data;
  for (double x : kObserved) data.push_back({{x}, 0, output_scale * forrester(x)});
  Prior prior;
  prior.lengthscale = 0.15;
  prior.noise = noise;
  return FixedModel(1, 1, data, prior, {1.0}, {0.0}, {1.0});
}

std::vector<double> grid(int n) {
  std::vector<double> g;
  for (int i = 0; i < n; ++i) g.push_back((i + 0.5) / n);
  return g;
}

// Two instances of one plugin prepared alike: any difference between their
// values would be hidden state.
std::pair<AcquisitionInstance, AcquisitionInstance> twins(const char *id, const FixedModel &model, uint64_t seed) {
  std::pair<AcquisitionInstance, AcquisitionInstance> p(bundled().create_acquisition(id),
                                                        bundled().create_acquisition(id));
  p.first.prepare(model.api(), seed);
  p.second.prepare(model.api(), seed);
  return p;
}

}  // namespace

TEST(Acquisitions, EachLoadsFromItsOwnLibrary) {
  struct Expect {
    const char *id;
    uint32_t flags;
  };
  for (const Expect &e : {Expect{"entropy-search", MFAL_ACQ_COST_AWARE}, Expect{"mes", MFAL_ACQ_HAS_GRADIENT | MFAL_ACQ_COST_AWARE},
                          Expect{"ei", MFAL_ACQ_HAS_GRADIENT | MFAL_ACQ_TOP_LEVEL_ONLY},
                          Expect{"lcb", MFAL_ACQ_HAS_GRADIENT | MFAL_ACQ_TOP_LEVEL_ONLY},
                          Expect{"random", MFAL_ACQ_TOP_LEVEL_ONLY}}) {
    const auto &manifest = bundled().find(e.id, "acquisition");
    EXPECT_EQ(manifest.library.filename().string(), std::string("libmfal_") + e.id + ".so");
    EXPECT_TRUE(std::filesystem::exists(manifest.library));
    AcquisitionInstance acq = bundled().create_acquisition(e.id);
    EXPECT_EQ(acq.flags(), e.flags) << e.id;
  }
  EXPECT_EQ(bundled().create_acquisition("entropy-search", {{"cost_aware", false}}).flags(), 0u);
}

TEST(Acquisitions, BadConfigNamesTheOption) {
  try {
    bundled().create_acquisition("entropy-search", {{"representers", -3}});
    FAIL() << "accepted a negative representer count";
  } catch (const std::exception &e) {
    EXPECT_NE(std::string(e.what()).find("/representers"), std::string::npos) << e.what();
  }
  EXPECT_THROW(bundled().create_acquisition("mes", {{"sampels", 3}}), std::exception);
}

// Entropy search on 1-D: never negative, ~0 at an observed noiseless point,
// largest where the minimiser is uncertain.
TEST(EntropySearch, OneDimensionalShape) {
  const FixedModel model = forrester_model();
  AcquisitionInstance es = bundled().create_acquisition("entropy-search");
  es.prepare(model.api(), 7);
  const std::vector<double> xs = grid(200);
  std::vector<double> values;
  for (double x : xs) values.push_back(es.evaluate(&x, 1, 0, nullptr));
  const double top = *std::max_element(values.begin(), values.end());
  ASSERT_GT(top, 0.05);  // nats: a real amount of information somewhere
  for (double v : values) EXPECT_GE(v, 0.0);
  for (double x : kObserved) EXPECT_LT(es.evaluate(&x, 1, 0, nullptr), 1e-3 * top) << "x = " << x;

  // Where is the minimiser? Brute force: the argmin of posterior samples on
  // the grid. ES must peak inside the gap between observations that holds
  // most of that mass (with an RBF kernel a noiseless GP's derivative
  // information makes ES large everywhere near the gap, yet not at the
  // observations themselves).
  const mfal::sdk::ModelView view(&model.api());
  const size_t draws = 4000;
  std::vector<double> samples(draws * xs.size());
  const std::vector<uint32_t> levels(xs.size(), 0);
  view.sample(xs.data(), levels.data(), xs.size(), draws, 99, samples.data());
  std::vector<double> gap_mass(kObserved.size() - 1, 0.0);
  for (size_t s = 0; s < draws; ++s) {
    const auto row = samples.begin() + s * xs.size();
    const double x_min = xs[std::min_element(row, row + xs.size()) - row];
    for (size_t g = 0; g + 1 < kObserved.size(); ++g)
      if (x_min > kObserved[g] && x_min < kObserved[g + 1]) gap_mass[g] += 1.0 / draws;
  }
  const size_t gap = std::max_element(gap_mass.begin(), gap_mass.end()) - gap_mass.begin();
  ASSERT_GT(gap_mass[gap], 0.5);
  const double x_best = xs[std::max_element(values.begin(), values.end()) - values.begin()];
  EXPECT_GT(x_best, kObserved[gap]);
  EXPECT_LT(x_best, kObserved[gap + 1]);
  // ...and every other gap's peak is lower.
  for (size_t i = 0; i < xs.size(); ++i)
    if (xs[i] < kObserved[gap] || xs[i] > kObserved[gap + 1]) EXPECT_LT(values[i], 0.95 * top) << "x = " << xs[i];
}

TEST(EntropySearch, DeterministicForASeed) {
  const FixedModel model = forrester_model();
  auto [a, b] = twins("entropy-search", model, 3);
  for (double x : grid(17)) EXPECT_EQ(a.evaluate(&x, 1, 0, nullptr), b.evaluate(&x, 1, 0, nullptr));
}

TEST(EntropySearch, CostDividesTheValue) {
  std::vector<Observation> data = {{{0.1}, 0, 1.0}, {{0.6}, 0, -0.5}, {{0.3}, 1, 0.2}, {{0.9}, 1, 1.0}};
  const FixedModel model(1, 2, data, Prior{}, {1.0, 5.0}, {0.0}, {1.0});
  AcquisitionInstance aware = bundled().create_acquisition("entropy-search");
  AcquisitionInstance raw = bundled().create_acquisition("entropy-search", {{"cost_aware", false}});
  aware.prepare(model.api(), 11);
  raw.prepare(model.api(), 11);
  for (double x : {0.2, 0.45, 0.75})
    for (uint32_t level : {0u, 1u})
      EXPECT_NEAR(aware.evaluate(&x, 1, level, nullptr), raw.evaluate(&x, 1, level, nullptr) / (level ? 5.0 : 1.0),
                  1e-15);
}

// Observing a level that is independent of the top level (eta = 0) says
// nothing about the top level's minimiser.
TEST(EntropySearch, IndependentLevelGivesNoInformation) {
  std::vector<Observation> data = {{{0.1}, 0, 1.0}, {{0.6}, 0, -0.5}, {{0.3}, 1, 0.2}, {{0.9}, 1, 1.0}};
  Prior independent;
  independent.eta = 0.0;
  independent.gap_variance = 1.0;
  const FixedModel model(1, 2, data, independent, {1.0, 5.0}, {0.0}, {1.0});
  AcquisitionInstance es = bundled().create_acquisition("entropy-search");
  es.prepare(model.api(), 2);
  for (double x : {0.2, 0.45, 0.75}) {
    EXPECT_LT(es.evaluate(&x, 1, 0, nullptr), 1e-9) << "x = " << x;
    EXPECT_GT(es.evaluate(&x, 1, 1, nullptr), 1e-3) << "x = " << x;
  }
}

TEST(Mes, OneDimensionalShape) {
  const FixedModel model = forrester_model();
  AcquisitionInstance mes = bundled().create_acquisition("mes");
  mes.prepare(model.api(), 5);
  double top = 0.0;
  for (double x : grid(200)) {
    const double v = mes.evaluate(&x, 1, 0, nullptr);
    EXPECT_GE(v, 0.0);
    top = std::max(top, v);
  }
  ASSERT_GT(top, 0.01);
  for (double x : kObserved) EXPECT_LT(mes.evaluate(&x, 1, 0, nullptr), 1e-3 * top);
  double x = 0.75, far = 0.1;  // near the plausible minimum vs where f is surely high
  EXPECT_GT(mes.evaluate(&x, 1, 0, nullptr), 2.0 * mes.evaluate(&far, 1, 0, nullptr));
}

// Takeno et al.'s multi-fidelity information: a low level that is
// independent of the top level tells nothing about the minimum; a nearly
// identical one tells almost as much as the top level itself.
TEST(Mes, LowLevelInformationFollowsCorrelation) {
  std::vector<Observation> data;
  for (double x : {0.0, 0.25, 0.5, 1.0}) data.push_back({{x}, 1, forrester(x)});
  for (double x : {0.1, 0.4, 0.9}) data.push_back({{x}, 0, 0.5 * forrester(x)});
  Prior correlated;
  correlated.lengthscale = 0.15;
  correlated.gap_variance = 1e-4;
  Prior independent = correlated;
  independent.eta = 0.0;
  independent.gap_variance = 1.0;
  AcquisitionInstance mes = bundled().create_acquisition("mes", {{"cost_aware", false}});
  const double x = 0.75;
  {
    const FixedModel m(1, 2, data, correlated, {1.0, 5.0}, {0.0}, {1.0});
    mes.prepare(m.api(), 1);
    const double low = mes.evaluate(&x, 1, 0, nullptr), high = mes.evaluate(&x, 1, 1, nullptr);
    EXPECT_GT(low, 0.8 * high);
    EXPECT_LE(low, high * (1 + 1e-9));
  }
  {
    const FixedModel m(1, 2, data, independent, {1.0, 5.0}, {0.0}, {1.0});
    mes.prepare(m.api(), 1);
    EXPECT_LT(mes.evaluate(&x, 1, 0, nullptr), 1e-6);
    // The top level itself still informs (0.009 nats here, with unbiased f* samples).
    EXPECT_GT(mes.evaluate(&x, 1, 1, nullptr), 1e-3);
  }
}

// MES's gradient (top level and a lower level) against central differences
// of its value, through the .so, on a 2-D two-level model; the value asked
// with a gradient is the value without to rounding (the lower level's comes
// from predict and cross_covariance instead of one joint call).
TEST(Mes, GradientMatchesCentralDifferences) {
  std::vector<Observation> data;
  std::mt19937_64 rng(9);
  auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (int i = 0; i < 10; ++i) {
    const double a = unit(), b = unit();
    data.push_back({{a, b}, 0, 0.8 * (std::sin(5 * a) + b * b) + 0.1 * a});
  }
  for (int i = 0; i < 4; ++i) {
    const double a = unit(), b = unit();
    data.push_back({{a, b}, 1, std::sin(5 * a) + b * b});
  }
  Prior prior;
  prior.lengthscale = 0.3;
  prior.noise = 1e-4;
  prior.eta = 0.9;
  prior.gap_variance = 0.05;
  const FixedModel model(2, 2, data, prior, {1.0, 5.0}, {0.0, 0.0}, {1.0, 1.0});
  AcquisitionInstance mes = bundled().create_acquisition("mes");
  ASSERT_TRUE(mes.has_gradient());
  mes.prepare(model.api(), 3);
  int nonzero = 0;
  for (uint32_t level : {0u, 1u}) {
    for (const std::vector<double> &x : {std::vector<double>{0.31, 0.72}, std::vector<double>{0.8, 0.15},
                                         std::vector<double>{0.55, 0.5}, std::vector<double>{0.1, 0.9},
                                         std::vector<double>{0.9, 0.1}, std::vector<double>{0.95, 0.3},
                                         std::vector<double>{0.85, 0.45}}) {
      double g[2];
      const double v = mes.evaluate(x.data(), 2, level, g);
      EXPECT_NEAR(v, mes.evaluate(x.data(), 2, level, nullptr), 1e-9 * std::abs(v)) << "level " << level;
      nonzero += v > 0.0;
      for (size_t j = 0; j < 2; ++j) {
        const double fd = mfal::model::test::central_difference(
            [&](const std::vector<double> &p) { return mes.evaluate(p.data(), 2, level, nullptr); }, x, j, 1e-6);
        EXPECT_NEAR(g[j], fd, 1e-5 * std::max(std::abs(v), std::abs(fd))) << "level " << level << " axis " << j;
      }
    }
  }
  EXPECT_GE(nonzero, 10);  // most points carry information to differentiate (two are far from any minimum)
  // A batched call asked for gradients gives each point's single-call value and gradient.
  const std::vector<double> xs = {0.8, 0.15, 0.9, 0.1, 0.95, 0.3, 0.85, 0.45};
  const std::vector<uint32_t> levels = {0, 1, 0, 1};
  std::vector<double> values(4), gradients(8);
  ASSERT_TRUE(mes.has_batch());
  mes.evaluate_batch(xs.data(), 4, 2, levels.data(), values.data(), gradients.data());
  for (size_t i = 0; i < 4; ++i) {
    double g[2];
    EXPECT_EQ(values[i], mes.evaluate(&xs[2 * i], 2, levels[i], g));
    EXPECT_EQ(gradients[2 * i], g[0]);
    EXPECT_EQ(gradients[2 * i + 1], g[1]);
    EXPECT_NE(g[0], 0.0);
  }
}

// EI against direct numerical integration of E[max(best - f, 0)], and the
// gradients of EI and LCB against central differences, through the .so.
TEST(EiLcb, ValuesAndGradients) {
  std::vector<Observation> data;
  std::mt19937_64 rng(4);
  for (int i = 0; i < 8; ++i) {
    const double a = static_cast<double>(rng() >> 11) * 0x1.0p-53, b = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    data.push_back({{a, b}, 0, std::sin(5 * a) + b * b});
  }
  Prior prior;
  prior.lengthscale = 0.3;
  prior.noise = 1e-4;
  const FixedModel model(2, 1, data, prior, {1.0}, {0.0, 0.0}, {1.0, 1.0});
  const mfal::sdk::ModelView view(&model.api());
  std::vector<double> inc;
  double best;
  ASSERT_TRUE(view.incumbent(inc, best));

  AcquisitionInstance ei = bundled().create_acquisition("ei");
  AcquisitionInstance lcb = bundled().create_acquisition("lcb", {{"kappa", 1.5}});
  ei.prepare(model.api(), 0);
  lcb.prepare(model.api(), 0);
  for (const std::vector<double> &x : {std::vector<double>{0.31, 0.72}, std::vector<double>{0.8, 0.15},
                                       std::vector<double>{0.55, 0.5}}) {
    double mean, var;
    view.predict(x.data(), 0, mean, var);
    const double sd = std::sqrt(var);
    double integral = 0.0;  // midpoint rule over ±10 sd
    const int steps = 20000;
    for (int i = 0; i < steps; ++i) {
      const double f = mean + sd * (-10.0 + 20.0 * (i + 0.5) / steps);
      const double z = (f - mean) / sd;
      integral += std::max(best - f, 0.0) * std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI) * (20.0 / steps);
    }
    double grad[2];
    EXPECT_NEAR(ei.evaluate(x.data(), 2, 0, grad), integral, 1e-6 * std::max(1.0, integral));
    for (AcquisitionInstance *acq : {&ei, &lcb}) {
      double g[2];
      acq->evaluate(x.data(), 2, 0, g);
      for (size_t j = 0; j < 2; ++j) {
        const double fd = mfal::model::test::central_difference(
            [&](const std::vector<double> &p) { return acq->evaluate(p.data(), 2, 0, nullptr); }, x, j, 1e-6);
        EXPECT_NEAR(g[j], fd, 1e-5 * std::max(1.0, std::abs(fd))) << acq->manifest().id << " axis " << j;
      }
    }
    EXPECT_NEAR(lcb.evaluate(x.data(), 2, 0, nullptr), 1.5 * sd - mean, 1e-12);
  }
}

TEST(RandomAcquisition, DeterministicUniformFromXAndSeed) {
  const FixedModel model = forrester_model();
  auto [a, b] = twins("random", model, 1);
  double sum = 0.0;
  int differ = 0;
  const std::vector<double> xs = grid(1000);
  std::vector<double> first;
  for (double x : xs) {
    const double v = a.evaluate(&x, 1, 0, nullptr);
    EXPECT_EQ(v, b.evaluate(&x, 1, 0, nullptr));
    EXPECT_GE(v, 0.0);
    EXPECT_LT(v, 1.0);
    sum += v;
    first.push_back(v);
  }
  EXPECT_NEAR(sum / xs.size(), 0.5, 0.05);  // uniform: mean 1/2, sd of the mean 0.009
  b.prepare(model.api(), 2);
  for (size_t i = 0; i < xs.size(); ++i) differ += b.evaluate(&xs[i], 1, 0, nullptr) != first[i];
  EXPECT_GT(differ, 990);
}

// The unit of the output must not matter: on the Forrester model with y
// multiplied by 1e-6 ... 1e6 (the GP standardises its data, so its
// predictions scale exactly), the information measures and random give the
// same values and EI and LCB values scale with y, to 1e-7 of the largest value. Before
// EP standardised its input, entropy search at 1e3 differed by tens of
// percent. (EP's rank-one updates on the near-singular noise-free
// posterior amplify rounding to ~1e-9.)
TEST(Acquisitions, ValuesFollowTheOutputScale) {
  struct Expect {
    const char *id;
    int power;  // value ∝ scale^power
  };
  const std::vector<double> xs = grid(25);
  for (const Expect &e : {Expect{"entropy-search", 0}, Expect{"mes", 0}, Expect{"ei", 1}, Expect{"lcb", 1},
                          Expect{"random", 0}}) {
    const FixedModel unit_model = forrester_model();
    AcquisitionInstance unit = bundled().create_acquisition(e.id);
    unit.prepare(unit_model.api(), 13);
    std::vector<double> reference;
    for (double x : xs) reference.push_back(unit.evaluate(&x, 1, 0, nullptr));
    const double largest = std::abs(*std::max_element(reference.begin(), reference.end(),
                                                      [](double a, double b) { return std::abs(a) < std::abs(b); }));
    for (int p = -6; p <= 6; ++p) {
      const double s = std::pow(10.0, p);
      const FixedModel model = forrester_model(1e-8, s);
      AcquisitionInstance acq = bundled().create_acquisition(e.id);
      acq.prepare(model.api(), 13);
      const double factor = std::pow(s, e.power);
      double worst = 0.0;
      for (size_t i = 0; i < xs.size(); ++i) {
        const double v = acq.evaluate(&xs[i], 1, 0, nullptr) / factor;
        worst = std::max(worst, std::abs(v - reference[i]) / largest);
        EXPECT_NEAR(v, reference[i], 1e-7 * largest) << e.id << " at scale 1e" << p << ", x = " << xs[i];
      }
      std::printf("%s at scale 1e%+d: largest relative deviation %.1e\n", e.id, p, worst);
    }
  }
}
