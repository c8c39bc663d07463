// mfal.Model: the AR1 multi-fidelity GP the search uses (a plain GP with one
// level): fit (hyperparameters by the campaign's MAP fit), predict (mean,
// variance, joint covariance) and posterior samples, numpy in and out.
// Values are in observation units; hyperparameters are reported as
// `mfal model fit` prints them.
#include "bindings.hpp"
#include "until_signalled.hpp"

#include "common/errors.hpp"
#include "model/fit.hpp"
#include "model/multifidelity_gp.hpp"

#include <mfal/cpp/errors.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>

namespace mfal::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// x as n × dim rows (a 1-D array is n points of one dimension).
model::RowMatrix rows_of(const Array &x, size_t dim, const char *what) {
  if (x.ndim() == 0 || x.ndim() > 2) throw InputError(std::string(what) + ": expected a 1-D or 2-D array of points");
  const auto n = static_cast<Eigen::Index>(x.shape(0));
  const auto d = static_cast<Eigen::Index>(x.ndim() == 2 ? x.shape(1) : 1);
  if (dim && static_cast<size_t>(d) != dim)
    throw InputError(std::string(what) + ": points have " + std::to_string(d) + " values, the model " +
                     std::to_string(dim));
  model::RowMatrix m(n, d);
  std::copy(x.data(), x.data() + n * d, m.data());
  return m;
}

std::vector<uint32_t> levels_of(const py::object &level, size_t n, uint32_t default_level, uint32_t num_levels) {
  std::vector<uint32_t> out(n, default_level);
  if (!level.is_none()) {
    if (py::isinstance<py::int_>(level)) {
      out.assign(n, level.cast<uint32_t>());
    } else {
      const auto l = level.cast<std::vector<long long>>();
      if (l.size() != n) throw InputError("level: expected one level per point");
      for (size_t i = 0; i < n; ++i) out[i] = static_cast<uint32_t>(std::max<long long>(l[i], 0) == l[i] ? l[i] : -1);
    }
  }
  for (uint32_t l : out)
    if (l >= num_levels)
      throw InputError("level: " + std::to_string(static_cast<int>(l)) + " is not a level of the model (0.." +
                       std::to_string(num_levels - 1) + ")");
  return out;
}

class Model {
 public:
  Model(uint32_t levels, const std::string &kernel) : levels_(levels) {
    if (levels < 1) throw InputError("levels: at least one");
    try {
      kernel_ = model::parse_kernel_type(kernel);
    } catch (const sdk::InvalidArgument &e) {
      throw InputError(std::string("kernel: ") + e.what());
    }
  }

  py::dict fit(const Array &x, const Array &y, const py::object &level, const std::optional<Array> &lower,
               const std::optional<Array> &upper, uint64_t seed, unsigned restarts, bool optimise) {
    const model::RowMatrix rows = rows_of(x, 0, "x");
    const auto n = static_cast<size_t>(rows.rows());
    if (y.ndim() != 1 || static_cast<size_t>(y.shape(0)) != n) throw InputError("y: expected one value per point");
    const auto lv = levels_of(level, n, levels_ - 1, levels_);
    Eigen::VectorXd targets = Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(n));
    // Lengthscale priors and bounds are relative to the box (default: the data's extent).
    Eigen::VectorXd width = rows.colwise().maxCoeff() - rows.colwise().minCoeff();
    if (lower && upper) {
      const auto lo = rows_of(*lower, static_cast<size_t>(rows.cols()), "lower");
      const auto hi = rows_of(*upper, static_cast<size_t>(rows.cols()), "upper");
      width = (hi - lo).transpose();
    }
    for (Eigen::Index k = 0; k < width.size(); ++k)
      if (!(width[k] > 0.0)) width[k] = 1.0;
    // Ctrl-C breaks the fit off with KeyboardInterrupt, the model as it was.
    auto [gp, result] = call_until_signalled(stop_, "mfal.Model.fit stopped: the model keeps its earlier data", [&] {
      auto gp = std::make_unique<model::MultiFidelityGp>(static_cast<size_t>(rows.cols()), levels_, kernel_);
      if (gp_ && gp_->dim() == gp->dim()) gp->set_hyperparameters(gp_->hyperparameters());
      gp->set_data(rows, lv, targets);
      model::FitResult result;
      if (optimise) {
        model::FitOptions o;
        o.seed = seed;
        o.random_starts = restarts;
        o.stop = &stop_;
        result = model::fit_hyperparameters(*gp, width, o);
      }
      return std::make_pair(std::move(gp), result);
    });
    gp_ = std::move(gp);
    py::dict d;
    d["log_posterior"] = result.log_posterior;
    d["log_marginal_likelihood"] = gp_->log_marginal_likelihood();
    d["evaluations"] = result.evaluations;
    return d;
  }

  py::tuple predict(const Array &x, const py::object &level, bool full_cov) const {
    const auto &gp = fitted();
    const model::RowMatrix rows = rows_of(x, gp.dim(), "x");
    const auto n = static_cast<size_t>(rows.rows());
    const auto lv = levels_of(level, n, levels_ - 1, levels_);
    py::array_t<double> mean(n);
    if (full_cov) {
      py::array_t<double> cov({n, n});
      gp.joint(rows.data(), lv.data(), n, mean.mutable_data(), cov.mutable_data());
      return py::make_tuple(mean, cov);
    }
    py::array_t<double> var(n);
    for (size_t i = 0; i < n; ++i)
      gp.predict(rows.row(static_cast<Eigen::Index>(i)).data(), lv[i], mean.mutable_data()[i], var.mutable_data()[i],
                 nullptr, nullptr);
    return py::make_tuple(mean, var);
  }

  py::array_t<double> sample(const Array &x, size_t num_samples, const py::object &level, uint64_t seed) const {
    const auto &gp = fitted();
    const model::RowMatrix rows = rows_of(x, gp.dim(), "x");
    const auto n = static_cast<size_t>(rows.rows());
    const auto lv = levels_of(level, n, levels_ - 1, levels_);
    py::array_t<double> out({num_samples, n});
    gp.sample(rows.data(), lv.data(), n, num_samples, seed, out.mutable_data());
    return out;
  }

  py::list hyperparameters() const {
    const auto &gp = fitted();
    const auto &h = gp.hyperparameters();
    const double s2 = gp.y_std() * gp.y_std();
    py::list out;
    for (uint32_t l = 0; l < levels_; ++l) {
      py::dict d;
      d["level"] = l;
      d["variance"] = h.kernels[l].variance() * s2;
      const auto &ls = h.kernels[l].lengthscales();
      d["lengthscales"] = py::array_t<double>(ls.size(), ls.data());
      d["noise"] = h.noise[l] * s2;
      d["eta"] = l == 0 ? py::object(py::none()) : py::object(py::float_(h.eta[l]));
      out.append(d);
    }
    return out;
  }

  const model::MultiFidelityGp &fitted() const {
    if (!gp_) throw InputError("the model has no data yet: call fit(x, y) first");
    return *gp_;
  }
  uint32_t levels() const { return levels_; }

 private:
  uint32_t levels_;
  model::KernelType kernel_ = model::KernelType::Rbf;
  std::unique_ptr<model::MultiFidelityGp> gp_;
  std::atomic<bool> stop_{false};  // set by Ctrl-C during fit
};

}  // namespace

void bind_model(py::module_ &m) {
  py::class_<Model>(m, "Model",
                    "The AR1 multi-fidelity Gaussian process (one level: a plain GP), as the search fits it.")
      .def(py::init<uint32_t, const std::string &>(), py::arg("levels") = 1, py::arg("kernel") = "rbf")
      .def("fit", &Model::fit, py::arg("x"), py::arg("y"), py::arg("level") = py::none(),
           py::arg("lower") = py::none(), py::arg("upper") = py::none(), py::arg("seed") = 0,
           py::arg("restarts") = model::FitOptions{}.random_starts, py::arg("optimise") = true,
           "Sets the data (x: n × d, y: n, level: int or one per point, default the top level) and fits the "
           "hyperparameters (MAP; lengthscale priors relative to [lower, upper], default the data's extent). "
           "optimise=False keeps the current hyperparameters.")
      .def("predict", &Model::predict, py::arg("x"), py::arg("level") = py::none(), py::arg("full_cov") = false,
           "Posterior of the latent function: (mean, variance), or (mean, covariance) with full_cov=True.")
      .def("sample", &Model::sample, py::arg("x"), py::arg("n"), py::arg("level") = py::none(), py::arg("seed") = 0,
           "n joint posterior draws at the points (n × points), deterministic for a seed.")
      .def_property_readonly("hyperparameters", &Model::hyperparameters,
                             "Per level: variance, lengthscales, noise (observation units) and eta.")
      .def_property_readonly("normalisation",
                             [](const Model &mo) { return py::make_tuple(mo.fitted().y_mean(), mo.fitted().y_std()); },
                             "(mean, std) of the data: the prior mean is the data mean.")
      .def_property_readonly("jitter", [](const Model &mo) { return mo.fitted().jitter(); },
                             "Diagonal jitter (normalised units) the Cholesky factorisation needed.")
      .def_property_readonly("log_marginal_likelihood",
                             [](const Model &mo) { return mo.fitted().log_marginal_likelihood(); })
      .def_property_readonly("levels", &Model::levels);
}

}  // namespace mfal::python
