#include "common/sim/engine_set.h"

#include <gtest/gtest.h>

#include <random>

namespace titan::sim {
namespace {

// Without Jacobians the thrust loads are those of the full evaluation bit for bit (and the
// Jacobians zero), clamped or not: two off-centre SRMs, two stage I chambers, roll jets.
TEST(ThrustAt, WithoutJacobiansTheLoadsAreTheSame) {
  EngineSet set;
  const Eigen::Vector3d points[4] = {
      {-2.0, 0.0, 3.1}, {-2.0, 0.0, -3.1}, {-1.0, 0.7, 0.0}, {-1.0, -0.7, 0.0}};
  for (int k = 0; k < 4; ++k) {
    ActiveEngine& e = set.engine[static_cast<std::size_t>(k)];
    e.thrust = 6.0e6 / (k + 1);
    e.point_B = points[k];
    e.max_deflection = k < 2 ? 0.087 : 0.1;
    e.roll_mix = RollMix(e.point_B);
    set.thrust += e.thrust;
  }
  set.count = 4;
  set.roll_jet_torque = 2000.0;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const Eigen::Vector3d cg(18.0, 0.01, -0.02);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng));
    for (bool clamp : {false, true}) {
      const ThrustLoads full = ThrustAt(set, cg, c, clamp);
      const ThrustLoads loads = ThrustAt(set, cg, c, clamp, false);
      EXPECT_EQ(loads.force_B, full.force_B);
      EXPECT_EQ(loads.moment_B, full.moment_B);
      EXPECT_EQ(loads.max_deflection, full.max_deflection);
      EXPECT_EQ(loads.limited, full.limited);
      EXPECT_TRUE(loads.d_force_dc.isZero(0.0));
      EXPECT_TRUE(loads.d_moment_dc.isZero(0.0));
      EXPECT_FALSE(full.d_force_dc.isZero(0.0));
    }
  }
}

}  // namespace
}  // namespace titan::sim
