// A plugin whose manifest says "fork_safe": false never runs in a forked
// worker: its campaigns get exec'ed workers (mfal-worker, which inherit
// nothing of this process), so isolation "process" and timeouts work for it
// as for any plugin; "exec" asks for exec'ed workers for every plugin. The
// setup an exec'ed worker gets rebuilds exactly the host's system, and a
// missing worker binary is an error that says where it was looked for.
#include "campaign/check.hpp"
#include "common/errors.hpp"
#include "config/paths.hpp"
#include "evaluation/exec_worker.hpp"
#include "evaluation/in_process.hpp"
#include "evaluation/make_evaluator.hpp"
#include "evaluation/worker_pool.hpp"
#include "faulty_system.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include <fcntl.h>
#include <unistd.h>

namespace mfal::evaluation::test {
namespace {

using nlohmann::json;

// A random search (no acquisition plugin to check) over `levels`.
campaign::Campaign with_levels(const json &levels, const json &evaluation = json::object()) {
  return faulty_campaign({{"system", {{"levels", levels}, {"specification", {{"formula", "always (y > 0)"}}}}},
                          {"method", {{"name", "random"}}},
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

// make_evaluator looks for mfal-worker next to the executable: here, the
// build's bin folder stands in for it, as the Python module's does.
struct ForkSafety : ::testing::Test {
  void SetUp() override { config::set_executable_dir(std::filesystem::path(MFAL_WORKER_BINARY).parent_path()); }
};

TEST_F(ForkSafety, ManifestFlagIsRead) {
  EXPECT_TRUE(faulty_registry().find("fx-faulty").fork_safe);
  EXPECT_FALSE(faulty_registry().find("fx-faulty-unforkable").fork_safe);
}

TEST_F(ForkSafety, AnUnforkablePluginGetsExecedWorkers) {
  const auto safe = with_levels({"fx-faulty"});
  campaign::System safe_system(safe, faulty_registry());
  EXPECT_TRUE(safe_system.fork_unsafe_plugins().empty());

  for (const json &levels : {json{"fx-faulty-unforkable"}, json{"fx-faulty", "fx-faulty-unforkable"}}) {
    const auto unsafe = with_levels(levels, {{"timeout", 5}});
    EXPECT_EQ(check_error(unsafe), "");  // a timeout is fine: the workers are processes
    campaign::System unsafe_system(unsafe, faulty_registry());
    ASSERT_EQ(unsafe_system.fork_unsafe_plugins().size(), 1u);
    EXPECT_NE(unsafe_system.fork_unsafe_plugins()[0].find("'fx-faulty-unforkable' ("), std::string::npos);
    const auto evaluator = make_evaluator(unsafe, faulty_registry(), unsafe_system);
    auto *pool = dynamic_cast<WorkerPool *>(evaluator.get());
    ASSERT_NE(pool, nullptr);
    Task t = faulty_task(behave);
    t.level = unsafe_system.top_level();
    EXPECT_EQ(evaluate(*evaluator, t).robustness, 0.25);
    t.x[0] = segfault + 0.5;
    const auto crashed = evaluate(*evaluator, t);
    ASSERT_FALSE(crashed.ok());
    EXPECT_EQ(crashed.failure->reason, FailureReason::crash);
    EXPECT_EQ(pool->started(), 1u);
  }
  EXPECT_EQ(check_error(with_levels({"fx-faulty-unforkable"}, {{"isolation", "process"}})), "");
  const auto in_process = with_levels({"fx-faulty-unforkable"}, {{"isolation", "in-process"}});
  campaign::System in_process_system(in_process, faulty_registry());
  EXPECT_NE(dynamic_cast<InProcessEvaluator *>(make_evaluator(in_process, faulty_registry(), in_process_system).get()),
            nullptr);
}

TEST_F(ForkSafety, ExecIsolationExecsEveryPlugin) {
  const auto c = with_levels({"fx-faulty"}, {{"isolation", "exec"}, {"timeout", 0.3}});
  EXPECT_EQ(check_error(c), "");
  campaign::System system(c, faulty_registry());
  const auto evaluator = make_evaluator(c, faulty_registry(), system);
  ASSERT_NE(dynamic_cast<WorkerPool *>(evaluator.get()), nullptr);
  const auto hung = evaluate(*evaluator, faulty_task(hangs));
  ASSERT_FALSE(hung.ok());
  EXPECT_EQ(hung.failure->reason, FailureReason::timeout);
  EXPECT_EQ(evaluate(*evaluator, faulty_task(behave)).robustness, 0.25);
  EXPECT_EQ(campaign::to_json(c).at("evaluation").at("isolation"), "exec");
}

TEST_F(ForkSafety, AnExecedWorkerInheritsNoDescriptorButItsSocket) {
  // Open here without close-on-exec, as a results folder's lock might be.
  const auto file = std::filesystem::temp_directory_path() / "mfal-17b-inherited-descriptor";
  const int fd = ::open(file.c_str(), O_CREAT | O_WRONLY, 0600);
  ASSERT_GE(fd, 0);
  const auto c = with_levels({"fx-faulty"});
  campaign::System system(c, faulty_registry());
  Task t{0, {static_cast<double>(count_descriptors), 1.0}, 0, 1};  // robustness: min(y = 1, the count)
  WorkerPool forked(system, 1, std::nullopt);
  EXPECT_EQ(evaluate(forked, t).robustness, 1.0);  // a fork keeps them all: the test can fail
  WorkerPool execed(system, 1, std::nullopt, ExecWorker{MFAL_WORKER_BINARY, encode_setup(c, faulty_registry())});
  EXPECT_EQ(evaluate(execed, t).robustness, 0.0);
  ::close(fd);
  std::filesystem::remove(file);
}

TEST_F(ForkSafety, AMissingWorkerBinaryIsNamed) {
  const auto dir = std::filesystem::temp_directory_path() / "mfal-no-worker-here";
  try {
    exec_worker_binary(dir);
    FAIL() << "no error";
  } catch (const RuntimeError &e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((dir / "mfal-worker").string() + " is missing"), std::string::npos) << what;
    EXPECT_NE(what.find("\"in-process\""), std::string::npos) << what;
  }
  EXPECT_EQ(exec_worker_binary(std::filesystem::path(MFAL_WORKER_BINARY).parent_path()), MFAL_WORKER_BINARY);
}

TEST_F(ForkSafety, TheSetupRebuildsTheHostsSystemOrIsRefused) {
  auto c = faulty_campaign({{"space", {{"params", {{"y", {{"lower", -0.5}}}, {"mode", json::object()}}}}}});
  campaign::order_params(c, {"y", "mode"});
  const WorkerSetup setup = decode_setup(encode_setup(c, faulty_registry()));
  EXPECT_EQ(campaign::to_json(setup.campaign).at("space"), campaign::to_json(c).at("space"));  // the host's order
  EXPECT_EQ(setup.registry.manifests().size(), 2u);  // the simulator and the specification
  EXPECT_EQ(setup.registry.find("fx-faulty").path, faulty_registry().find("fx-faulty").path);

  c.levels[0].config["changed"] = "after parsing";  // not what the document says
  EXPECT_THROW(decode_setup(encode_setup(c, faulty_registry())), InputError);
  campaign::System system(faulty_campaign(), faulty_registry());
  try {
    WorkerPool pool(system, 1, std::nullopt, ExecWorker{MFAL_WORKER_BINARY, encode_setup(c, faulty_registry())});
    FAIL() << "no error";
  } catch (const RuntimeError &e) {
    EXPECT_NE(std::string(e.what()).find("could not set up: worker setup: the campaign parses into another system"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(decode_setup("{\"campaign\": 1}"), InputError);
}

}  // namespace
}  // namespace mfal::evaluation::test
