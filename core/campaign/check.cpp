#include "campaign/check.hpp"

#include "campaign/model_step.hpp"

namespace mfal::campaign {

System check_campaign(const Campaign &c, const plugin::Registry &registry) {
  System system(c, registry);
  for (const MethodSpec &m : c.methods)
    if (m.name != "random") make_proposer(c, m, system, registry, c.seeds.front());
  return system;
}

}  // namespace mfal::campaign
