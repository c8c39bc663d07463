// The host side of the SDK model API (sdk/include/mfal/model.h): serves a
// Surrogate plus the levels' costs and the search box to acquisition plugins
// through the C function table. Every call catches all exceptions and maps
// them to a status code; the message stays readable through last_error.
#pragma once

#include "model/surrogate.hpp"

#include <mfal/cpp/errors.hpp>
#include <mfal/model.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace mfal::model {

// The campaign's distinct confirmed counterexamples (ABI 1.1): top-level
// points with robustness < 0, one per point under the distinctness rule.
struct ConfirmedSet {
  std::vector<std::vector<double>> x;  // dim() values each
  std::vector<double> y;               // their robustness (< 0)
  double distinct_tolerance = 0.0;     // fraction of each box width; 0: no campaign
};

class HostModel {
 public:
  // costs: one per level; lower/upper: dim() values each. Throws
  // sdk::InvalidArgument on mismatched sizes, non-positive costs or an empty box.
  HostModel(std::shared_ptr<const Surrogate> surrogate, std::vector<double> costs, std::vector<double> lower,
            std::vector<double> upper, ConfirmedSet confirmed = {});
  HostModel(const HostModel &) = delete;
  HostModel &operator=(const HostModel &) = delete;

  // The table handed to acquisitions; valid while this object lives.
  const mfal_model_api *api() const { return &api_; }

  const Surrogate &surrogate() const { return *surrogate_; }
  const std::vector<double> &costs() const { return costs_; }
  const std::vector<double> &lower() const { return lower_; }
  const std::vector<double> &upper() const { return upper_; }
  const ConfirmedSet &confirmed() const { return confirmed_; }

  // Runs body, mapping exceptions to a status and keeping the message for
  // last_error (used by the trampolines).
  template <class Body>
  mfal_status guarded(Body &&body) const noexcept {
    std::string message;
    const mfal_status status = sdk::guard(message, std::forward<Body>(body));
    if (status != MFAL_OK) {
      std::lock_guard<std::mutex> lock(error_mutex_);
      last_error_ = message;
    }
    return status;
  }
  const char *last_error() const;

 private:
  std::shared_ptr<const Surrogate> surrogate_;
  std::vector<double> costs_, lower_, upper_;
  ConfirmedSet confirmed_;
  mfal_model_api api_;
  mutable std::mutex error_mutex_;
  mutable std::string last_error_;
};

}  // namespace mfal::model
