#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "da_bsp_planner/core/inference/association.h"
#include "laser_fixtures.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

struct Errors {
  double translation, yaw;
};

Errors errorOf(const Gaussian& g, const Pose2& truth) {
  return {(g.mean.head<2>() - Eigen::Vector2d(truth.x, truth.y)).norm(), std::abs(wrapAngle(g.mean[2] - truth.yaw))};
}

// The beam model's table of log p(d) follows the formula within 1e-4 nats at any distance, for the
// default model, a narrow one and one without a random part (no table: the formula itself).
TEST(BeamModel, TableMatchesTheFormula) {
  for (const auto& [sigma, z_rand] : {std::make_pair(0.1, 0.05), std::make_pair(0.02, 0.001), std::make_pair(0.1, 0.0)}) {
    BeamModelOptions o;
    o.sigma_hit = sigma;
    o.z_rand = z_rand;
    o.z_max = 0.1 - z_rand;
    const BeamModel m(o);
    double worst = 0.0;
    for (double d = -0.5; d < 3.0; d += 0.000731) {
      const double exact = m.exactLogBeam(d);
      ASSERT_TRUE(std::isfinite(m.logBeam(d)) || !std::isfinite(exact)) << d;
      if (std::isfinite(exact)) worst = std::max(worst, std::abs(m.logBeam(d) - exact));
    }
    EXPECT_LT(worst, 1e-4) << "sigma_hit " << sigma << ", z_rand " << z_rand;
  }
}

// A model without a random part (z_rand 0, which the options allow) and the see-through check on:
// a return whose ray is clear adds its hit part alone, so the scan's log-likelihood is not NaN (its
// share of a random reading, 0 x -inf, was, for every clear ray). two_rooms, a noise-free scan at its
// truth and 2 cm off.
TEST(BeamModel, WithoutARandomPartTheSeeThroughCheckScoresClearRaysByTheirHits) {
  const World w = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  LaserModelOptions o = simulatedLaserOptions();
  o.beams.z_rand = 0.0;
  o.beams.z_max = 0.1;
  o.beams.sigma_hit = 0.3;  // so that a pose off by centimetres keeps every return finite
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), o);
  const Pose2 truth{3.0, 5.5, 1.2};
  const auto z = model.bind(model.expectedScan(truth, 0));
  const double at_truth = z->logLikelihood(truth.vector(), 0);
  const BeamModel& bm = model.beamModel();
  EXPECT_TRUE(std::isfinite(at_truth)) << at_truth;
  EXPECT_NEAR(at_truth, bm.logLikelihood(z->beams(), truth, *w.floors[0].field), 1e-9);
  EXPECT_FALSE(std::isnan(z->logLikelihood(Eigen::Vector3d(3.0, 5.52, 1.2), 0)));
  // With returns seen before (the tracker's evidence per newly seen part), the update still weighs
  // the hypothesis at the truth: without a random part nothing bounds what the repeated ones take away.
  std::vector<bool> repeated(z->beams().points.size());
  for (std::size_t k = 0; k < repeated.size(); k += 2) repeated[k] = true;
  z->setRepeated(repeated);
  const SceneEvents events(w);
  Gmm prior;
  prior.components = {makeComponent(1.0, truth.vector(), Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.02 * 0.02).asDiagonal())};
  const UpdateResult r = update(prior, *z, events, StateSpace::se2(), UpdateOptions());
  EXPECT_TRUE(r.informative) << r.message;
  EXPECT_EQ(r.posterior.size(), 1u);
}

// A map made at another time has rooms it never saw (the real Wean Hall map's grey): a return that
// ends there contradicts nothing the map holds and scores at least unmapped_hit_share of a hit, where
// one that ends in space the map saw free, as far from every obstacle, scores as a random reading. The
// per-scene search's score grid and the global search see it alike.
TEST(BeamModel, AReturnWhereTheMapNeverSawScoresAboveOneInSpaceItSawFree) {
  SKIP_WITHOUT_SHARED_DATA();
  const World world = loadWorld(sourcePath("config/worlds/wean.yaml"));
  const OccupancyMap& map = *world.floors[0].map;
  const DistanceField& field = *world.floors[0].field;
  int unknown = -1, free = -1;  // cells 1.5 m or more from every obstacle
  for (int k = 0; k < map.width() * map.height() && (unknown < 0 || free < 0); k += 7) {
    const int cx = k % map.width(), cy = k / map.width();
    if (field.atCell(cx, cy) < 1.5) continue;
    if (map.at(cx, cy) == Cell::kUnknown && unknown < 0) unknown = k;
    if (map.at(cx, cy) == Cell::kFree && free < 0) free = k;
  }
  ASSERT_GE(unknown, 0);
  ASSERT_GE(free, 0);
  const auto endpoint = [&](int k) { return map.centerOf(k % map.width(), k / map.width()); };
  const auto one = [](const Eigen::Vector2d& p) {
    BeamSet b;
    b.points = {p};
    b.total_beams = 1;
    return b;
  };
  const LaserModel model(world, Pose2{}, sickLayout(), LaserModelOptions());
  const BeamModel& bm = model.beamModel();
  ASSERT_GT(bm.options().unmapped_hit_share, 0.0);
  const double in_unknown = bm.logLikelihood(one(endpoint(unknown)), Pose2{}, field);
  const double in_free = bm.logLikelihood(one(endpoint(free)), Pose2{}, field);
  EXPECT_NEAR(in_free, bm.logRandom(), 1e-6);
  EXPECT_NEAR(in_unknown, bm.logUnmapped(), 1e-6);
  EXPECT_GT(in_unknown, in_free + 1.5);
  const LaserModel::ScoreGrid& grid = model.scoreGrid(0);
  EXPECT_NEAR(grid.values[static_cast<std::size_t>(unknown)], bm.logUnmapped(), 1e-5);
  EXPECT_NEAR(grid.values[static_cast<std::size_t>(free)], bm.logRandom(), 1e-5);
  EXPECT_GE(grid.outside, bm.logUnmapped() - 1e-5);  // off the map is unmapped too
  // At 0, AMCL's likelihood field: both by their distance to the nearest mapped obstacle.
  LaserModelOptions flat;
  flat.beams.unmapped_hit_share = 0.0;
  const BeamModel at_zero(flat.beams);
  EXPECT_DOUBLE_EQ(at_zero.logLikelihood(one(endpoint(unknown)), Pose2{}, field),
                   at_zero.logLikelihood(one(endpoint(free)), Pose2{}, field));
}

// sigma_hit matched to the simulated sensor (1-2 cm range noise) and the maps' 5 cm cells; its
// returns are independent (ray-cast on the exact map, independent noise), so no tempering: these tests
// check the matcher and its Laplace covariance under the model's own assumptions.
LaserModelOptions matchedOptions() {
  LaserModelOptions o;
  o.beams.sigma_hit = 0.06;
  o.beams.max_beams = 181;
  o.beams.effective_beams = 0.0;
  return o;
}

// Matches ray-cast scans with noise at `trials` random free poses, started off by (0.15 m, 0.15 m,
// 0.05 rad) sigma. Returns the fraction recovered within two cells (0.1 m) and 0.03 rad, and the
// median translation error.
std::pair<double, double> recovery(const World& w, int trials, std::uint64_t seed) {
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), matchedOptions());
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01;
  int ok = 0;
  std::vector<double> errors;
  for (int k = 0; k < trials; ++k) {
    const Pose2 truth = sampleFreePose(w, 0, rng);
    const auto lik = model.bind(noisyScan(model, truth, 0, 0.01, rng));
    const Pose2 start{truth.x + 0.15 * n01(rng), truth.y + 0.15 * n01(rng), truth.yaw + 0.05 * n01(rng)};
    const Gaussian prior{start.vector(), Eigen::Vector3d(0.3 * 0.3, 0.3 * 0.3, 0.1 * 0.1).asDiagonal()};
    const ScanMatch m = model.matcher().match(lik->beams(), *w.floors[0].field, prior, start);
    if (!m.posterior.mean.size()) {
      ADD_FAILURE() << "match " << k << ": " << toString(m.status) << ", " << lik->beams().points.size() << " returns";
      continue;
    }
    const Errors e = errorOf(m.posterior, truth);
    errors.push_back(e.translation);
    ok += e.translation < 0.1 && e.yaw < 0.03;
    if (getenv("DA_BSP_DEBUG") && !(e.translation < 0.1 && e.yaw < 0.03))
      std::printf("miss %d: %s err %.3f m %.3f rad, start off %.3f m, iters %d\n", k, toString(m.status), e.translation, e.yaw,
                  std::hypot(start.x - truth.x, start.y - truth.y), m.iterations);
  }
  std::sort(errors.begin(), errors.end());
  return {static_cast<double>(ok) / trials, errors.empty() ? 1e9 : errors[errors.size() / 2]};
}

TEST(ScanMatcher, RecoversKnownOffsetsOnTwoRooms) {
  const auto [rate, median] = recovery(loadWorld(sourcePath("config/worlds/two_rooms.yaml")), 100, 1);
  std::printf("[recovery] two_rooms: %.2f within 0.1 m / 0.03 rad, median error %.4f m\n", rate, median);
  recordFigure("recovery_two_rooms_rate", rate);
  recordFigure("recovery_two_rooms_median_m", median);
  EXPECT_GE(rate, 0.95);
  EXPECT_LT(median, 0.02);
}

TEST(ScanMatcher, RecoversKnownOffsetsOnWillow) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto [rate, median] = recovery(loadWorld(sourcePath("config/worlds/willow.yaml")), 100, 2);
  std::printf("[recovery] willow (0.1 m cells): %.2f within 0.1 m / 0.03 rad, median error %.4f m\n", rate, median);
  recordFigure("recovery_willow_rate", rate);
  recordFigure("recovery_willow_median_m", median);
  EXPECT_GE(rate, 0.90);
  EXPECT_LT(median, 0.04);
}

// Wilson-Hilferty approximation of the chi-square quantile with k degrees of freedom at standard
// normal quantile z.
double chi2Quantile(double k, double z) {
  return k * std::pow(1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k)), 3);
}

TEST(ScanMatcher, CovarianceIsConsistent) {
  // NEES over trials where the truth is drawn from the prior. Over the matches that converged to the
  // true basin (within 0.2 m; at least 95% must), the mean NEES lies within the two-sided 95%
  // chi-square bounds of 3 n degrees of freedom. The beam model's sigma_hit is matched to the
  // simulated sensor (2 cm range noise) and the map's 5 cm cells.
  const World w = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  LaserModelOptions o = matchedOptions();
  o.beams.sigma_hit = 0.06;
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), o);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01;
  const Eigen::Matrix3d prior_cov = Eigen::Vector3d(0.1 * 0.1, 0.1 * 0.1, 0.05 * 0.05).asDiagonal();
  const int N = 200;
  double nees_sum = 0.0;
  int used = 0;
  for (int k = 0; k < N; ++k) {
    const Pose2 centre = sampleFreePose(w, 0, rng, 0.6);
    const Pose2 truth{centre.x + 0.1 * n01(rng), centre.y + 0.1 * n01(rng), centre.yaw + 0.05 * n01(rng)};
    const auto lik = model.bind(noisyScan(model, truth, 0, 0.02, rng));
    const Gaussian prior{centre.vector(), prior_cov};
    const ScanMatch m = model.matcher().match(lik->beams(), *w.floors[0].field, prior, centre);
    ASSERT_TRUE(m.posterior.mean.size() == 3) << toString(m.status);
    const Eigen::Vector3d d(m.posterior.mean[0] - truth.x, m.posterior.mean[1] - truth.y,
                            wrapAngle(m.posterior.mean[2] - truth.yaw));
    const double nees = d.dot(m.posterior.cov.inverse() * d);
    if (getenv("DA_BSP_DEBUG"))
      std::printf("nees %6.2f err %.4f %.4f %.4f sd %.4f %.4f %.4f %s\n", nees, d[0], d[1], d[2],
                  std::sqrt(m.posterior.cov(0, 0)), std::sqrt(m.posterior.cov(1, 1)), std::sqrt(m.posterior.cov(2, 2)),
                  toString(m.status));
    if (d.head<2>().norm() > 0.2) continue;
    nees_sum += nees;
    ++used;
  }
  const double mean = nees_sum / used;
  recordFigure("nees_mean", mean);
  recordFigure("nees_true_basin", used);
  recordFigure("nees_trials", N);
  recordFigure("nees_bound_low", chi2Quantile(3.0 * used, -1.96) / used);
  recordFigure("nees_bound_high", chi2Quantile(3.0 * used, 1.96) / used);
  std::printf("[nees] %d of %d matches in the true basin, mean NEES %.3f, 95%% bounds [%.3f, %.3f]\n", used, N, mean,
              chi2Quantile(3.0 * used, -1.96) / used, chi2Quantile(3.0 * used, 1.96) / used);
  EXPECT_GE(used, N * 95 / 100);
  EXPECT_GT(mean, chi2Quantile(3.0 * used, -1.96) / used);
  EXPECT_LT(mean, chi2Quantile(3.0 * used, 1.96) / used);
}

TEST(ScanMatcher, ACorridorAlongItsAxisIsDegenerate) {
  // Two parallel walls 3 m apart, 60 m long: from the middle, nothing fixes the position along them.
  const int w = 1200, h = 80;
  std::vector<Cell> cells(w * h, Cell::kFree);
  for (int x = 0; x < w; ++x) cells[10 * w + x] = cells[70 * w + x] = Cell::kOccupied;
  World world;
  addFloor(world, "corridor", 0.0, OccupancyMap(w, h, 0.05, Eigen::Vector2d(0, 0), cells), 2.0);
  partitionScenes(world, 4.0);
  const LaserModel model(world, Pose2{}, sickLayout(), LaserModelOptions());
  const Pose2 truth{30.0, 2.0, 0.0};
  const auto lik = model.bind(model.expectedScan(truth, 0));
  const Gaussian prior{truth.vector(), Eigen::Vector3d(1.0, 1.0, 0.1).asDiagonal()};
  const ScanMatch m = model.matcher().match(lik->beams(), *world.floors[0].field, prior, truth);
  EXPECT_EQ(m.status, SolveStatus::kDegenerate);
  EXPECT_GT(m.posterior.cov(0, 0), 0.5);  // along the corridor: about the prior's
  EXPECT_LT(m.posterior.cov(1, 1), 0.01 * 60.0 / LaserModelOptions().beams.effective_beams);  // across it: pinned
                                                                                              // by the walls (tempered)
}

}  // namespace
}  // namespace da_bsp
