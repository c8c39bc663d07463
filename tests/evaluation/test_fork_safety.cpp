// A plugin whose manifest says "fork_safe": false never runs in a forked
// worker: its campaigns evaluate in process, and an explicit isolation
// "process" or a timeout for it is bad input naming the pointer and plugin.
#include "campaign/check.hpp"
#include "common/errors.hpp"
#include "evaluation/in_process.hpp"
#include "evaluation/make_evaluator.hpp"
#include "evaluation/worker_pool.hpp"
#include "faulty_system.hpp"

#include <gtest/gtest.h>

namespace mfal::evaluation::test {
namespace {

using nlohmann::json;

campaign::Campaign with_levels(const json &levels, const json &evaluation = json::object()) {
  return faulty_campaign({{"system", {{"levels", levels}, {"specification", {{"formula", "always (y > 0)"}}}}},
                          {"evaluation", evaluation}});
}

// The message of the InputError check_campaign throws, or "".
std::string check_error(const campaign::Campaign &c) {
  try {
    campaign::check_campaign(c, faulty_registry());
  } catch (const InputError &e) {
    return e.what();
  }
  return "";
}

TEST(ForkSafety, ManifestFlagIsRead) {
  EXPECT_TRUE(faulty_registry().find("fx-faulty").fork_safe);
  EXPECT_FALSE(faulty_registry().find("fx-faulty-unforkable").fork_safe);
}

TEST(ForkSafety, AnUnforkablePluginMeansInProcessEvaluation) {
  const auto safe = with_levels({"fx-faulty"});
  campaign::System safe_system(safe, faulty_registry());
  EXPECT_TRUE(safe_system.fork_unsafe_plugins().empty());
  EXPECT_NE(dynamic_cast<WorkerPool *>(make_evaluator(safe.evaluation, safe_system).get()), nullptr);

  const auto unsafe = with_levels({"fx-faulty-unforkable"});
  campaign::System unsafe_system(unsafe, faulty_registry());
  ASSERT_EQ(unsafe_system.fork_unsafe_plugins().size(), 1u);
  EXPECT_NE(unsafe_system.fork_unsafe_plugins()[0].find("'fx-faulty-unforkable' ("), std::string::npos);
  const auto evaluator = make_evaluator(unsafe.evaluation, unsafe_system);
  EXPECT_NE(dynamic_cast<InProcessEvaluator *>(evaluator.get()), nullptr);
  EXPECT_EQ(evaluate(*evaluator, faulty_task(behave)).robustness, 0.25);
  EXPECT_EQ(check_error(unsafe), "");  // isolation left out: fine, in process
}

TEST(ForkSafety, ExplicitProcessIsolationOrATimeoutIsRefused) {
  for (const json &levels : {json{"fx-faulty-unforkable"}, json{"fx-faulty", "fx-faulty-unforkable"}}) {
    const std::string isolation = check_error(with_levels(levels, {{"isolation", "process"}}));
    EXPECT_NE(isolation.find("faulty.json: /evaluation/isolation: plugin 'fx-faulty-unforkable' ("), std::string::npos)
        << isolation;
    EXPECT_NE(isolation.find("\"fork_safe\": false"), std::string::npos) << isolation;
    const std::string timeout = check_error(with_levels(levels, {{"timeout", 5}}));
    EXPECT_NE(timeout.find("faulty.json: /evaluation/timeout: plugin 'fx-faulty-unforkable' ("), std::string::npos)
        << timeout;
  }
  EXPECT_EQ(check_error(with_levels({"fx-faulty-unforkable"}, {{"isolation", "in-process"}})), "");
  EXPECT_EQ(check_error(with_levels({"fx-faulty"}, {{"isolation", "process"}, {"timeout", 5}})), "");
}

}  // namespace
}  // namespace mfal::evaluation::test
