// Trace reader of `mfal spec eval`: the same bytes as a .json and as a .csv file.
#include "common/errors.hpp"
#include "harness.hpp"
#include "trace_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const std::string content = mfal::fuzz::text(data, size);
  for (const char *name : {"trace.json", "trace.csv"}) {
    try {
      (void)mfal::cli::read_trace_file(mfal::fuzz::scratch_file(name, content));
    } catch (const mfal::InputError &) {
    }
  }
  return 0;
}
