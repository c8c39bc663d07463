// Shared by the level-cut and level-share tests: a cheap level sin(6 pi x) / 2
// seen at twelve points (i + 0.5) / 12 (cost 1), failing on (1/6, 1/3),
// (1/2, 2/3) and (5/6, 1), the top-level runs (x, y) given, behind the host
// model API with hand-set hyperparameters (a fit to two or three top-level
// points is too sure of itself to leave anything to probe) and eta = `eta`.
#pragma once

#include "fixture.hpp"

#include <memory>
#include <utility>
#include <vector>

namespace mfal::acquisition::test {

struct SineLevel {
  std::shared_ptr<mfal::model::MultiFidelityGp> gp = std::make_shared<mfal::model::MultiFidelityGp>(1, 2);
  std::unique_ptr<mfal::model::HostModel> host;
  SineLevel(const std::vector<std::pair<double, double>> &top, double eta, double top_cost = 5.0) {
    mfal::model::RowMatrix x(static_cast<long>(12 + top.size()), 1);
    std::vector<uint32_t> lv;
    Eigen::VectorXd y(x.rows());
    for (long i = 0; i < x.rows(); ++i) {
      const bool at_top = i >= 12;
      x(i, 0) = at_top ? top[static_cast<size_t>(i - 12)].first : (i + 0.5) / 12.0;
      lv.push_back(at_top ? 1 : 0);
      y[i] = at_top ? top[static_cast<size_t>(i - 12)].second : 0.5 * std::sin(6.0 * M_PI * x(i, 0));
    }
    gp->set_data(x, lv, y);
    mfal::model::Ar1Hyperparameters h(mfal::model::KernelType::Rbf, 1, 2);
    h.kernels[0].set_variance(1.0);
    h.kernels[1].set_variance(0.1);
    for (auto &k : h.kernels) k.set_lengthscales(Eigen::VectorXd::Constant(1, 0.1));
    h.noise = {1e-8, 1e-8};
    h.eta[1] = eta;
    gp->set_hyperparameters(h);
    host = std::make_unique<mfal::model::HostModel>(gp, std::vector<double>{1.0, top_cost}, std::vector<double>{0.0},
                                                    std::vector<double>{1.0});
  }
  // Failure search's value at (x, level) with `config`.
  double value(double x, uint32_t level, const nlohmann::json &config = {}) const {
    mfal::plugin::AcquisitionInstance acq = bundled().create_acquisition("failure-search", config);
    acq.prepare(*host->api(), 1);
    return acq.evaluate(&x, 1, level, nullptr);
  }
};

}  // namespace mfal::acquisition::test
