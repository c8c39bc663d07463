// Fixture: a simulator whose episodes are not a function of (params, seed):
// each reset starts one further along (state carried across episodes), so
// `plugins check` must report the first step where two episodes differ.
#include "one_state.hpp"

namespace {

struct Drift : fixture::OneState {
  using OneState::OneState;
  void reset(const double *, uint64_t, double *obs) override {
    x_ = 0.0;
    obs[0] = x_;
  }
  mfal::sdk::StepOutcome step(const double *, double *obs) override {
    x_ += 0.1 + 1e-3 * episodes_;  // depends on how many episodes ran before
    obs[0] = x_;
    if (++steps_ % 10 == 0) ++episodes_;
    return {0.0, false, steps_ % 10 == 0};
  }
  void signals(double *out) const override { out[0] = x_; }

 private:
  double x_ = 0.0;
  int steps_ = 0, episodes_ = 0;
};

}  // namespace

MFAL_PLUGIN(Drift, "fx-drift", "1.0.0", "fixture: episodes depend on the episodes before")
