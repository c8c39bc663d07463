#include "campaign/falsify.hpp"

namespace mfal::campaign {

MethodSpec falsify_method(size_t levels) {
  MethodSpec m;
  m.preset = MethodPreset::falsify;
  m.kind = levels > 1 ? MethodKind::mfbo : MethodKind::bo;
  m.label = "falsify";
  m.acquisition = "failure-search";
  m.acquisition_config = {
      {"skip_refuted", true}, {"phase", "auto"}, {"probe_lead", true}, {"explore_share", kFalsifyExploreShare}};
  m.optimizer = {2, 128, 60};
  std::vector<int> points(levels, 0);
  if (levels > 1) points[0] = kFalsifyCheapPoints;
  m.initial_points = points;
  m.confirm = ConfirmWhen::immediately;
  return m;
}

}  // namespace mfal::campaign
