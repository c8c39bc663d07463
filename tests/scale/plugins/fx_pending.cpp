// Fixture acquisition that reads the pending points (ABI 1.3 set_pending):
// its value is the squared distance (box-relative) from x to the nearest
// pending point, or -1 when it was told of none.
#include <mfal/plugin.hpp>

#include <algorithm>
#include <limits>
#include <vector>

namespace {

class PendingDistance : public mfal::sdk::Acquisition {
 public:
  explicit PendingDistance(const mfal::sdk::CreateContext &) {}
  void set_pending(const double *xs, size_t dim, const uint32_t *, size_t n) override {
    pending_.assign(xs, xs + n * dim);
  }
  void prepare(const mfal::sdk::ModelView &model, uint64_t) override {
    model_ = model;
    model_.bounds(lower_, upper_);
  }
  double evaluate(const double *x, uint32_t, double *) override {
    if (pending_.empty()) return -1.0;
    const size_t d = model_.dim();
    double best = std::numeric_limits<double>::infinity();
    for (size_t p = 0; p + d <= pending_.size(); p += d) {
      double s = 0.0;
      for (size_t k = 0; k < d; ++k) {
        const double t = (x[k] - pending_[p + k]) / (upper_[k] - lower_[k]);
        s += t * t;
      }
      best = std::min(best, s);
    }
    return best;
  }

 private:
  mfal::sdk::ModelView model_;
  std::vector<double> lower_, upper_, pending_;
};

}  // namespace

MFAL_PLUGIN(PendingDistance, "fx-pending", "1.0.0", "fixture: distance to the nearest pending point")
