// The DA-aware update on laser scans: a component spanning two aliased offices splits in two; one
// inside an unambiguous place does not split (parsimonious data association).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/LU>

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

// Returns marked repeated (the tracker's "seen before") are the same share of the log-likelihood at
// any pose, and a scan whose every return was seen before moves neither pose nor weight by its fit:
// two components, one at the truth and one 0.6 m off in the other office, keep their prior weights
// within what Laplace's terms move, where the whole scan rules the wrong one out.
TEST_F(LaserAssociation, ReturnsSeenBeforeLeaveTheWeightsToTheNewOnes) {
  std::mt19937_64 rng(8);
  const Pose2 truth{3.0, 5.5, 1.2};
  const LaserScan scan = noisyScan(model, truth, 0, 0.01, rng);
  const auto z = model.bind(scan);
  const int scene = events.sceneAt(0, Eigen::Vector2d(truth.x, truth.y));
  EXPECT_EQ(z->repeatedLogLikelihood(truth.vector(), scene), 0.0);
  z->setRepeated(std::vector<bool>(z->beams().points.size(), true));
  EXPECT_NEAR(z->repeatedLogLikelihood(truth.vector(), scene), z->logLikelihood(truth.vector(), scene), 1e-9);
  EXPECT_THROW(z->setRepeated(std::vector<bool>(1, true)), std::invalid_argument);

  Gmm prior;
  const Eigen::Matrix3d tight = Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.02 * 0.02).asDiagonal();
  prior.components = {makeComponent(0.5, truth.vector(), tight), makeComponent(0.5, Eigen::Vector3d(10.6, 5.5, 1.2), tight)};
  const auto fresh = model.bind(scan);
  const UpdateResult whole = update(prior, *fresh, events, se2, UpdateOptions());
  const UpdateResult seen = update(prior, *z, events, se2, UpdateOptions());
  ASSERT_TRUE(whole.informative && seen.informative);
  auto onTruth = [&](const Gmm& g) {
    double w = 0.0;
    for (const Component& c : g.components) w += std::hypot(c.mean[0] - truth.x, c.mean[1] - truth.y) < 0.3 ? c.weight : 0.0;
    return w;
  };
  EXPECT_GT(onTruth(whole.posterior), 0.99);
  EXPECT_LT(onTruth(seen.posterior), 0.9);
  EXPECT_GT(onTruth(seen.posterior), 0.1);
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

// Two corridors that are the same (two_corridors is symmetric: corridor 2 is corridor 1 moved 6 m):
// one noisy scan, scored at a pose in each within a millimetre of the truth's, must not tell them apart. A ray that
// grazes a corner flipped between passing and "through an obstacle" (6.4 nats) at such poses, and one
// scan moved 0.50 / 0.50 to 0.998 / 0.002 (found by active_loc's random walk).
TEST(LaserSymmetry, IdenticalPlacesScoreTheSameAtNearbyPoses) {
  const World w = loadWorld(sourcePath("config/worlds/two_corridors.yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(1.5, 24.5), y(7.2, 9.8), yaw(-M_PI, M_PI), hair(-1e-3, 1e-3);
  std::normal_distribution<double> noise(0.0, model.options().range_noise);
  int flips = 0;
  double worst = 0.0;
  const int trials = 3000;
  for (int t = 0; t < trials; ++t) {
    const Pose2 truth{x(rng), y(rng), yaw(rng)};
    if (!w.floors[0].map->isFree(Eigen::Vector2d(truth.x, truth.y))) continue;
    LaserScan scan = model.expectedScan(truth, 0);
    for (float& r : scan.ranges)
      if (std::isfinite(r)) r = static_cast<float>(r + noise(rng));
    const auto z = model.bind(scan);
    const Eigen::Vector3d here(truth.x + hair(rng), truth.y + hair(rng), truth.yaw);
    const Eigen::Vector3d there(truth.x + hair(rng), truth.y - 6.0 + hair(rng), truth.yaw);
    const double d = std::abs(z->logLikelihood(here, 1) - z->logLikelihood(there, 0));
    worst = std::max(worst, d);
    flips += d > 3.0;
  }
  std::printf("[symmetry] two_corridors: %d of %d scans score the two corridors > 3 nats apart (worst %.2f)\n", flips, trials,
              worst);
  EXPECT_EQ(flips, 0);
}

// Two components of weight 0.5 and covariance `cov`: at the truth in corridor 2 and at its copy 6 m
// below in corridor 1, each moved by its own `offset()` (x, y, yaw).
Gmm corridorCopies(const Pose2& truth, const Eigen::Matrix3d& cov, const std::function<Eigen::Vector3d()>& offset) {
  Gmm prior;
  for (const double dy : {0.0, -6.0})
    prior.components.push_back(makeComponent(0.5, Eigen::Vector3d(truth.x, truth.y + dy, truth.yaw) + offset(), cov));
  return prior;
}

// A component in each of two_corridors' corridors, corridor 2's first and its copy 6 m below, updated
// with z: how far [nats] the posterior weighs the corridors apart from their priors' densities at the
// truth (the likelihood being far narrower than the priors, those densities weigh the copies); 99
// when a copy is dropped.
double copiesOffTheirPriors(const Gmm& prior, const Pose2& truth, const ObservationLikelihood& z, const SceneEvents& events) {
  double log_prior_ratio = 0.0;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d x(truth.x, truth.y - 6.0 * k, truth.yaw);
    log_prior_ratio += (k == 0 ? 1.0 : -1.0) * logDensity(prior.components[k].gaussian(), x, StateSpace::se2());
  }
  const UpdateResult r = update(prior, z, events, StateSpace::se2(), UpdateOptions());
  EXPECT_TRUE(isValidBelief(r.posterior, 3));
  double upper = 0.0, lower = 0.0;
  for (const Component& c : r.posterior.components) (c.mean[1] > 5.5 ? upper : lower) += c.weight;
  return upper * lower > 0.0 ? std::abs(std::log(upper / lower) - log_prior_ratio) : 99.0;
}

// The same two corridors through a DA update: a component in each, on the same spot up to a
// centimetre (both copies move by the same odometry; their matches differ by millimetres), must keep
// the weights their priors give them. The free-space check is a step: a ray that runs along a wall
// meets it at one copy's match and not at the other's, one return's 6 nats (active_loc, two_corridors,
// myopic da, run 35: 0.30 / 0.46 became 0.82 / 0.002 on one scan). Before the graded check, 1 of
// these 1000 updates was 6.25 nats off (3 of 400 with copies 2 cm apart).
TEST(LaserSymmetry, IdenticalCorridorsKeepTheirWeightsThroughAnUpdate) {
  const World w = loadWorld(sourcePath("config/worlds/two_corridors.yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  const SceneEvents events(w);
  std::mt19937_64 rng(12);
  std::normal_distribution<double> offset(0.0, 0.01), turn(0.0, 0.005);
  const Eigen::Matrix3d cov = Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.02 * 0.02).asDiagonal();
  int apart = 0, trials = 0;
  double worst = 0.0;
  for (; trials < 1000; ++trials) {
    const Pose2 truth = freePoseIn(w, 1.5, 24.5, 7.2, 9.8, rng);  // in corridor 2
    const auto z = model.bind(noisyScan(model, truth, 0, model.options().range_noise, rng));
    const Gmm prior = corridorCopies(truth, cov, [&] { return Eigen::Vector3d(offset(rng), offset(rng), turn(rng)); });
    const double d = copiesOffTheirPriors(prior, truth, *z, events);
    worst = std::max(worst, d);
    apart += d > 2.0;
  }
  std::printf("[symmetry] two_corridors: %d of %d updates weigh the copies > 2 nats from the prior's ratio (worst %.2f)\n", apart,
              trials, worst);
  EXPECT_EQ(apart, 0);
}

// The same corridors with components a metre wide along them, as after a global localization and a
// few metres of odometry, the copies up to 20 cm apart along the corridor, facing along it: each
// copy's match sees the same scan from the same spot, so the update should weigh them as their priors
// do. Laplace's spread comes from the curvature of the matcher's robust cost at each copy's optimum,
// which on a scan that pins the corridor's axis only weakly moves with a few centimetres (0.105 m
// against 0.452 m along the axis at one place, 1.5 nats; active_loc two_corridors run 29 ended at
// 0.997 / 0.003). Of these 1000 updates, Laplace alone weighed 14 more than 1 nat off; with the
// degenerate matches' profile, 8 (docs/calibration.md: profiling every match looser than sigma_hit
// left 1, but made more of the Olin bag's updates confidently wrong).
TEST(LaserSymmetry, WideComponentsInIdenticalCorridorsKeepTheirWeights) {
  const World w = loadWorld(sourcePath("config/worlds/two_corridors.yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  const SceneEvents events(w);
  std::mt19937_64 rng(29);
  std::normal_distribution<double> along(0.0, 0.1), across(0.0, 0.02), turn(0.0, 0.01);
  const Eigen::Matrix3d cov = Eigen::Vector3d(1.0 * 1.0, 0.1 * 0.1, 0.03 * 0.03).asDiagonal();
  int apart = 0, trials = 0;
  double worst = 0.0;
  for (; trials < 1000; ++trials) {
    // Facing along the corridor, 4 sigmas from its ends.
    Pose2 truth = freePoseIn(w, 5.0, 21.0, 7.5, 9.5, rng);
    truth.yaw = (trials % 2 ? 0.0 : M_PI) + turn(rng);
    const auto z = model.bind(noisyScan(model, truth, 0, model.options().range_noise, rng));
    const Gmm prior = corridorCopies(truth, cov, [&] { return Eigen::Vector3d(along(rng), across(rng), turn(rng)); });
    const double d = copiesOffTheirPriors(prior, truth, *z, events);
    worst = std::max(worst, d);
    apart += d > 1.0;
  }
  std::printf(
      "[symmetry] two_corridors, wide along the axis: %d of %d updates weigh the copies > 1 nat from the priors' ratio "
      "(worst %.2f)\n",
      apart, trials, worst);
  EXPECT_LE(apart, trials / 100);
}

// The laser's solves leave each hypothesis's log-likelihood as a bound (its returns without the
// see-through ray casts, LocalPosterior::bound_only), and the update scores exactly only those that
// may keep weight. On the real Wean map with the real laser's tempered model: 24 wide components over
// the building and one at the truth. The update that scores only some of them ends as the update
// that scores all of them, and it scores fewer.
class ForwardingLikelihood : public ObservationLikelihood {
 public:
  ForwardingLikelihood(const ObservationLikelihood& inner, bool eager) : inner_(inner), eager_(eager) {}
  double logLikelihood(const Eigen::VectorXd& x, int scene) const override { return inner_.logLikelihood(x, scene); }
  LocalPosterior solve(const Gaussian& prior, int scene) const override { return finish(inner_.solve(prior, scene), scene); }
  std::vector<LocalPosterior> solveAll(const Gaussian& prior, int scene) const override {
    std::vector<LocalPosterior> out = inner_.solveAll(prior, scene);
    for (LocalPosterior& l : out) l = finish(l, scene);
    return out;
  }
  void refine(const Gaussian& prior, int scene, LocalPosterior* local) const override { inner_.refine(prior, scene, local); }
  double repeatedLogLikelihood(const Eigen::VectorXd& x, int scene) const override {
    return inner_.repeatedLogLikelihood(x, scene);
  }
  void score(int scene, LocalPosterior* local) const override {
    if (local->bound_only) ++scored;
    inner_.score(scene, local);
  }
  mutable int bounds = 0, scored = 0, looser = 0;  // bound-only solves, scored, bounds 0.1 nat above the score

 private:
  LocalPosterior finish(LocalPosterior l, int scene) const {
    if (!l.bound_only) return l;
    ++bounds;
    if (!eager_) return l;
    const double bound = l.log_likelihood;
    inner_.score(scene, &l);
    EXPECT_LE(l.log_likelihood, bound + 1e-9);
    if (l.log_likelihood < bound - 0.1) ++looser;
    return l;
  }
  const ObservationLikelihood& inner_;
  bool eager_;
};

TEST(LaserBoundedScores, TheUpdateScoresWhatMayKeepWeightAndEndsAsScoringEveryHypothesis) {
  SKIP_WITHOUT_SHARED_DATA();
  const World world = loadWorld(sourcePath("config/worlds/wean.yaml"));
  const LaserModel model(world, Pose2{0.1, 0.0, 0.0}, sickLayout(), LaserModelOptions());
  const SceneEvents events(world);
  const OccupancyMap& map = *world.floors[0].map;
  const double x0 = map.origin().x(), y0 = map.origin().y();
  const double x1 = x0 + map.width() * map.resolution(), y1 = y0 + map.height() * map.resolution();
  std::mt19937_64 rng(3);
  const Eigen::Matrix3d wide = Eigen::Vector3d(0.8 * 0.8, 0.8 * 0.8, 0.15 * 0.15).asDiagonal();
  int bounds = 0, scored = 0, looser = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const Pose2 truth = freePoseIn(world, x0, x1, y0, y1, rng);
    Gmm prior;
    prior.components.push_back(makeComponent(1.0, truth.vector() + Eigen::Vector3d(0.3, -0.2, 0.05), wide));
    for (int k = 0; k < 24; ++k)
      prior.components.push_back(makeComponent(1.0, freePoseIn(world, x0, x1, y0, y1, rng).vector(), wide));
    const LaserScan scan = noisyScan(model, truth, 0, 0.02, rng);
    const auto z_lazy = model.bind(scan), z_eager = model.bind(scan);
    const ForwardingLikelihood lazy(*z_lazy, false), eager(*z_eager, true);
    const UpdateResult some = update(prior, lazy, events, StateSpace::se2(), UpdateOptions());
    const UpdateResult all = update(prior, eager, events, StateSpace::se2(), UpdateOptions());
    ASSERT_TRUE(some.informative && all.informative) << some.message;
    ASSERT_EQ(some.posterior.size(), all.posterior.size()) << "trial " << trial;
    for (std::size_t k = 0; k < all.posterior.size(); ++k) {
      const Component &a = some.posterior.components[k], &b = all.posterior.components[k];
      EXPECT_NEAR(a.weight, b.weight, 1e-6 * b.weight) << "trial " << trial << ", component " << k;
      // A merge of components weighs them by their weights: the last bits may move.
      EXPECT_LT((a.mean - b.mean).norm(), 1e-9) << "trial " << trial << ", component " << k;
      EXPECT_LT((a.cov - b.cov).norm(), 1e-9) << "trial " << trial << ", component " << k;
    }
    EXPECT_EQ(some.log_best, all.log_best);
    EXPECT_NEAR(some.log_evidence, all.log_evidence, 1e-6);
    EXPECT_NEAR(some.pruned_mass, all.pruned_mass, 1e-6);
    EXPECT_EQ(some.hypotheses, all.hypotheses);
    bounds += lazy.bounds;
    scored += lazy.scored;
    looser += eager.looser;
  }
  std::printf("bound-only solves %d, scored %d; bounds looser than their score by 0.1 nat: %d\n", bounds, scored, looser);
  EXPECT_GT(looser, 0);               // the see-through check bites, so a wrong bound would show
  EXPECT_LT(scored, bounds * 3 / 4);  // many hypotheses never need their ray casts
}

}  // namespace
}  // namespace da_bsp
