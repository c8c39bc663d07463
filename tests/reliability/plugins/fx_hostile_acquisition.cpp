// Fixture: an acquisition that brings a fault into the process it runs in,
// chosen by its manifest's config "fault":
//   hang   (also with no config) prepare never returns
//   crash  prepare segfaults
//   exit   prepare calls _exit(7)
//   crash-create  create segfaults
//   slow   prepare takes 2 s, then every point is as good as any (a long fit)
#include "fault_of.hpp"

#include <mfal/plugin.hpp>

#include <chrono>
#include <csignal>
#include <thread>

#include <unistd.h>

namespace {

class HostileAcquisition : public mfal::sdk::Acquisition {
 public:
  explicit HostileAcquisition(const mfal::sdk::CreateContext &ctx) : fault_(fault_of(ctx.config_json())) {
    if (fault_ == "crash-create") std::raise(SIGSEGV);
  }
  uint32_t flags() const override { return 0; }
  void prepare(const mfal::sdk::ModelView &, uint64_t) override {
    if (fault_ == "crash") std::raise(SIGSEGV);
    if (fault_ == "exit") ::_exit(7);
    if (fault_ == "slow") {
      std::this_thread::sleep_for(std::chrono::seconds(2));
      return;
    }
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  double evaluate(const double *, uint32_t, double *) override { return 0.0; }

 private:
  std::string fault_;
};

}  // namespace

MFAL_PLUGIN(HostileAcquisition, "fx-hostile-acquisition", "1.0.0",
            "fixture: an acquisition that hangs, crashes, exits or is slow in prepare (config \"fault\")")
