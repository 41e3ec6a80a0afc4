// The training step can fit: a tiny network on a fixed synthetic scene (the initial field turned
// by +-30 deg on either half) halves its loss within a few dozen steps.
#include "learn_test_support.hpp"
#include "orfield/learn/trainer.hpp"

namespace orfield::learn {
namespace {

TEST(Overfit, TinyNetworkHalvesItsLossOnAFixedScene) {
  const std::vector<observe::SampleTensors> batch = {test::turnSample(test::tinyGrid(), M_PI / 6),
                                                     test::turnSample(test::tinyGrid(), M_PI / 6)};
  const std::vector<double> losses = overfit(test::tinySpec(), batch, 60, 1e-2, 0);
  ASSERT_EQ(losses.size(), 60u);
  EXPECT_GT(losses.front(), 0.05);  // +-30 deg is 1/6 half-turn: an untrained net is off
  EXPECT_LT(losses.back(), 0.5 * losses.front())
      << "first " << losses.front() << ", last " << losses.back();
}

}  // namespace
}  // namespace orfield::learn
