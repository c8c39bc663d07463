// Fixture acquisition that cannot tell points apart (0 everywhere), so the
// host's flat-acquisition fallback chooses, and that uses the model tables
// as late as the ABI allows (model.h: a table stays valid for every later
// call until the next prepare): each prepare reads the previous table, and
// destroy reads the last one. With {"record": path} it appends what it read
// there, one line per read: "prepare <n>" / "destroy <n>" (the previous
// table's number of observations; nothing before the first table).
#include <mfal/plugin.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

namespace {

class FlatAcquisition : public mfal::sdk::Acquisition {
 public:
  explicit FlatAcquisition(const mfal::sdk::CreateContext &ctx) {
    record_ = nlohmann::json::parse(ctx.config_json()).value("record", std::string());
  }
  ~FlatAcquisition() override { note("destroy"); }
  uint32_t flags() const override { return 0; }
  void prepare(const mfal::sdk::ModelView &model, uint64_t) override {
    note("prepare");
    model_ = model;
  }
  double evaluate(const double *, uint32_t, double *) override { return 0.0; }

 private:
  void note(const char *when) const {
    if (record_.empty() || !model_.valid()) return;
    std::ofstream(record_, std::ios::app) << when << " " << model_.num_observations() << "\n";
  }
  std::string record_;
  mfal::sdk::ModelView model_;
};

}  // namespace

MFAL_PLUGIN(FlatAcquisition, "fx-flat", "1.0.0", "fixture: a flat acquisition that reads old model tables")
