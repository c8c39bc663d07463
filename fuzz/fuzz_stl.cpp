// STL lexer and parser, then every pass over the tree: printing, the
// decomposition into predicates, robustness on a short trace.
#include "harness.hpp"
#include "lexer.hpp"
#include "robustness.hpp"
#include "spec.hpp"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static const std::vector<std::string> signals = {"x", "y", "speed"};
  static const std::vector<double> trace = {0.1, -0.2, 1.0, 0.3, 0.0, -1.0, -0.5, 0.7, 2.0, 0.0, 0.0, 0.0};
  try {
    const mfal::plugins::stl::Spec spec(mfal::fuzz::text(data, size), signals, 0.5);
    (void)spec.text();
    std::vector<double> predicates(spec.decomposition().predicates.size());
    (void)spec.robustness(trace.data(), trace.size() / signals.size(), predicates.data());
  } catch (const mfal::plugins::stl::FormulaError &) {
  }
  return 0;
}
