// The worker frames carry every field of a result the host uses: the known
// failure region too (the efficacy metrics' exact "regions found"), and its
// absence.
#include "evaluation/worker_protocol.hpp"

#include <gtest/gtest.h>

namespace mfal::evaluation::protocol {
namespace {

TEST(WorkerProtocol, OutcomeRoundTripKeepsTheRegion) {
  Outcome o;
  o.ticket = 7;
  o.result.robustness = -0.25;
  o.result.predicates = {-0.25, 1.5};
  o.result.steps = 3;
  o.result.wall_time = 0.5;
  for (const std::optional<int> region : {std::optional<int>(3), std::optional<int>(0), std::optional<int>()}) {
    o.result.region = region;
    const auto back = decode_outcome(encode(o));
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->ticket, 7u);
    EXPECT_EQ(back->result.robustness, -0.25);
    EXPECT_EQ(back->result.predicates, o.result.predicates);
    EXPECT_EQ(back->result.steps, 3u);
    EXPECT_EQ(back->result.region, region);
  }
}

// A replay's task asks for the trace; its outcome carries it (JSON), and
// an outcome without one decodes to null.
TEST(WorkerProtocol, TraceRequestAndTraceRoundTrip) {
  const Task t{9, {0.5, -1.0}, 1, 42, true};
  const auto task = decode_task(encode(t));
  ASSERT_TRUE(task.has_value());
  EXPECT_TRUE(task->trace);
  EXPECT_EQ(task->x, t.x);
  Task plain = t;
  plain.trace = false;
  EXPECT_FALSE(decode_task(encode(plain))->trace);
  Outcome o;
  o.ticket = 9;
  o.result.robustness = 0.5;
  o.trace = {{"signals", {"y"}}, {"signal_values", {{0.5}, {0.25}}}};
  const auto back = decode_outcome(encode(o));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->trace, o.trace);
  o.trace = nullptr;
  EXPECT_TRUE(decode_outcome(encode(o))->trace.is_null());
}

TEST(WorkerProtocol, TruncatedOutcomeIsRejected) {
  Outcome o;
  o.result.region = 2;
  const std::string frame = encode(o);
  EXPECT_FALSE(decode_outcome(frame.substr(0, frame.size() - 1)).has_value());
}

}  // namespace
}  // namespace mfal::evaluation::protocol
