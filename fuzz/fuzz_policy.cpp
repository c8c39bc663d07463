// Policy files (the mlp controller's format): a file's text → load_policy.
#include "harness.hpp"
#include "policy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  try {
    (void)mfal::plugins::mlp::load_policy(mfal::fuzz::scratch_file("x.policy.json", mfal::fuzz::text(data, size)).string());
  } catch (const mfal::plugins::mlp::PolicyError &) {
  }
  return 0;
}
