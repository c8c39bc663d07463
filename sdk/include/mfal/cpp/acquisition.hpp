// mfal C++ plugin helper — write an acquisition function as a C++ class.
//
//   class MyAcq : public mfal::sdk::Acquisition {
//    public:
//     explicit MyAcq(const mfal::sdk::CreateContext &ctx);
//     uint32_t flags() const override { return MFAL_ACQ_HAS_GRADIENT; }
//     void prepare(const mfal::sdk::ModelView &model, uint64_t seed) override;
//     double evaluate(const double *x, uint32_t level, double *gradient) override;
//   };
//   MFAL_PLUGIN(MyAcq, "my-acq", "1.0.0", "what it maximises")
#pragma once

#include <mfal/acquisition.h>
#include <mfal/cpp/context.hpp>
#include <mfal/cpp/errors.hpp>
#include <mfal/cpp/model_view.hpp>

#include <cmath>
#include <memory>
#include <string>

namespace mfal::sdk {

class Acquisition {
 public:
  static constexpr const char *kind = MFAL_KIND_ACQUISITION;
  virtual ~Acquisition() = default;
  virtual uint32_t flags() const { return 0; }
  // The model stays valid until the next prepare; keep the view.
  virtual void prepare(const ModelView &model, uint64_t seed) = 0;
  // x has model.dim() values; gradient is NULL or has dim() slots (only
  // asked for when flags() has MFAL_ACQ_HAS_GRADIENT).
  virtual double evaluate(const double *x, uint32_t level, double *gradient) = 0;
  // Since 1.2: n points (xs: n x dim row-major, levels[n]) into values[n]
  // and, when not NULL, gradients (n x dim). Must give what evaluate gives
  // point by point; override it to share work across the batch (batched
  // model predictions). The default calls evaluate per point.
  virtual void evaluate_batch(const double *xs, size_t n, const uint32_t *levels, double *values,
                              double *gradients, size_t dim) {
    for (size_t i = 0; i < n; ++i)
      values[i] = evaluate(xs + i * dim, levels[i], gradients ? gradients + i * dim : nullptr);
  }
  // Since 1.3: the points proposed but not yet observed (xs: n x dim,
  // row-major), before each prepare; the model also holds them as its last n
  // observations (kriging believer), so ignoring them is a valid choice.
  virtual void set_pending(const double *xs, size_t dim, const uint32_t *levels, size_t n) {
    (void)xs, (void)dim, (void)levels, (void)n;
  }
};

namespace detail {

template <class T>
struct AcquisitionAdapter {
  std::unique_ptr<T> impl;
  ModelView model;
  std::string last_error;

  static AcquisitionAdapter *from(mfal_acquisition *a) { return reinterpret_cast<AcquisitionAdapter *>(a); }
  static const AcquisitionAdapter *from(const mfal_acquisition *a) {
    return reinterpret_cast<const AcquisitionAdapter *>(a);
  }

  static mfal_status create(const mfal_create_info *ci, mfal_acquisition **out) {
    return guarded_create<mfal_acquisition, AcquisitionAdapter>(ci, out, [&](AcquisitionAdapter &a) {
      a.impl = std::make_unique<T>(CreateContext(*ci));
    });
  }
  static void destroy(mfal_acquisition *a) { delete from(a); }
  static const char *last_error_of(const mfal_acquisition *a) { return a ? from(a)->last_error.c_str() : "null handle"; }
  static mfal_status describe(mfal_acquisition *a, mfal_acquisition_info *out) {
    if (!a || !out) return MFAL_ERR_INVALID_ARGUMENT;
    return guard(from(a)->last_error, [&] {
      if (out->struct_size < MFAL_STRUCT_SIZE(mfal_acquisition_info, flags))
        throw InvalidArgument("describe: info struct too small");
      out->flags = from(a)->impl->flags();
    });
  }
  static mfal_status prepare(mfal_acquisition *a, const mfal_model_api *api, uint64_t seed) {
    if (!a) return MFAL_ERR_INVALID_ARGUMENT;
    auto *ad = from(a);
    return guard(ad->last_error, [&] {
      ad->model = ModelView(api);
      ad->impl->prepare(ad->model, seed);
    });
  }
  static mfal_status evaluate(mfal_acquisition *a, const double *x, size_t dim, uint32_t level, double *value,
                              double *gradient) {
    if (!a || !value) return MFAL_ERR_INVALID_ARGUMENT;
    auto *ad = from(a);
    return guard(ad->last_error, [&] {
      if (!ad->model.valid()) throw StateError("evaluate: call prepare first");
      if (dim != ad->model.dim())
        throw InvalidArgument("evaluate: expected dimension " + std::to_string(ad->model.dim()));
      if (level >= ad->model.num_levels()) throw InvalidArgument("evaluate: level out of range");
      double *g = (ad->impl->flags() & MFAL_ACQ_HAS_GRADIENT) ? gradient : nullptr;
      *value = ad->impl->evaluate(x, level, g);
      if (std::isnan(*value)) throw NumericalError("evaluate: value is NaN");
    });
  }

  static mfal_status evaluate_batch(mfal_acquisition *a, const double *xs, size_t n, size_t dim,
                                    const uint32_t *levels, double *values, double *gradients) {
    if (!a || (n > 0 && (!xs || !levels || !values))) return MFAL_ERR_INVALID_ARGUMENT;
    auto *ad = from(a);
    return guard(ad->last_error, [&] {
      if (!ad->model.valid()) throw StateError("evaluate_batch: call prepare first");
      if (dim != ad->model.dim())
        throw InvalidArgument("evaluate_batch: expected dimension " + std::to_string(ad->model.dim()));
      for (size_t i = 0; i < n; ++i)
        if (levels[i] >= ad->model.num_levels()) throw InvalidArgument("evaluate_batch: level out of range");
      if (n == 0) return;
      double *g = (ad->impl->flags() & MFAL_ACQ_HAS_GRADIENT) ? gradients : nullptr;
      ad->impl->evaluate_batch(xs, n, levels, values, g, dim);
      for (size_t i = 0; i < n; ++i)
        if (std::isnan(values[i])) throw NumericalError("evaluate_batch: value is NaN");
    });
  }

  static mfal_status set_pending(mfal_acquisition *a, const double *xs, size_t dim, const uint32_t *levels,
                                 size_t n) {
    if (!a || (n > 0 && (!xs || !levels))) return MFAL_ERR_INVALID_ARGUMENT;
    auto *ad = from(a);
    return guard(ad->last_error, [&] { ad->impl->set_pending(xs, dim, levels, n); });
  }

  static const void *table() {
    static const mfal_acquisition_v1 t = {MFAL_STRUCT_SIZE(mfal_acquisition_v1, set_pending),
                                          &create,
                                          &destroy,
                                          &last_error_of,
                                          &describe,
                                          &prepare,
                                          &evaluate,
                                          &evaluate_batch,
                                          &set_pending};
    return &t;
  }
  static constexpr const char *interface_id = MFAL_ACQUISITION_INTERFACE_V1;
};

}  // namespace detail
}  // namespace mfal::sdk
