// A campaign over the fx-faulty fixture simulator (tests/evaluation/plugins):
// "mode" picks the fault, "y" the robustness (formula always (y > 0)).
#pragma once

#include "campaign/campaign.hpp"
#include "campaign/system.hpp"
#include "evaluation/evaluator.hpp"
#include "plugin/registry.hpp"

#include <nlohmann/json.hpp>

namespace mfal::evaluation::test {

// Fault modes of fx-faulty.
enum Mode { behave = 0, nan_signal, throws, segfault, aborts, exits, hangs, count_descriptors };

inline const plugin::Registry &faulty_registry() {
  static const plugin::Registry registry({MFAL_EVALUATION_FIXTURE_DIR, MFAL_PLUGIN_DIR});
  return registry;
}

inline campaign::Campaign faulty_campaign(nlohmann::json extra = nlohmann::json::object()) {
  nlohmann::json doc{{"name", "faulty"},
                     {"system", {{"levels", {"fx-faulty"}}, {"specification", {{"formula", "always (y > 0)"}}}}}};
  doc.update(extra);
  return campaign::parse_campaign(doc, "faulty.json");
}

// The task that makes fx-faulty do `mode` with y = 0.25 (robustness 0.25 when it behaves).
inline Task faulty_task(Mode mode, uint64_t ticket = 0) { return {ticket, {mode + 0.5, 0.25}, 0, 42}; }

}  // namespace mfal::evaluation::test
