// The DA-aware update on laser scans: a component spanning two aliased offices splits in two; one
// inside an unambiguous place does not split (parsimonious data association).
#include <gtest/gtest.h>

#include "da_bsp_planner/core/inference/association.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "laser_fixtures.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

class LaserAssociation : public ::testing::Test {
 protected:
  World world = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  LaserModel model{world, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions()};
  SceneEvents events{world};
  StateSpace se2 = StateSpace::se2();
};

TEST_F(LaserAssociation, AComponentSpanningTwoAliasedOfficesSplitsInTwo) {
  std::mt19937_64 rng(8);
  const Pose2 truth{3.0, 5.5, 1.2};
  const auto z = model.bind(noisyScan(model, truth, 0, 0.01, rng));
  Gmm prior;
  // Centred between the offices, wide enough along x to hold both.
  prior.components = {
      makeComponent(1.0, Eigen::Vector3d(6.5, 5.5, 1.2), Eigen::Vector3d(4.0 * 4.0, 0.3 * 0.3, 0.05 * 0.05).asDiagonal())};
  const UpdateResult r = update(prior, *z, events, se2, UpdateOptions());
  ASSERT_TRUE(r.informative) << r.message;
  ASSERT_TRUE(isValidBelief(r.posterior, 3));
  ASSERT_EQ(r.posterior.size(), 2u);
  for (const Component& c : r.posterior.components) {
    const double dx = std::min(std::abs(c.mean[0] - truth.x), std::abs(c.mean[0] - truth.x - 7.0));
    EXPECT_LT(dx, 0.05);
    EXPECT_NEAR(c.mean[1], truth.y, 0.05);
    EXPECT_NEAR(c.weight, 0.5, 0.15);  // the prior is symmetric about the gap between the offices
  }
  EXPECT_NE(r.posterior.components[0].scene, r.posterior.components[1].scene);
}

TEST_F(LaserAssociation, AComponentInsideOnePlaceDoesNotSplit) {
  std::mt19937_64 rng(9);
  const Pose2 truth{3.0, 5.5, 1.2};
  const auto z = model.bind(noisyScan(model, truth, 0, 0.01, rng));
  Gmm prior;
  prior.components = {makeComponent(1.0, Eigen::Vector3d(3.1, 5.45, 1.18), Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal())};
  const UpdateResult r = update(prior, *z, events, se2, UpdateOptions());
  EXPECT_EQ(r.hypotheses, 1u);  // one scan match, as without data association
  ASSERT_EQ(r.posterior.size(), 1u);
  EXPECT_NEAR(r.posterior.components[0].mean[0], truth.x, 0.03);
  EXPECT_EQ(world.scenes[r.posterior.components[0].scene].name, "office_a");
}

TEST_F(LaserAssociation, MlCommitsToOneOfficePointIgnoresTheSpread) {
  std::mt19937_64 rng(8);
  const Pose2 truth{3.0, 5.5, 1.2};
  const auto z = model.bind(noisyScan(model, truth, 0, 0.01, rng));
  Gmm prior;
  prior.components = {makeComponent(1.0, Eigen::Vector3d(6.5, 5.5, 1.2), Eigen::Vector3d(16.0, 0.09, 0.0025).asDiagonal())};
  UpdateOptions ml;
  ml.policy = AssociationPolicy::kMl;
  EXPECT_EQ(update(prior, *z, events, se2, ml).posterior.size(), 1u);
}

}  // namespace
}  // namespace da_bsp
