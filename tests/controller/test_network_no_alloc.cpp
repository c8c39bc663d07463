// act() allocates nothing: this file is built together with the network's
// sources under EIGEN_RUNTIME_NO_MALLOC, so any heap allocation by Eigen
// inside act() aborts with an assertion.
#include "network.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mlp = mfal::plugins::mlp;

TEST(PolicyNetwork, ActDoesNotAllocate) {
  for (bool discrete : {true, false}) {
    mlp::Policy p;
    p.obs_mean = Eigen::VectorXd::Constant(8, 0.1);
    p.obs_std = Eigen::VectorXd::Constant(8, 2.0);
    p.obs_clip = 5.0;
    int in = 8;
    for (int out : {64, 64, 2}) {
      p.layers.push_back({Eigen::MatrixXd::Constant(out, in, 0.01 * out), Eigen::VectorXd::Constant(out, 0.1),
                          out == 2 ? mlp::Activation::linear : mlp::Activation::relu});
      in = out;
    }
    p.head = discrete ? mlp::HeadType::discrete : mlp::HeadType::continuous;
    p.num_actions = 2;
    p.bounding = mlp::Bounding::squash;
    p.action_low = {-1.0, -1.0};
    p.action_high = {1.0, 1.0};
    if (discrete) {
      p.action_low.clear();
      p.action_high.clear();
    }
    mlp::PolicyNetwork net(p);
    std::vector<double> obs(8, 0.5), action(discrete ? 1 : 2);
    Eigen::internal::set_is_malloc_allowed(false);
    for (int k = 0; k < 100; ++k) {
      obs[k % 8] += 0.1;
      net.act(obs.data(), action.data());
    }
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_TRUE(std::isfinite(action[0]));
  }
}

// The detector itself works in this build (NDEBUG is undefined for it).
// "threadsafe": the dying child is this test binary started afresh, not a
// fork of it (a fork of a process with other threads can hang in a lock,
// the sanitizers' allocator's included).
TEST(PolicyNetwork, AllocationDetectorIsActive) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
      {
        Eigen::internal::set_is_malloc_allowed(false);
        Eigen::VectorXd v(100);
        v.setZero();
      },
      "");
}
