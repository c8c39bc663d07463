// Campaign loader: JSON text → parse_json → parse_campaign (schema and every
// rule a schema cannot say).
#include "campaign/campaign.hpp"
#include "common/errors.hpp"
#include "config/json_file.hpp"
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  try {
    const auto doc = mfal::config::parse_json(mfal::fuzz::text(data, size), "fuzz.json");
    const auto campaign = mfal::campaign::parse_campaign(doc, "fuzz.json");
    (void)mfal::campaign::to_json(campaign).dump();
  } catch (const mfal::InputError &) {
  }
  return 0;
}
