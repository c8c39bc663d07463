// Fixture acquisition (value: the negative posterior mean) that misbehaves
// as its config says: {"mode": "fail-above", "at": A} fails with a
// numerical error where x[0] > A; "drift": prepare's results depend on how
// many instances were created before (not a function of the seed);
// "wrong-gradient": declares a gradient and returns twice the true one;
// "inf-in-batch": evaluate_batch returns +inf where x[0] > A (evaluate
// stays finite, so only the batch's own output can name the point).
// In every mode set_pending reads the table of the last prepare, which
// model.h keeps valid until the next one, failed searches included: under
// the sanitizers a host that released it early is a use after free.
#include <mfal/plugin.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <vector>

namespace {

int instances = 0;  // shared by every instance of the library: the drift

class BadAcquisition : public mfal::sdk::Acquisition {
 public:
  explicit BadAcquisition(const mfal::sdk::CreateContext &ctx) : offset_(1e-3 * instances++) {
    const auto config = nlohmann::json::parse(ctx.config_json());
    mode_ = config.value("mode", std::string());
    at_ = config.value("at", 0.5);
  }
  uint32_t flags() const override { return mode_ == "wrong-gradient" ? MFAL_ACQ_HAS_GRADIENT : 0u; }
  void prepare(const mfal::sdk::ModelView &model, uint64_t) override {
    model_ = model;
    prepared_ = true;
  }
  void set_pending(const double *, size_t, const uint32_t *, size_t) override {
    if (!prepared_) return;
    std::vector<double> x;
    uint32_t level = 0;
    double y = 0.0;
    for (size_t i = 0; i < model_.num_observations(); ++i) model_.observation(i, x, level, y);
  }
  double evaluate(const double *x, uint32_t level, double *gradient) override {
    if (mode_ == "fail-above" && x[0] > at_) throw mfal::sdk::NumericalError("fx-bad-acquisition: deliberate failure");
    double mean = 0.0, var = 0.0;
    grad_.resize(model_.dim());
    model_.predict(x, level, mean, var, gradient ? grad_.data() : nullptr, nullptr);
    if (gradient)
      for (size_t i = 0; i < grad_.size(); ++i) gradient[i] = -2.0 * grad_[i];
    return -mean + (mode_ == "drift" ? offset_ : 0.0);
  }
  void evaluate_batch(const double *xs, size_t n, const uint32_t *levels, double *values, double *gradients,
                      size_t dim) override {
    for (size_t i = 0; i < n; ++i) {
      values[i] = evaluate(xs + i * dim, levels[i], gradients ? gradients + i * dim : nullptr);
      if (mode_ == "inf-in-batch" && xs[i * dim] > at_) values[i] = HUGE_VAL;
    }
  }

 private:
  std::string mode_;
  double at_ = 0.5, offset_ = 0.0;
  bool prepared_ = false;
  mfal::sdk::ModelView model_;
  std::vector<double> grad_;
};

}  // namespace

MFAL_PLUGIN(BadAcquisition, "fx-bad-acquisition", "1.0.0", "fixture: a misbehaving acquisition")
