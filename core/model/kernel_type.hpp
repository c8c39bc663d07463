// The kernel families (kernel.hpp), apart from the kernels themselves, so
// that a campaign can name one without Eigen or the model library.
#pragma once

#include <mfal/cpp/errors.hpp>

#include <string>

namespace mfal::model {

enum class KernelType { Rbf, Matern52 };

inline const char *kernel_name(KernelType type) { return type == KernelType::Rbf ? "rbf" : "matern52"; }

// "rbf" / "matern52"; throws sdk::InvalidArgument on anything else.
inline KernelType parse_kernel_type(const std::string &name) {
  if (name == "rbf") return KernelType::Rbf;
  if (name == "matern52") return KernelType::Matern52;
  throw sdk::InvalidArgument("unknown kernel \"" + name + "\" (expected \"rbf\" or \"matern52\")");
}

}  // namespace mfal::model
