// Fixture: an acquisition built for ABI 1.0 whose table ends at evaluate,
// although memory after it holds evaluate_batch and set_pending entries that abort: the host
// must read struct_size and never call past it. Its value is always -1.
#include <mfal/mfal.h>

#include <cstdlib>
#include <cstring>

namespace {

struct Instance {};

mfal_status create(const mfal_create_info *, mfal_acquisition **out) {
  *out = reinterpret_cast<mfal_acquisition *>(new Instance);
  return MFAL_OK;
}
void destroy(mfal_acquisition *a) { delete reinterpret_cast<Instance *>(a); }
const char *last_error(const mfal_acquisition *) { return ""; }
mfal_status describe(mfal_acquisition *, mfal_acquisition_info *) { return MFAL_OK; }
mfal_status prepare(mfal_acquisition *, const mfal_model_api *, uint64_t) { return MFAL_OK; }
mfal_status evaluate(mfal_acquisition *, const double *, size_t, uint32_t, double *value, double *) {
  *value = -1.0;
  return MFAL_OK;
}
mfal_status evaluate_batch(mfal_acquisition *, const double *, size_t, size_t, const uint32_t *, double *, double *) {
  std::abort();
}
mfal_status set_pending(mfal_acquisition *, const double *, size_t, const uint32_t *, size_t) { std::abort(); }

const mfal_acquisition_v1 table = {MFAL_STRUCT_SIZE(mfal_acquisition_v1, evaluate),
                                   create,
                                   destroy,
                                   last_error,
                                   describe,
                                   prepare,
                                   evaluate,
                                   evaluate_batch,
                                   set_pending};

const void *get_interface(const char *id) {
  return id && std::strcmp(id, MFAL_ACQUISITION_INTERFACE_V1) == 0 ? &table : nullptr;
}

const mfal_plugin_descriptor descriptor = {MFAL_STRUCT_SIZE(mfal_plugin_descriptor, get_interface),
                                           MFAL_ABI_MAJOR, 0, MFAL_KIND_ACQUISITION,
                                           "fx-pending-1-0", "1.0.0", "fixture: an ABI 1.0 acquisition",
                                           get_interface};

}  // namespace

extern "C" MFAL_EXPORT const mfal_plugin_descriptor *mfal_plugin_entry(void) { return &descriptor; }
