// The worker-process evaluator (mfal-worker processes, which rebuild the
// system from the setup frame):
// healthy evaluations give exactly what they give in process; a segfault,
// abort, exit() or hang costs that evaluation only (reason, signal or
// status, cost charged), the worker is restarted, and outcomes come back in
// the order they finish.
#include "evaluation/worker_pool.hpp"

#include "common/errors.hpp"
#include "evaluation/exec_worker.hpp"
#include "evaluation/in_process.hpp"
#include "faulty_system.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mfal::evaluation::test {
namespace {

// The pool under test.
struct Pools {
  campaign::Campaign campaign = faulty_campaign();
  campaign::System system{campaign, faulty_registry()};
  WorkerPool pool(size_t workers, std::optional<double> timeout) {
    return WorkerPool(system, workers, timeout, ExecWorker{MFAL_WORKER_BINARY, encode_setup(campaign, faulty_registry())});
  }
};

struct WorkerPoolTest : ::testing::Test, Pools {};

TEST_F(WorkerPoolTest, HealthyEvaluationsMatchInProcessBitForBit) {
  WorkerPool pool = this->pool(1, std::nullopt);
  campaign::System local(faulty_campaign(), faulty_registry());
  InProcessEvaluator in(local);
  for (double y : {-0.75, 0.125, 0.9}) {
    const Task t{3, {0.5, y}, 0, 5};
    const auto a = evaluate(pool, t), b = evaluate(in, t);
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(a.robustness, b.robustness);
    EXPECT_EQ(a.robustness, y);
    EXPECT_EQ(a.predicates, b.predicates);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.cost, b.cost);
  }
  EXPECT_EQ(pool.started(), 1u);  // plugins loaded once, not per evaluation
}

TEST_F(WorkerPoolTest, PluginErrorsAreJudgedAsInProcess) {
  WorkerPool pool = this->pool(1, std::nullopt);
  const auto nan = evaluate(pool, faulty_task(nan_signal));
  ASSERT_FALSE(nan.ok());
  EXPECT_EQ(nan.failure->reason, FailureReason::non_finite);
  const auto thrown = evaluate(pool, faulty_task(throws));
  ASSERT_FALSE(thrown.ok());
  EXPECT_EQ(thrown.failure->reason, FailureReason::plugin_error);
  EXPECT_NE(thrown.failure->message.find("asked to throw"), std::string::npos) << thrown.failure->message;
  EXPECT_EQ(pool.started(), 1u);  // the worker survived both
}

struct Fatal {
  Mode mode;
  std::string words;  // in the failure message
};

class FatalFault : public ::testing::TestWithParam<Fatal>, public Pools {};

TEST_P(FatalFault, CostsOneEvaluationAndTheWorkerIsRestarted) {
  const Fatal &fatal = GetParam();
  WorkerPool pool = this->pool(1, std::nullopt);
  const auto r = evaluate(pool, faulty_task(fatal.mode));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.failure->reason, FailureReason::crash);
  EXPECT_NE(r.failure->message.find(fatal.words), std::string::npos) << r.failure->message;
  EXPECT_DOUBLE_EQ(r.cost, 1.0);
  EXPECT_TRUE(std::isnan(r.robustness));
  const auto next = evaluate(pool, faulty_task(behave));
  ASSERT_TRUE(next.ok());
  EXPECT_EQ(next.robustness, 0.25);
  EXPECT_EQ(pool.started(), 2u);
}

INSTANTIATE_TEST_SUITE_P(Faults, FatalFault,
                         ::testing::Values(Fatal{segfault, "signal 11"}, Fatal{aborts, "signal 6"},
                                           Fatal{exits, "exited with status 7"}),
                         [](const auto &info) { return std::to_string(info.param.mode); });

TEST_F(WorkerPoolTest, HangIsATimeoutAndTheWorkerIsReplaced) {
  WorkerPool pool = this->pool(1, 0.3);
  const auto r = evaluate(pool, faulty_task(hangs));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.failure->reason, FailureReason::timeout);
  EXPECT_GE(r.wall_time, 0.3);
  EXPECT_LT(r.wall_time, 10.0);
  const auto next = evaluate(pool, faulty_task(behave));
  ASSERT_TRUE(next.ok());
  EXPECT_EQ(pool.started(), 2u);
}

TEST_F(WorkerPoolTest, OutcomesComeBackInTheOrderTheyFinish) {
  WorkerPool pool = this->pool(2, 0.5);
  EXPECT_EQ(pool.capacity(), 2u);
  pool.submit(faulty_task(hangs, 1));
  pool.submit(faulty_task(behave, 2));
  EXPECT_EQ(pool.in_flight(), 2u);
  EXPECT_THROW(pool.submit(faulty_task(behave, 3)), RuntimeError);  // over capacity
  const Outcome first = pool.wait_any();
  EXPECT_EQ(first.ticket, 2u);
  EXPECT_TRUE(first.result.ok());
  const Outcome second = pool.wait_any();
  EXPECT_EQ(second.ticket, 1u);
  ASSERT_FALSE(second.result.ok());
  EXPECT_EQ(second.result.failure->reason, FailureReason::timeout);
  EXPECT_EQ(pool.in_flight(), 0u);
}

TEST_F(WorkerPoolTest, BadTaskIsRefusedBeforeAnythingStarts) {
  WorkerPool pool = this->pool(1, std::nullopt);
  EXPECT_THROW(pool.submit({0, {0.5, 2.0}, 0, 1}), InputError);
  EXPECT_THROW(pool.submit({0, {0.5, 0.0}, 4, 1}), InputError);
  EXPECT_EQ(pool.in_flight(), 0u);
  EXPECT_THROW(this->pool(1, -1.0), InputError);
}

}  // namespace
}  // namespace mfal::evaluation::test
