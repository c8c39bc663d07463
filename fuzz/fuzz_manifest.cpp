// Manifest loader: a file's text → load_manifest (read, schema, fields).
#include "common/errors.hpp"
#include "harness.hpp"
#include "plugin/manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  try {
    (void)mfal::plugin::load_manifest(mfal::fuzz::scratch_file("x.plugin.json", mfal::fuzz::text(data, size)));
  } catch (const mfal::InputError &) {
  }
  return 0;
}
