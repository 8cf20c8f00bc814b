#include "fusion_core/state/state_layout.h"

#include "fusion_core/state/information_contribution.h"

#include <gtest/gtest.h>

#include <string>

namespace fusion_core {
namespace state {
namespace {

TEST(StateLayout, EveryLayoutHasAnIdAndTheExchangedOneIsKnown) {
  EXPECT_EQ(std::string(layoutName(VelocityLayout::kId)), "velocity");
  EXPECT_EQ(std::string(layoutName(SharedLayout::kId)), "thesis_shared");
  EXPECT_EQ((exchangedLayout<OdometerLayout, 3>()), LayoutId::kCommon);
  EXPECT_EQ((exchangedLayout<OdometerLayout, 5>()), LayoutId::kOdometer);
  EXPECT_EQ((exchangedLayout<VelocityLayout, 5>()), LayoutId::kVelocity);
  // A contribution that does not say takes the layout its size implies.
  EXPECT_EQ(Contribution<3>().layout, LayoutId::kCommon);
  EXPECT_EQ(Contribution<5>().layout, LayoutId::kVelocity);
  EXPECT_EQ(Contribution<6>().layout, LayoutId::kThesisShared);
  EXPECT_EQ(angularStates<VelocityLayout>(), 1u << kTheta);
}

TEST(PeerName, HoldsNamesUpToItsCapacity) {
  const PeerName a("/robot/fusion/imu");
  EXPECT_EQ(a.view(), "/robot/fusion/imu");
  EXPECT_TRUE(a.valid());
  EXPECT_TRUE(PeerName("a") < PeerName("b"));
  PeerName too_long(std::string(PeerName::kCapacity + 1, 'x'));
  EXPECT_FALSE(too_long.valid());
  EXPECT_TRUE(too_long.empty());
  EXPECT_TRUE(PeerName(std::string(PeerName::kCapacity, 'x')).valid());
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
