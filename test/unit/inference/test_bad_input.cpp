// docs/bad_input.md: each bad input the node once aborted on or silently took, through the
// ROS-free checks and the core it reaches. (The node's side, on the wire: test/rostest/bad_input.test.)
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>

#include "da_bsp_planner/core/inference/belief_tracker.h"
#include "da_bsp_planner/core/inference/input_checks.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/planning/plan_request.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/world/map_io.h"
#include "laser_fixtures.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

const Eigen::Matrix3d kZero = Eigen::Matrix3d::Zero();
const Eigen::Matrix3d kSmall = Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal();

using Fixture = TwoRoomsModels;

// The models only (they are not changed by a test); each test that draws has its own generator, so
// that none depends on which ran before it.
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// 1, 7: a scan stamped near the end of ROS time, 68 years or 1e6 s ahead.
TEST(BadInput, StampsFarFromNowAreRefused) {
  const double now = 1.7e9;
  EXPECT_NE(checkStamp(4294967290.0, now, 10.0), "");
  EXPECT_NE(checkStamp(now + 4e9, now, 10.0), "");
  EXPECT_NE(checkStamp(now + 1e6, now, 10.0), "");
  EXPECT_NE(checkStamp(now - 11.0, now, 10.0), "");
  EXPECT_NE(checkStamp(0.0, now, 10.0), "");
  EXPECT_EQ(checkStamp(now - 0.2, now, 10.0), "");
  EXPECT_NE(checkStamp(now + 1e6, now, 10.0).find("max_stamp_offset"), std::string::npos);
}

// Round 2, 1-4 and 10: before a clock (now 0) only the stamp itself counts; out of order by more than a
// ros::Duration holds (4294800000 s after 1 s) is a reason, not an exception; a clock that leapt
// 60 years ahead or went back is a jump.
TEST(BadInput, StampsWithoutAClockOrFarOutOfOrderAndClockJumps) {
  EXPECT_EQ(checkStamp(1.0, 0.0, 10.0), "");
  EXPECT_EQ(checkStamp(4294800000.0, 0.0, 10.0, 1.0), "");
  EXPECT_NE(checkStamp(1.0, 0.0, 10.0, 4294800000.0).find("out of order"), std::string::npos);
  EXPECT_NE(checkStamp(4294967295.0, 0.0, 10.0).find("end of ROS time"), std::string::npos);
  EXPECT_EQ(clockJump(0.0, 100.0, kMaxTimeParameter), ClockJump::kNone);  // the first reading
  EXPECT_EQ(clockJump(100.0, 100.5, kMaxTimeParameter), ClockJump::kNone);
  EXPECT_EQ(clockJump(100.0, 99.5, kMaxTimeParameter), ClockJump::kNone);  // within 1 s: jitter
  EXPECT_EQ(clockJump(4294967295.0, 100.0, kMaxTimeParameter), ClockJump::kBack);
  EXPECT_EQ(clockJump(100.0, 100.0 + 1.9e9, kMaxTimeParameter), ClockJump::kForward);
}

// Round 2, 9: an initialpose at z 6.0 m (floor3's elevation) while initialpose_floor is 0 was taken on
// floor 0 and then `localized` there at weight 1.0. Its z names its floor; z 0 (RViz) keeps the
// configured one; a z between floors is refused.
TEST(BadInput, AnInitialPoseWhoseZNamesAFloorIsOnThatFloor) {
  const World w = loadWorld(sourcePath("config/worlds/four_floors.yaml"));
  std::string why;
  EXPECT_EQ(initialPoseFloor(w, 0, 6.0, &why), 2);
  EXPECT_EQ(initialPoseFloor(w, 2, 0.0, &why), 2);  // RViz's 2D Pose Estimate: the configured floor
  EXPECT_EQ(initialPoseFloor(w, 0, 0.0, &why), 0);
  EXPECT_EQ(initialPoseFloor(w, 1, 9.2, &why), 3);
  EXPECT_EQ(initialPoseFloor(w, 0, 4.5, &why), -1);
  EXPECT_NE(why.find("on no floor"), std::string::npos) << why;
  EXPECT_EQ(initialPoseFloor(w, 0, std::nan(""), &why), -1);
}

// 2, 15: odometry at 1e12 m, 1e160 m; its covariance NaN, 1.797e308, not PSD.
TEST(BadInput, OdometryBeyondAnyRobotOrWithABadCovarianceIsRefused) {
  EXPECT_NE(checkOdometry({1e12, 0.0, 0.0}, kZero), "");
  EXPECT_NE(checkOdometry({0.0, 1e160, 0.0}, kZero), "");
  EXPECT_NE(checkOdometry({1.797e308, 0.0, 0.0}, kZero), "");
  Eigen::Matrix3d nan = kSmall;
  nan(0, 0) = NAN;
  EXPECT_NE(checkOdometry({1.0, 2.0, 0.0}, nan), "");
  EXPECT_NE(checkOdometry({1.0, 2.0, 0.0}, Eigen::Matrix3d::Identity() * 1.797e308), "");
  Eigen::Matrix3d indefinite = kSmall;
  indefinite(0, 1) = indefinite(1, 0) = 1.0;
  EXPECT_NE(checkOdometry({1.0, 2.0, 0.0}, indefinite).find("positive"), std::string::npos);
  EXPECT_EQ(checkOdometry({1e5, -3.0, 0.5}, kSmall), "");
  EXPECT_EQ(checkOdometry({1.0, 2.0, 0.0}, kZero), "");  // many drivers send no covariance
}

// 5: a 1 km jump in one message.
TEST(BadInput, AnOdometryJumpNoRobotMakesIsAFault) {
  EXPECT_NE(checkOdometryStep({0, 0, 0}, {1000.0, 0, 0}, 0.02, 0.5, 3.0), "");
  EXPECT_NE(checkOdometryStep({0, 0, 0}, {0.0, 1e10, 0}, 0.02, 0.5, 3.0), "");
  EXPECT_EQ(checkOdometryStep({0, 0, 0}, {0.03, 0.0, 0}, 0.02, 0.5, 3.0), "");
  EXPECT_EQ(checkOdometryStep({0, 0, 0}, {2.0, 0.0, 0}, 1.0, 0.5, 3.0), "");  // 1 s of silence at 2 m/s
}

// 3, 9: initialpose with variance 1e308, zero, negative, NaN; outside the map; in a wall.
TEST(BadInput, InitialPosesOutsideTheMapInAWallOrWithABadCovarianceAreRefused) {
  std::mt19937_64 rng(5);
  const World& w = fixture().world;
  const Pose2 free = sampleFreePose(w, 0, rng, 0.5);
  EXPECT_EQ(checkInitialPose(w, 0, free, kSmall).error, "");
  EXPECT_TRUE(checkInitialPose(w, 0, free, kZero).no_covariance);
  EXPECT_NE(checkInitialPose(w, 0, free, Eigen::Matrix3d::Identity() * 1e308).error, "");
  EXPECT_NE(checkInitialPose(w, 0, free, -kSmall).error, "");
  Eigen::Matrix3d nan = kSmall;
  nan(2, 2) = NAN;
  EXPECT_NE(checkInitialPose(w, 0, free, nan).error, "");
  EXPECT_NE(checkInitialPose(w, 0, {1e4, 1e4, 0.0}, kSmall).error.find("outside the map"), std::string::npos);
  EXPECT_NE(checkInitialPose(w, 7, free, kSmall).error, "");
  // An occupied cell: the map's first occupied cell.
  const OccupancyMap& m = *w.floors[0].map;
  Eigen::Vector2d wall(NAN, NAN);
  for (int cy = 0; cy < m.height() && !wall.allFinite(); ++cy)
    for (int cx = 0; cx < m.width(); ++cx)
      if (m.at(cx, cy) == Cell::kOccupied) {
        wall = m.centerOf(cx, cy);
        break;
      }
  ASSERT_TRUE(wall.allFinite());
  EXPECT_NE(checkInitialPose(w, 0, {wall.x(), wall.y(), 0.0}, kSmall).error.find("occupied"), std::string::npos);
}

// Found by fuzz_initialpose (test/fuzz_corpus/initialpose/crash_tiny_covariance): a covariance of
// ~1e-86 that the check took and setBelief refused, which threw out of the node's callback.
TEST(BadInput, AnInitialPoseTheBeliefWouldRefuseIsRefusedByTheCheck) {
  const World& w = fixture().world;
  Eigen::Matrix3d cov;
  cov << 3.0342833339836718e-86, 3.0342833339878944e-86, 3.0342833339878944e-86, 5.841e-320, 2.9427267750822274e-46, 6.094e-320,
      1.0012832363282406e-307, 2.1542070309571577e-182, 3.1e-322;
  const Pose2 p{10.7, 2.5, 1.4563326548425474e-307};
  const InitialPoseCheck check = checkInitialPose(w, 0, p, cov);
  if (check.error.empty()) {  // then setBelief must take it
    BeliefTracker tracker(fixture().events, fixture().motion, BeliefTrackerOptions());
    Gmm g;
    g.components = {makeComponent(1.0, p.vector(), cov, 0)};
    EXPECT_NO_THROW(tracker.setBelief(g));
  }
  EXPECT_NE(check.error, "");
}

// 4, 10: 1000 copies of a primitive, samples 500; a goal at 1e300.
TEST(BadInput, PlanRequestsBeyondTheCapsOrOffTheMapAreRefused) {
  const Fixture& f = fixture();
  const PlanRequestLimits limits;
  std::vector<Primitive> out;
  PlanRequest many;
  many.primitives.assign(1000, "fwd_2");
  many.samples = 500;
  EXPECT_NE(checkPlanRequest(many, f.primitives, 50, f.world, limits, &out).find("too many primitives"), std::string::npos);
  PlanRequest heavy;
  heavy.primitives.assign(60, "fwd_2");
  heavy.samples = 500;
  EXPECT_NE(checkPlanRequest(heavy, f.primitives, 50, f.world, limits, &out).find("max_plan_updates"), std::string::npos);
  PlanRequest far;
  far.has_goal = true;
  far.goal = Eigen::Vector2d(1e300, 0.0);
  EXPECT_NE(checkPlanRequest(far, f.primitives, 50, f.world, limits, &out).find("outside the map"), std::string::npos);
  PlanRequest unknown;
  unknown.primitives = {"jump"};
  EXPECT_NE(checkPlanRequest(unknown, f.primitives, 50, f.world, limits, &out).find("unknown primitive"), std::string::npos);
  // A horizon multiplies the simulated updates: 5 primitives x 4 steps = 780 per sample.
  PlanRequest deep;
  deep.horizon = 4;
  deep.samples = 50;
  EXPECT_NE(checkPlanRequest(deep, f.primitives, 50, f.world, limits, &out).find("horizon 4"), std::string::npos);
  deep.horizon = 5;
  EXPECT_NE(checkPlanRequest(deep, f.primitives, 50, f.world, limits, &out).find("horizon must be"), std::string::npos);
  PlanRequest fine;
  EXPECT_EQ(checkPlanRequest(fine, f.primitives, 50, f.world, limits, &out), "");
  EXPECT_EQ(out.size(), f.primitives.size());
}

Gmm beliefAt(const Pose2& p) {
  Gmm g;
  g.components = {makeComponent(1.0, p.vector(), Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal(), 0)};
  return g;
}

// 4: every plan has a deadline.
TEST(BadInput, APlanPastItsTimeBudgetFailsWithTheReason) {
  std::mt19937_64 rng(5);
  const Fixture& f = fixture();
  PlannerOptions o;
  o.samples = 500;
  o.plan_timeout = 0.05;
  const Planner planner(f.motion, f.laser, f.events, StateSpace::se2(), o);
  const Gmm b = beliefAt(sampleFreePose(f.world, 0, rng, 0.8));
  const std::vector<Primitive> many(20, f.primitives[0]);
  const auto start = std::chrono::steady_clock::now();
  try {
    planner.plan(b, many);
    FAIL() << "no PlanTimeout";
  } catch (const PlanTimeout& e) {
    EXPECT_NE(std::string(e.what()).find("time budget"), std::string::npos);
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
}

// 10: a goal the request check would refuse still cannot give a "best" with a non-finite J.
TEST(BadInput, APlanWithANonFiniteExpectedCostFails) {
  std::mt19937_64 rng(5);
  const Fixture& f = fixture();
  PlannerOptions o;
  o.samples = 3;
  const Planner planner(f.motion, f.laser, f.events, StateSpace::se2(), o);
  const Gmm b = beliefAt(sampleFreePose(f.world, 0, rng, 0.8));
  EXPECT_THROW(planner.plan(b, f.primitives, Eigen::VectorXd(Eigen::Vector2d(1e300, 0.0))), std::runtime_error);
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string loadError(const std::function<void()>& load) {
  try {
    load();
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

// 10: a primitive step of 1e300; a floor at elevation .nan.
TEST(BadInput, FilesWithAbsurdStepsOrElevationsAreRefusedNamingTheField) {
  const std::string prims = writeFile("far.yaml", "primitives:\n  - {name: far, steps: [[1e300, 0.0, 0.0]]}\n");
  EXPECT_NE(loadError([&] { loadPrimitives(prims); }).find("primitives[0].steps"), std::string::npos);
  const std::string map = sourcePath("config/worlds/maps/two_rooms.yaml");
  const std::string world = writeFile("nan_world.yaml", "floors:\n  - {name: f, elevation: .nan, map: " + map + "}\n");
  EXPECT_NE(loadError([&] { loadWorld(world); }).find("floors[0].elevation"), std::string::npos);
}

// 12: scene_size 'abc' names the file and the field.
TEST(BadInput, AWorldFieldOfTheWrongTypeNamesFileAndField) {
  const std::string map = sourcePath("config/worlds/maps/two_rooms.yaml");
  const std::string world = writeFile("abc_world.yaml", "scene_size: abc\nfloors:\n  - {name: f, map: " + map + "}\n");
  const std::string why = loadError([&] { loadWorld(world); });
  EXPECT_NE(why.find("abc_world.yaml"), std::string::npos) << why;
  EXPECT_NE(why.find("scene_size"), std::string::npos) << why;
}

// 12: a PGM header claiming 30000 x 30000 (and 200000 x 200000) on a small file.
TEST(BadInput, APgmHeaderLargerThanItsFileIsRefusedBeforeAllocating) {
  for (const char* size : {"30000 30000", "200000 200000"}) {
    const std::string pgm = writeFile("huge.pgm", std::string("P5\n") + size + "\n255\n" + std::string(100000, '\xfe'));
    const std::string yaml = writeFile("huge.yaml", "image: " + pgm +
                                                        "\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                                        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    const auto start = std::chrono::steady_clock::now();
    const std::string why = loadError([&] { loadMapServerMap(yaml); });
    EXPECT_NE(why.find("truncated"), std::string::npos) << why;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
  }
}

// 13: a scan of 100000 beams is not a planar laser.
TEST(BadInput, AScanOfAbsurdlyManyBeamsIsRefused) {
  const LaserScan huge = makeScanLayout(100000, -M_PI / 2, M_PI / 2, 0.05, 8.0);
  EXPECT_NE(checkScan(huge).find("more than"), std::string::npos);
  EXPECT_EQ(checkScan(sickLayout()), "");
}

// 2: odometry that carries the belief 1e12 m away leaves it unchanged, finite, and says why.
TEST(BadInput, AnUpdateThatWouldLeaveANonFiniteBeliefIsRejectedAndTheBeliefKept) {
  std::mt19937_64 rng(5);
  const Fixture& f = fixture();
  BeliefTracker tracker(f.events, f.motion, BeliefTrackerOptions());
  const Pose2 x = sampleFreePose(f.world, 0, rng, 0.8);
  tracker.setBelief(beliefAt(x));
  const LaserScan scan = noisyScan(f.laser, x, 0, 0.01, rng);
  tracker.onScan(f.laser, scan, Pose2{0, 0, 0});
  // 1e200 m: the propagation throws; 2e6 m: the update runs, and leaves a belief off any map.
  for (const double x_odom : {1e200, 2e6}) {
    const Gmm before = tracker.belief();
    const double fast = tracker.smoothedExplained(), slow = tracker.usualExplained();
    const TrackStep s = tracker.onScan(f.laser, scan, Pose2{x_odom, 0.0, 0.0});
    EXPECT_TRUE(s.rejected) << s.message;
    EXPECT_FALSE(s.message.empty());
    ASSERT_EQ(tracker.belief().size(), before.size());
    EXPECT_TRUE(tracker.belief().components[0].mean.isApprox(before.components[0].mean));
    // The lost detection's averages are kept too: a rejected scan is not a scan that explained nothing.
    EXPECT_DOUBLE_EQ(tracker.smoothedExplained(), fast) << x_odom;
    EXPECT_DOUBLE_EQ(tracker.usualExplained(), slow) << x_odom;
    tracker.resetOdometry();
    tracker.onScan(f.laser, scan, Pose2{0, 0, 0});  // re-anchored where the robot is
  }
  EXPECT_TRUE(isValidBelief(tracker.belief(), 3));
}

// 5: a reported kidnap adds the scan's global hypotheses at the next scan, which hold the truth.
TEST(BadInput, AReportedKidnapBringsTheGlobalHypothesesIn) {
  std::mt19937_64 rng(5);
  const Fixture& f = fixture();
  BeliefTracker tracker(f.events, f.motion, BeliefTrackerOptions());
  const Pose2 believed = sampleFreePose(f.world, 0, rng, 0.8);
  Pose2 truth = sampleFreePose(f.world, 0, rng, 0.8);
  for (int k = 0; k < 20 && std::hypot(truth.x - believed.x, truth.y - believed.y) < 3.0; ++k)
    truth = sampleFreePose(f.world, 0, rng, 0.8);
  tracker.setBelief(beliefAt(believed));
  tracker.onScan(f.laser, noisyScan(f.laser, believed, 0, 0.01, rng), Pose2{});
  tracker.reportKidnap();
  const TrackStep s = tracker.onScan(f.laser, noisyScan(f.laser, truth, 0, 0.01, rng), Pose2{5.0, 0.0, 0.0});
  EXPECT_TRUE(s.recovered) << s.message;
  EXPECT_NE(s.message.find("kidnapped"), std::string::npos) << s.message;
  EXPECT_GT(weightHolding(tracker.belief(), truth.vector(), 0, StateSpace::se2(), 11.34), 0.0);
}

// 9: a wide initial pose is split by a global search inside its region, not one sliding Gaussian.
TEST(BadInput, AWideInitialPoseBecomesTheGlobalHypothesesInsideIt) {
  std::mt19937_64 rng(5);
  const Fixture& f = fixture();
  BeliefTracker tracker(f.events, f.motion, BeliefTrackerOptions());
  const Pose2 truth = sampleFreePose(f.world, 0, rng, 0.8);
  Component prior =
      makeComponent(1.0, Eigen::Vector3d(truth.x + 1.5, truth.y, truth.yaw), Eigen::Vector3d(9.0, 9.0, 0.01).asDiagonal(), 0);
  EXPECT_TRUE(tracker.setInitialPose(prior));  // 3 m of sigma: wider than one place
  EXPECT_FALSE(tracker.hasBelief());
  const TrackStep s = tracker.onScan(f.laser, noisyScan(f.laser, truth, 0, 0.01, rng), Pose2{});
  EXPECT_TRUE(s.global) << s.message;
  EXPECT_GT(weightHolding(tracker.belief(), truth.vector(), 0, StateSpace::se2(), 11.34), 0.5) << s.message;
  for (const Component& c : tracker.belief().components) EXPECT_LT(std::abs(wrapAngle(c.mean[2] - truth.yaw)), 0.4);
  EXPECT_TRUE(isValidBelief(tracker.belief(), 3));
}

}  // namespace
}  // namespace da_bsp
