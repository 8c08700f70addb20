#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "da_bsp_planner/core/inference/association.h"
#include "da_bsp_planner/paper/abstract_example.h"
#include "da_bsp_planner/paper/linear_gaussian_model.h"
#include "da_bsp_planner/paper/range_bearing_model.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

const StateSpace kPlane = StateSpace::euclidean(2);

LinearGaussianModel identityModel(std::vector<Eigen::VectorXd> offsets, double sigma) {
  LinearGaussianSpec spec;
  spec.H = Eigen::Matrix2d::Identity();
  spec.R = Eigen::Matrix2d::Identity() * sigma * sigma;
  spec.offsets = std::move(offsets);
  return LinearGaussianModel(spec);
}

TEST(Association, SingleSceneLinearUpdateIsTheKalmanUpdate) {
  const LinearGaussianModel model = identityModel({Eigen::Vector2d(0, 0)}, 0.2);
  Gmm prior;
  prior.components = {makeComponent(1.0, Eigen::Vector2d(1.0, 2.0), Eigen::Matrix2d::Identity() * 0.09)};
  const Eigen::Vector2d z(1.3, 1.8);
  const UpdateResult r = update(prior, *model.bind(z), UniformEvents(1), kPlane, UpdateOptions());
  ASSERT_EQ(r.posterior.size(), 1u);
  const double k = 0.09 / (0.09 + 0.04);
  EXPECT_LT((r.posterior.components[0].mean - (Eigen::Vector2d(1.0, 2.0) + k * (z - Eigen::Vector2d(1.0, 2.0)))).norm(), 1e-12);
  EXPECT_NEAR(r.posterior.components[0].cov(0, 0), (1 - k) * 0.09, 1e-12);
}

TEST(Association, WeightsAreNormalisedOverAllComponentsNotPerComponent) {
  // Two floors, equally likely a priori; the observation fits only the pose of floor 1. Normalised per
  // prior component the weights would stay 0.5 / 0.5.
  const LinearGaussianModel model = identityModel({Eigen::Vector2d(0, 0)}, 0.1);
  Gmm prior;
  prior.components = {makeComponent(0.5, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity() * 0.04, 0),
                      makeComponent(0.5, Eigen::Vector2d(2, 0), Eigen::Matrix2d::Identity() * 0.04, 1)};
  const UpdateResult r = update(prior, *model.bind(Eigen::Vector2d(2.05, 0.0)), UniformEvents(1), kPlane, UpdateOptions());
  ASSERT_TRUE(isValidBelief(r.posterior, 2));
  EXPECT_GT(heaviest(r.posterior).weight, 0.99);
  EXPECT_EQ(heaviest(r.posterior).floor, 1);
}

TEST(Association, DaSplitsOverAliasedScenesMlKeepsOnePerComponent) {
  AbstractExampleOptions o;
  const AbstractWorld w = makeAbstractWorld(Aliasing::kAll, o);
  const Gmm propagated = propagate(w.prior, *w.motion, w.primitives[0]);
  const auto z = w.model->bind(w.model->predict(Eigen::Vector2d(0.1, 2.0), 1));
  UpdateOptions da;
  const UpdateResult rda = update(propagated, *z, *w.events, kPlane, da);
  EXPECT_EQ(rda.posterior.size(), 3u);
  EXPECT_TRUE(isValidBelief(rda.posterior, 2));
  UpdateOptions ml;
  ml.policy = AssociationPolicy::kMl;
  const UpdateResult rml = update(propagated, *z, *w.events, kPlane, ml);
  ASSERT_EQ(rml.posterior.size(), 1u);
  EXPECT_EQ(rml.posterior.components[0].scene, heaviest(rda.posterior).scene);
  EXPECT_EQ(rml.posterior.components[0].scene, 1);  // the object nearest the prior mean
}

TEST(Association, PointHypothesesFailTheCounterExampleDaDoesNot) {
  // Two corridors: p1 tight around its mean, p2 wide. The robot is in corridor 2, off p2's mean. At the
  // means, p1 explains z better; with the pose uncertainty integrated, only p2 can.
  const LinearGaussianModel model = identityModel({Eigen::Vector2d(0, 0)}, 0.1);
  Gmm prior;
  prior.components = {makeComponent(0.5, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity() * 0.05 * 0.05, 0),
                      makeComponent(0.5, Eigen::Vector2d(3, 0), Eigen::Matrix2d::Identity() * 1.0, 1)};
  const auto z = model.bind(Eigen::Vector2d(1.2, 0.0));
  UpdateOptions da;
  const UpdateResult rda = update(prior, *z, UniformEvents(1), kPlane, da);
  UpdateOptions point;
  point.policy = AssociationPolicy::kPoint;
  const UpdateResult rpt = update(prior, *z, UniformEvents(1), kPlane, point);
  EXPECT_EQ(heaviest(rda.posterior).floor, 1);
  EXPECT_GT(heaviest(rda.posterior).weight, 0.99);
  EXPECT_EQ(heaviest(rpt.posterior).floor, 0);
  EXPECT_GT(heaviest(rpt.posterior).weight, 0.99);
}

TEST(Association, ParsimoniousWhereThereIsNoAliasing) {
  // A belief well inside one stripe: only that scene is a candidate, one hypothesis is solved.
  AbstractExampleOptions o;
  const AbstractWorld w = makeAbstractWorld(Aliasing::kAll, o);
  const Gmm propagated = propagate(w.prior, *w.motion, w.primitives[1]);  // right: x ~ N(2, 0.26)
  Gmm narrow = propagated;
  narrow.components[0].cov = Eigen::Matrix2d::Identity() * 0.04;
  const auto z = w.model->bind(w.model->predict(Eigen::Vector2d(2.0, 0.0), 2));
  const UpdateResult r = update(narrow, *z, *w.events, kPlane, UpdateOptions());
  EXPECT_EQ(r.hypotheses, 1u);
  EXPECT_EQ(r.posterior.size(), 1u);
  EXPECT_EQ(r.support, 3u);
}

TEST(Association, UnexplainableObservationKeepsThePrior) {
  const LinearGaussianModel model = identityModel({Eigen::Vector2d(0, 0)}, 0.1);
  Gmm prior;
  prior.components = {makeComponent(2.0, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity())};
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    const UpdateResult r = update(prior, *model.bind(Eigen::Vector2d(bad, 0.0)), UniformEvents(1), kPlane, UpdateOptions());
    EXPECT_FALSE(r.informative);
    EXPECT_FALSE(r.message.empty());
    ASSERT_TRUE(isValidBelief(r.posterior, 2));
    EXPECT_EQ(r.posterior.components[0].mean, prior.components[0].mean);
  }
}

TEST(Association, CeresMapMatchesNumericOptimumAndHessian) {
  RangeBearingSpec spec;
  spec.landmarks = {Eigen::Vector2d(4.0, 2.0)};
  const RangeBearingModel model(spec);
  const StateSpace se2 = StateSpace::se2();
  const Gaussian prior{Eigen::Vector3d(0.0, 0.0, 0.3), Eigen::Vector3d(0.09, 0.09, 0.04).asDiagonal()};
  const auto lik = model.bind(model.predict(Eigen::Vector3d(0.2, -0.1, 0.25), 0));
  const LocalPosterior local = lik->solve(prior, 0);
  ASSERT_TRUE(local.usable()) << toString(local.status);
  auto neg_log_post = [&](const Eigen::Vector3d& x) { return -(lik->logLikelihood(x, 0) + logDensity(prior, x, se2)); };
  // Gradient zero at the MAP; the numeric Hessian's inverse is the Laplace covariance. Ceres' is the
  // Gauss-Newton J^T J, which drops the residuals' second derivatives: within 5% here.
  const double h = 1e-4;
  Eigen::Matrix3d H;
  const Eigen::Vector3d x0 = local.posterior.mean;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d ea = Eigen::Vector3d::Zero();
    ea[a] = h;
    EXPECT_NEAR((neg_log_post(x0 + ea) - neg_log_post(x0 - ea)) / (2 * h), 0.0, 1e-3);
    for (int b = 0; b < 3; ++b) {
      Eigen::Vector3d eb = Eigen::Vector3d::Zero();
      eb[b] = h;
      H(a, b) =
          (neg_log_post(x0 + ea + eb) - neg_log_post(x0 + ea - eb) - neg_log_post(x0 - ea + eb) + neg_log_post(x0 - ea - eb)) /
          (4 * h * h);
    }
  }
  const Eigen::Matrix3d numeric_cov = H.inverse();
  EXPECT_LT((numeric_cov - local.posterior.cov).cwiseAbs().maxCoeff(), 0.05 * numeric_cov.cwiseAbs().maxCoeff());
}

TEST(Association, AliasedLandmarksSplitTheSe2Belief) {
  // Two identical landmarks 2 m apart, a belief wide enough to cover both: the belief splits in two.
  RangeBearingSpec spec;
  spec.landmarks = {Eigen::Vector2d(3.0, 1.0), Eigen::Vector2d(3.0, -1.0)};
  const RangeBearingModel model(spec);
  const StateSpace se2 = StateSpace::se2();
  Gmm prior;
  // Prior mean midway between the pose seeing landmark 0 and the one seeing landmark 1 alike.
  prior.components = {makeComponent(1.0, Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal())};
  const auto z = model.bind(model.predict(Eigen::Vector3d(0.0, 0.0, 0.0), 0));
  const UpdateResult r = update(prior, *z, UniformEvents(2), se2, UpdateOptions());
  ASSERT_TRUE(isValidBelief(r.posterior, 3));
  ASSERT_EQ(r.posterior.size(), 2u);
  EXPECT_NEAR(r.posterior.components[0].weight, 0.5, 0.1);
}

}  // namespace
}  // namespace da_bsp
