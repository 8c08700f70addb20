// Every Options::validate() rejects a bad value with a message that names the field.
#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "da_bsp_planner/core/inference/association.h"
#include "da_bsp_planner/core/planning/cost.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/paper/abstract_example.h"
#include "da_bsp_planner/paper/linear_gaussian_model.h"
#include "da_bsp_planner/paper/linear_motion_model.h"
#include "da_bsp_planner/paper/range_bearing_model.h"

namespace da_bsp {
namespace {

void expectRejectedNaming(const std::function<void()>& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "accepted a bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << "message '" << e.what() << "' does not name " << field;
  }
}

TEST(Options, DefaultsAreValid) {
  EXPECT_NO_THROW(UpdateOptions().validate());
  EXPECT_NO_THROW(CostOptions().validate());
  EXPECT_NO_THROW(PlannerOptions().validate());
  EXPECT_NO_THROW(AbstractExampleOptions().validate());
}

TEST(Options, UpdateOptionsRejectBadValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double bad : {0.0, 1.0, -0.1, 2.0, nan}) {
    UpdateOptions o;
    o.prune_relative = bad;
    expectRejectedNaming([&] { o.validate(); }, "prune_relative");
  }
  UpdateOptions o;
  o.candidate_sigma = -1.0;
  expectRejectedNaming([&] { o.validate(); }, "candidate_sigma");
  o = UpdateOptions();
  o.max_components = 0;
  expectRejectedNaming([&] { o.validate(); }, "max_components");
  o = UpdateOptions();
  o.merge_gate_squared = nan;
  expectRejectedNaming([&] { o.validate(); }, "merge_gate_squared");
}

TEST(Options, CostAndPlannerOptionsRejectBadValues) {
  CostOptions c;
  c.ambiguity_epsilon = 0.0;
  expectRejectedNaming([&] { c.validate(); }, "ambiguity_epsilon");
  c = CostOptions();
  c.uncertainty_weight = -1.0;
  expectRejectedNaming([&] { c.validate(); }, "uncertainty_weight");
  PlannerOptions p;
  p.samples = 0;
  expectRejectedNaming([&] { p.validate(); }, "samples");
  p = PlannerOptions();
  p.threads = 0;
  expectRejectedNaming([&] { p.validate(); }, "threads");
  p = PlannerOptions();
  p.update.prune_relative = 5.0;
  expectRejectedNaming([&] { p.validate(); }, "prune_relative");
  p = PlannerOptions();
  p.cost.goal_weight = -2.0;
  expectRejectedNaming([&] { p.validate(); }, "goal_weight");
  expectRejectedNaming([] { parsePolicy("greedy"); }, "association policy");
  expectRejectedNaming([] { parseCovarianceCost("biggest"); }, "covariance cost");
}

TEST(Options, ModelSpecsRejectBadCovariances) {
  LinearGaussianSpec spec;
  spec.H = Eigen::Matrix2d::Identity();
  spec.offsets = {Eigen::Vector2d::Zero()};
  spec.R = -Eigen::Matrix2d::Identity();
  expectRejectedNaming([&] { LinearGaussianModel m(spec); }, "R");
  spec.R = Eigen::Matrix2d::Identity();
  spec.offsets = {Eigen::Vector3d::Zero()};
  expectRejectedNaming([&] { LinearGaussianModel m(spec); }, "offsets[0]");
  expectRejectedNaming([] { LinearMotionModel m(Eigen::Matrix2d::Identity() * -0.1); }, "process noise Q");
  RangeBearingSpec rb;
  expectRejectedNaming([&] { RangeBearingModel m(rb); }, "landmarks");
  rb.landmarks = {Eigen::Vector2d::Zero()};
  rb.max_iterations = 0;
  expectRejectedNaming([&] { RangeBearingModel m(rb); }, "max_iterations");
}

TEST(Options, StripesAndAbstractExampleRejectBadValues) {
  expectRejectedNaming([] { StripeEvents s(0, {{0.0, 1.0}, {0.5, 2.0}}); }, "overlap");
  expectRejectedNaming([] { StripeEvents s(0, {{1.0, 1.0}}); }, "lower < upper");
  AbstractExampleOptions o;
  o.prior_sigma = -0.5;
  expectRejectedNaming([&] { o.validate(); }, "prior_sigma");
  o = AbstractExampleOptions();
  o.samples = 0;
  expectRejectedNaming([&] { o.validate(); }, "samples");
}

}  // namespace
}  // namespace da_bsp
