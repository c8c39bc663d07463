// The in-process evaluator: a plugin's error, NaN or exception is a failed
// outcome with its reason and the level's cost, never an exception; a bad
// task is the host's error (InputError) and starts nothing.
#include "evaluation/in_process.hpp"

#include "common/errors.hpp"
#include "faulty_system.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mfal::evaluation::test {
namespace {

TEST(InProcess, BehavingPluginGivesItsRobustness) {
  campaign::System system(faulty_campaign(), faulty_registry());
  InProcessEvaluator ev(system);
  EXPECT_EQ(ev.capacity(), 1u);
  ev.submit(faulty_task(behave, 7));
  EXPECT_EQ(ev.in_flight(), 1u);
  const Outcome o = ev.wait_any();
  EXPECT_EQ(o.ticket, 7u);
  ASSERT_TRUE(o.result.ok());
  EXPECT_DOUBLE_EQ(o.result.robustness, 0.25);
  EXPECT_EQ(o.result.steps, 3u);
  EXPECT_DOUBLE_EQ(o.result.cost, 1.0);
  EXPECT_EQ(ev.in_flight(), 0u);
}

TEST(InProcess, NanSignalIsANonFiniteFailure) {
  campaign::System system(faulty_campaign(), faulty_registry());
  InProcessEvaluator ev(system);
  const auto r = evaluate(ev, faulty_task(nan_signal));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.failure->reason, FailureReason::non_finite);
  EXPECT_NE(r.failure->message.find("fx-faulty"), std::string::npos) << r.failure->message;
  EXPECT_TRUE(std::isnan(r.robustness));
  EXPECT_DOUBLE_EQ(r.cost, 1.0);  // a failure is costed
}

TEST(InProcess, ThrowIsAPluginErrorWithThePluginsMessage) {
  campaign::System system(faulty_campaign(), faulty_registry());
  InProcessEvaluator ev(system);
  const auto r = evaluate(ev, faulty_task(throws));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.failure->reason, FailureReason::plugin_error);
  EXPECT_NE(r.failure->message.find("asked to throw"), std::string::npos) << r.failure->message;
  // The system is still usable after a failure.
  const auto again = evaluate(ev, faulty_task(behave));
  ASSERT_TRUE(again.ok());
  EXPECT_DOUBLE_EQ(again.robustness, 0.25);
}

TEST(InProcess, TaskOutsideTheBoxIsTheHostsError) {
  campaign::System system(faulty_campaign(), faulty_registry());
  InProcessEvaluator ev(system);
  EXPECT_THROW(ev.submit({0, {0.5, 3.0}, 0, 1}), InputError);
  EXPECT_THROW(ev.submit({0, {0.5, 0.0}, 1, 1}), InputError);
  EXPECT_EQ(ev.in_flight(), 0u);
}

}  // namespace
}  // namespace mfal::evaluation::test
