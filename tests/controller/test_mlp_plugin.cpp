// The `mlp` controller plugin, loaded by the registry from its real .so:
// same actions as the in-process network, deterministic, and create-time
// refusals with messages that say what disagrees.
#include "network.hpp"
#include "plugin_folder.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace mlp = mfal::plugins::mlp;
using nlohmann::json;

namespace {

class PluginFolder : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(folder_.registry().problems().empty()) << folder_.registry().problems().front(); }

  // A random 3 -> 8 -> 8 -> out policy.
  json random_policy(const std::string &activation, const json &head, int out) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto values = [&](int n) {
      std::vector<double> v(static_cast<size_t>(n));
      for (double &x : v) x = u(rng);
      return v;
    };
    json layers = json::array();
    int in = 3;
    for (int rows : {8, 8, out}) {
      layers.push_back({{"weights", {{"shape", {rows, in}}, {"data", values(rows * in)}}},
                        {"bias", values(rows)},
                        {"activation", rows == out ? "linear" : activation}});
      in = rows;
    }
    return {{"version", 1},
            {"observation", {{"dim", 3}, {"mean", values(3)}, {"std", {0.5, 1.0, 2.0}}, {"clip", 3.0}}},
            {"layers", layers},
            {"head", head}};
  }
  void write(const std::string &name, const json &doc) { folder_.write(name, doc); }

  static mfal::sdk::Layout layout(bool discrete, int n) {
    mfal::sdk::Layout l;
    l.obs_names = {"a", "b", "c"};
    l.discrete = discrete;
    if (discrete) {
      l.num_actions = n;
    } else {
      l.action_lower.assign(static_cast<size_t>(n), -1.0);
      l.action_upper.assign(static_cast<size_t>(n), 2.0);
    }
    return l;
  }

  std::string create_error(const mfal::sdk::Layout &l, const json &overrides = json::object()) {
    return folder_.create_error(l, overrides);
  }

  mfal::test::MlpPluginFolder folder_{"mlp_plugin"};
};

}  // namespace

TEST_F(PluginFolder, ActsLikeTheInProcessNetwork) {
  for (bool discrete : {true, false}) {
    const json head = discrete ? json{{"type", "discrete"}, {"num_actions", 4}}
                               : json{{"type", "continuous"}, {"bounding", "squash"}};
    const json doc = random_policy(discrete ? "relu" : "tanh", head, discrete ? 4 : 2);
    write("p.policy.json", doc);
    const auto l = layout(discrete, discrete ? 4 : 2);
    auto ctrl = folder_.create(l);
    mlp::Policy p = mlp::parse_policy(doc, "p");
    mlp::bind_to_layout(p, l, "p");
    mlp::PolicyNetwork reference(p);

    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    std::set<double> seen;
    for (int k = 0; k < 200; ++k) {
      std::vector<double> obs{u(rng), u(rng), u(rng)}, a(l.action_dim()), b(l.action_dim());
      ctrl.act(obs.data(), a.data());
      reference.act(obs.data(), b.data());
      ASSERT_EQ(a, b) << "observation " << k;
      for (size_t i = 0; i < a.size(); ++i) {
        if (discrete) {
          EXPECT_TRUE(a[i] >= 0 && a[i] < 4 && a[i] == std::floor(a[i]));
        } else {
          EXPECT_GE(a[i], -1.0);
          EXPECT_LE(a[i], 2.0);
        }
      }
      seen.insert(a[0]);
    }
    EXPECT_GT(seen.size(), 1u) << "the policy should not be constant on random observations";
  }
}

TEST_F(PluginFolder, DeterministicAcrossCallsResetsAndInstances) {
  write("p.policy.json", random_policy("tanh", {{"type", "continuous"}, {"bounding", "clip"}}, 2));
  const auto l = layout(false, 2);
  auto one = folder_.create(l);
  auto two = folder_.create(l);
  const std::vector<double> obs{0.2, -1.3, 0.9}, other{3.0, 3.0, -3.0};
  std::vector<double> a(2), b(2), c(2), junk(2);
  one.reset(1);
  one.act(obs.data(), a.data());
  one.act(other.data(), junk.data());
  one.reset(99);
  one.act(obs.data(), b.data());
  two.reset(5);
  two.act(obs.data(), c.data());
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
}

TEST_F(PluginFolder, RefusesALayoutItCannotDrive) {
  write("p.policy.json", random_policy("tanh", {{"type", "discrete"}, {"num_actions", 4}}, 4));
  EXPECT_NE(create_error(layout(true, 3)).find("the policy chooses among 4 actions (/head/num_actions), the simulator offers 3"),
            std::string::npos)
      << create_error(layout(true, 3));
  EXPECT_NE(create_error(layout(false, 4)).find("discrete head"), std::string::npos);
  auto wide = layout(true, 4);
  wide.obs_names.push_back("d");
  EXPECT_NE(create_error(wide).find("reads 3 observations"), std::string::npos) << create_error(wide);
  EXPECT_EQ(create_error(layout(true, 4)), "(no error)");
}

TEST_F(PluginFolder, ReportsBadConfigAndFiles) {
  EXPECT_NE(create_error(layout(true, 4)).find("p.policy.json: cannot open the policy file"), std::string::npos)
      << create_error(layout(true, 4));
  EXPECT_NE(create_error(layout(true, 4), {{"policy", nullptr}}).find("/policy"), std::string::npos)
      << create_error(layout(true, 4), {{"policy", nullptr}});
  json doc = random_policy("tanh", {{"type", "discrete"}, {"num_actions", 4}}, 4);
  doc["layers"][1]["weights"]["shape"] = {8, 7};
  write("bad.policy.json", doc);
  const std::string e = create_error(layout(true, 4), {{"policy", "bad.policy.json"}});
  EXPECT_NE(e.find("bad.policy.json: /layers/1/weights: expected 8x8, got 8x7"), std::string::npos) << e;
  // A misspelt key is refused (the policy would still load: it must not pass silently).
  write("p.policy.json", random_policy("tanh", {{"type", "discrete"}, {"num_actions", 4}}, 4));
  const std::string key = create_error(layout(true, 4), {{"polcy", "p.policy.json"}});
  EXPECT_NE(key.find("config: /polcy: unknown key; did you mean 'policy'?"), std::string::npos) << key;
}
