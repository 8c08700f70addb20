// The BeliefTracker without ROS: it tracks a driven robot, notices a kidnapping (lost), and recovers
// by letting the scan's global hypotheses join the mixture.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>

#include "da_bsp_planner/core/inference/belief_tracker.h"
#include "da_bsp_planner/paper/active_localization.h"
#include "da_bsp_planner/paper/calibration.h"
#include "da_bsp_planner/paper/calibration_trials.h"
#include "laser_fixtures.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

// A robot that drives forward 0.25 m a scan and turns away from walls; exact odometry (its own frame).
struct Drive {
  const World& world;
  int floor;
  Pose2 truth, odom;
  std::mt19937_64 rng{3};

  bool clear(const Pose2& p) const {
    const Eigen::Vector2d q(p.x, p.y);
    return world.floors[floor].map->isFree(q) && world.floors[floor].field->at(q) > 0.4;
  }
  void step() {
    std::uniform_real_distribution<double> turn(-1.5, 1.5);
    Pose2 inc{0.25, 0.0, 0.0};
    for (int tries = 0; tries < 50 && !clear(compose(truth, inc)); ++tries) inc = {0.0, 0.0, turn(rng)};
    truth = compose(truth, inc);
    odom = compose(odom, inc);
  }
};

Gmm tightAt(const Pose2& p, int floor) {
  Gmm g;
  g.components = {makeComponent(1.0, p.vector(), Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal(), floor)};
  return g;
}

struct Fixture {
  World world;
  LaserModel model;
  SceneEvents events;
  Se2MotionModel motion{Se2MotionOptions()};
  std::mt19937_64 rng{11};
  explicit Fixture(const std::string& w)
      : world(loadWorld(sourcePath("config/worlds/" + w + ".yaml"))),
        model(world, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions()),
        events(world) {}
  LaserScan scan(const Pose2& x, int floor) { return noisyScan(model, x, floor, 0.01, rng); }
};

TEST(BeliefTracker, TracksADrivenRobotWithoutRaisingLost) {
  SKIP_WITHOUT_SHARED_DATA();
  Fixture f("willow");
  BeliefTracker tracker(f.events, f.motion, BeliefTrackerOptions());
  Drive d{f.world, 0, sampleFreePose(f.world, 0, f.rng, 0.8), Pose2{}};
  tracker.setBelief(tightAt(d.truth, 0));
  int updates = 0, recoveries = 0;
  for (int k = 0; k < 60; ++k) {
    d.step();
    const TrackStep s = tracker.onScan(f.model, f.scan(d.truth, 0), d.odom);
    updates += s.updated;
    recoveries += s.recovered;
    ASSERT_TRUE(isValidBelief(tracker.belief(), 3));
    EXPECT_FALSE(tracker.lost()) << "scan " << k << ": explained " << tracker.smoothedExplained();
  }
  EXPECT_GT(updates, 40);
  EXPECT_EQ(recoveries, 0);
  EXPECT_TRUE(holdsTruth(heaviest(tracker.belief()), d.truth, 0, {0.3, 0.1, 0.9, 0.0}));
}

TEST(BeliefTracker, KidnappedToADistinctPlaceRecoversWithinTwentyScans) {
  SKIP_WITHOUT_SHARED_DATA();
  // Ten kidnappings in willow, each at least 10 m away: the heaviest mode is back within 0.5 m of the
  // truth within 20 scans (0.25 m each) every time.
  Fixture f("willow");
  int worst = 0, total = 0;
  for (int k = 0; k < 10; ++k) {
    const KidnapOutcome o = kidnapRecovery(f.model, f.events, 0, 10.0, 10, 40, 100 + k);
    EXPECT_GT(o.lost_scans, 0) << "kidnapping " << k << ": never lost";
    EXPECT_GT(o.recoveries, 0) << "kidnapping " << k;
    EXPECT_EQ(o.mount_suspect_scans, 0) << "kidnapping " << k << ": a kidnapped robot's laser is fine";
    ASSERT_GT(o.scans_to_recover, 0) << "kidnapping " << k << ": not recovered within 40 scans";
    worst = std::max(worst, o.scans_to_recover);
    total += o.scans_to_recover;
  }
  std::printf("[kidnap] willow, 10 kidnappings >= 10 m: recovered after %.1f scans on average, %d at worst\n", total / 10.0,
              worst);
  EXPECT_LE(worst, 20);
}

// An upside-down laser whose ranges nobody reversed: every scan is the mirror
// image of what the mount declares. The tracker goes lost; recoveries find no place that holds the
// mirrored scans (willow's mirror-image rooms hold some for a while); after mount_alarm_recoveries of
// them within mount_alarm_window updates, the scan read the other way round explains the map clearly
// better, so it says the laser is likely upside down and searches less and less often, instead of
// every recovery_cooldown updates.
TEST(BeliefTracker, ScansThatFitNoPlaceForTheirMountRaiseTheMountAlarmAndRecoveriesBackOff) {
  SKIP_WITHOUT_SHARED_DATA();
  Fixture f("willow");
  struct Run {
    int first_alarm = -1, recoveries = 0, recoveries_after_scan_40 = 0;
    bool suspect_at_end = false;
    std::string said;
  };
  auto run = [&](int alarm_recoveries) {
    BeliefTrackerOptions o;
    o.mount_alarm_recoveries = alarm_recoveries;
    BeliefTracker tracker(f.events, f.motion, o);
    std::mt19937_64 rng{11};
    Drive d{f.world, 0, sampleFreePose(f.world, 0, rng, 0.8), Pose2{}};
    tracker.setBelief(tightAt(d.truth, 0));
    Run r;
    for (int k = 0; k < 150; ++k) {
      d.step();
      LaserScan mirrored = noisyScan(f.model, d.truth, 0, 0.01, rng);
      std::reverse(mirrored.ranges.begin(), mirrored.ranges.end());
      const TrackStep s = tracker.onScan(f.model, mirrored, d.odom);
      EXPECT_TRUE(isValidBelief(tracker.belief(), 3));
      r.recoveries += s.recovered;
      r.recoveries_after_scan_40 += s.recovered && k >= 40;
      if (s.mount_suspect && r.first_alarm < 0) {
        r.first_alarm = k;
        r.said = s.message;
      }
    }
    r.suspect_at_end = tracker.mountSuspect();
    return r;
  };
  const Run alarmed = run(BeliefTrackerOptions().mount_alarm_recoveries), unalarmed = run(0);
  std::printf("[mount] mirrored scans: alarm after scan %d; recoveries %d (%d after scan 40), without the alarm %d (%d)\n",
              alarmed.first_alarm, alarmed.recoveries, alarmed.recoveries_after_scan_40, unalarmed.recoveries,
              unalarmed.recoveries_after_scan_40);
  ASSERT_GE(alarmed.first_alarm, 0) << "never suspected the mount in 150 scans (" << alarmed.recoveries << " recoveries)";
  EXPECT_LE(alarmed.first_alarm, 40);
  EXPECT_NE(alarmed.said.find("the laser is likely upside down or its tf wrong"), std::string::npos) << alarmed.said;
  EXPECT_TRUE(alarmed.suspect_at_end);
  EXPECT_EQ(unalarmed.first_alarm, -1);
  EXPECT_LE(2 * alarmed.recoveries_after_scan_40, unalarmed.recoveries_after_scan_40);
}

// A tf that puts the laser 0.6 m ahead of where it is: each scan fits its place, and the tracker
// follows it while the robot drives straight, its base pose off by the error; after a turn the declared
// mount puts the laser half a metre or more from where it went, the tracker is lost and recovers, turn
// after turn. The scans after those turns fit one other mount: the true one, which the alarm names.
// With the tf right, the same drive raises nothing.
TEST(BeliefTracker, ALaserTfOffByHalfAMetreRaisesTheMountAlarmNamingTheMountTheScansFit) {
  SKIP_WITHOUT_SHARED_DATA();
  Fixture f("willow");  // scans from a laser at (0.1, 0) in the base frame
  struct Run {
    int first_alarm = -1, recoveries = 0;
    std::string said;
  };
  auto run = [&](const Pose2& declared) {
    const LaserModel told(f.world, declared, sickLayout(), simulatedLaserOptions());
    BeliefTracker tracker(f.events, f.motion, BeliefTrackerOptions());
    std::mt19937_64 rng{5};
    Drive d{f.world, 0, sampleFreePose(f.world, 0, rng, 0.8), Pose2{}};
    // Localised where the told mount puts the laser's place: the base 0.6 m behind the truth.
    tracker.setBelief(tightAt(compose(compose(d.truth, f.model.baseToLaser()), inverse(declared)), 0));
    Run r;
    for (int k = 0; k < 200 && r.first_alarm < 0; ++k) {
      d.step();
      const TrackStep s = tracker.onScan(told, noisyScan(f.model, d.truth, 0, 0.01, rng), d.odom);
      EXPECT_TRUE(isValidBelief(tracker.belief(), 3));
      r.recoveries += s.recovered;
      if (s.mount_suspect) {
        r.first_alarm = k;
        r.said = s.message;
      }
    }
    return r;
  };
  const Run wrong = run(Pose2{0.7, 0.0, 0.0}), right = run(f.model.baseToLaser());
  std::printf("[mount] tf 0.6 m ahead: alarm after scan %d, %d recoveries; tf right: %d recoveries, alarm %d\n",
              wrong.first_alarm, wrong.recoveries, right.recoveries, right.first_alarm);
  ASSERT_GE(wrong.first_alarm, 0) << "never suspected the mount in 200 scans (" << wrong.recoveries << " recoveries)";
  // The mount the scans fit, within 0.15 m of the true (0.1, 0) (the tracked poses the turns start
  // from are off by the matcher's error with the wrong mount); and the one the tf declared.
  std::smatch fit;
  ASSERT_TRUE(std::regex_search(wrong.said, fit, std::regex(R"(fit a laser at \((-?[0-9.]+), (-?[0-9.]+)\) m)"))) << wrong.said;
  EXPECT_LT(std::hypot(std::stod(fit[1]) - 0.1, std::stod(fit[2])), 0.15) << wrong.said;
  EXPECT_NE(wrong.said.find("not the tf's (0.70, 0.00)"), std::string::npos) << wrong.said;
  EXPECT_EQ(right.first_alarm, -1) << right.said;
}

TEST(BeliefTracker, KidnappedToTheLookAlikeFloorIsNotConfidentlyWrongOnceTheFloorsDiffer) {
  // Localised on floor2 in the corridor, the robot is carried to the same spot on floor3. The floors
  // differ by their shelves (x > 12 m); driving towards them, the belief must not stay above 0.9 on
  // floor2 once the robot is at the shelves (x >= 11.5 m: they fill half its scan).
  Fixture f("four_floors");
  BeliefTracker tracker(f.events, f.motion, BeliefTrackerOptions());
  Pose2 truth{3.0, 0.0, 0.0}, odom{};
  tracker.setBelief(tightAt(truth, 1));
  tracker.onScan(f.model, f.scan(truth, 1), odom);
  double worst_after = 0.0, switched_at = -1.0;
  for (int k = 0; k < 40; ++k) {
    truth.x += 0.25;
    odom.x += 0.25;
    tracker.onScan(f.model, f.scan(truth, 2), odom);  // the truth is on floor3 now
    ASSERT_TRUE(isValidBelief(tracker.belief(), 3));
    double on_floor2 = 0.0;
    for (const Component& c : tracker.belief().components) on_floor2 += c.floor == 1 ? c.weight : 0.0;
    if (truth.x >= 11.5) worst_after = std::max(worst_after, on_floor2);
    if (switched_at < 0.0 && on_floor2 < 0.5) switched_at = truth.x;
  }
  std::printf(
      "[kidnap] four_floors, floor2 -> floor3: most weight off floor2 from x = %.2f m; largest on floor2 from "
      "x = 11.5 m: %.3f\n",
      switched_at, worst_after);
  EXPECT_LE(worst_after, 0.9);
}

TEST(BeliefTracker, ARequestedUpdateRunsOnTheNextScanWithoutMotionOnce) {
  Fixture f("two_rooms");
  BeliefTracker tracker(f.events, f.motion, BeliefTrackerOptions());
  const Pose2 truth{3.0, 5.5, 1.2};
  tracker.setBelief(tightAt(truth, 0));
  tracker.onScan(f.model, f.scan(truth, 0), Pose2{});                        // anchors the odometry
  EXPECT_FALSE(tracker.onScan(f.model, f.scan(truth, 0), Pose2{}).updated);  // standing still: gated
  tracker.requestUpdate();
  EXPECT_TRUE(tracker.onScan(f.model, f.scan(truth, 0), Pose2{}).updated);
  EXPECT_FALSE(tracker.onScan(f.model, f.scan(truth, 0), Pose2{}).updated);  // once
}

// After a clock jump the tracker starts again: from the start belief when there is one (the belief
// it had since is gone, the odometry chain forgotten), else from a global localization at the next scan.
TEST(BeliefTracker, ARestartReturnsToTheStartBeliefOrToAGlobalLocalization) {
  Fixture f("two_rooms");
  BeliefTracker tracker(f.events, f.motion, BeliefTrackerOptions());
  const Pose2 start{3.0, 5.5, 1.2}, later{6.0, 5.5, 0.0};
  tracker.setBelief(tightAt(later, 0));
  tracker.onScan(f.model, f.scan(later, 0), Pose2{});
  EXPECT_TRUE(tracker.restart(tightAt(start, 0)));
  ASSERT_TRUE(tracker.hasBelief());
  EXPECT_NEAR(heaviest(tracker.belief()).mean[0], start.x, 1e-9);
  EXPECT_FALSE(tracker.odomAtUpdate());
  EXPECT_FALSE(tracker.restart(Gmm()));
  EXPECT_FALSE(tracker.hasBelief());
  EXPECT_TRUE(tracker.globalPending());
}

// Evidence per newly seen part of the scene (belief_tracker.h): the same scan again from the same
// odometry pose sees nothing new, so none of its returns counts in the weights; a new belief forgets.
TEST(BeliefTracker, AScanSeenAgainCountsOnlyItsNewReturns) {
  Fixture f("two_rooms");
  BeliefTracker tracker(f.events, f.motion, BeliefTrackerOptions());
  const Pose2 truth{3.0, 5.5, 1.2};
  tracker.setBelief(tightAt(truth, 0));
  const LaserScan scan = f.scan(truth, 0);
  const TrackStep first = tracker.onScan(f.model, scan, Pose2{});
  ASSERT_TRUE(first.updated);
  EXPECT_EQ(first.repeated_share, 0.0);
  tracker.requestUpdate();
  const TrackStep again = tracker.onScan(f.model, scan, Pose2{});
  ASSERT_TRUE(again.updated);
  EXPECT_EQ(again.repeated_share, 1.0);
  // Turned half a turn in place, it sees the other side of the room: mostly new.
  const Pose2 turned{0.0, 0.0, M_PI};
  const TrackStep other = tracker.onScan(f.model, f.scan(compose(truth, turned), 0), turned);
  ASSERT_TRUE(other.updated);
  EXPECT_LT(other.repeated_share, 0.5);
  tracker.setBelief(tightAt(truth, 0));
  EXPECT_EQ(tracker.onScan(f.model, scan, Pose2{}).repeated_share, 0.0);
}

TEST(BeliefTracker, ARequestedGlobalLocalizationReplacesTheBelief) {
  Fixture f("two_rooms");
  BeliefTracker tracker(f.events, f.motion, BeliefTrackerOptions());
  EXPECT_FALSE(tracker.hasBelief());
  tracker.requestGlobalLocalization();
  const TrackStep s = tracker.onScan(f.model, f.scan(Pose2{3.0, 5.5, 1.2}, 0), Pose2{});
  EXPECT_TRUE(s.global);
  ASSERT_TRUE(isValidBelief(tracker.belief(), 3));
  EXPECT_GE(tracker.belief().size(), 2u);  // both offices
  EXPECT_THROW(tracker.setBelief(Gmm()), std::invalid_argument);
}

// Confirmation (belief_tracker.h): a belief a global search found is searched again once, at the first
// scan on which one of its places passes confirm_weight, and a place the search finds again keeps its
// weight. With confirm_weight 0 (the simulator's), never. The ambiguity floor is off: it holds the
// corridor's west end (which the robot standing still never tells apart) at 0.15 of this place.
TEST(BeliefTracker, ASearchedBeliefIsSearchedAgainOnceWhenAPlacePassesConfirmWeight) {
  Fixture f("two_rooms");
  const Pose2 truth{12.5, 1.8, 0.0};  // the corridor's east end, facing its wall
  double near_truth[2] = {0.0, 0.0};
  for (const int confirm : {1, 0}) {
    BeliefTrackerOptions o;
    o.confirm_weight = confirm ? 0.8 : 0.0;
    o.look_alike_window = 0;
    BeliefTracker tracker(f.events, f.motion, o);
    tracker.requestGlobalLocalization();
    ASSERT_TRUE(tracker.onScan(f.model, f.scan(truth, 0), Pose2{}).global);
    int confirmations = 0;
    for (int k = 0; k < 4; ++k) {
      tracker.requestUpdate();
      const TrackStep s = tracker.onScan(f.model, f.scan(truth, 0), Pose2{});
      ASSERT_TRUE(s.updated);
      confirmations += s.confirmed;
    }
    EXPECT_EQ(confirmations, confirm) << "confirm_weight " << o.confirm_weight;
    for (const Component& c : tracker.belief().components)
      if (std::hypot(c.mean[0] - truth.x, c.mean[1] - truth.y) < 1.0) near_truth[confirm] += c.weight;
  }
  std::printf("[confirm] two_rooms east end: %.3f near the truth confirmed, %.3f not\n", near_truth[1], near_truth[0]);
  EXPECT_GT(near_truth[0], 0.5);
  EXPECT_GT(near_truth[1], near_truth[0] - 0.05);
}

// Look-alikes held over time (belief_tracker.h): two identical offices, the robot turning on the spot
// in office A with a belief that holds office B at 5e-4 (below prune_relative: the first update drops
// it). B explains the recent scans as well as A, so it comes back at look_alike_floor of A's weight and
// the belief is never `localized` at A; a place that does not explain them (office B turned by 1 rad)
// is dropped for good. With the floor off (window 0, the simulator's), B is pruned and A holds 1.0.
TEST(BeliefTracker, ALookAlikeThatExplainsTheRecentScansAsWellIsHeldAtTheFloor) {
  Fixture f("two_rooms");
  const Pose2 a{3.0, 5.5, 1.2}, b{10.0, 5.5, 1.2}, turned{10.0, 5.5, 2.2};
  const Eigen::Matrix3d tight = Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal();
  for (const int window : {10, 0}) {
    for (const Pose2& other : {b, turned}) {
      BeliefTrackerOptions o;
      o.look_alike_window = window;
      BeliefTracker tracker(f.events, f.motion, o);
      Gmm g;
      g.components = {makeComponent(1.0 - 5e-4, a.vector(), tight, 0), makeComponent(5e-4, other.vector(), tight, 0)};
      tracker.setBelief(g);
      Pose2 truth = a, odom;
      int held = 0;
      for (int k = 0; k < 12; ++k) {
        const TrackStep s = tracker.onScan(f.model, f.scan(truth, 0), odom);
        ASSERT_TRUE(s.updated);
        held += s.held_look_alikes;
        const Pose2 turn{0.0, 0.0, k % 4 < 2 ? 0.25 : -0.25};  // within +-0.5 rad of facing north
        if (k < 11) {
          truth = compose(truth, turn);
          odom = compose(odom, turn);
        }
      }
      double at_a = 0.0, at_other = 0.0;
      for (const Component& c : tracker.belief().components) {
        const double da = std::hypot(c.mean[0] - truth.x, c.mean[1] - truth.y);
        const double db = std::hypot(c.mean[0] - truth.x - 7.0, c.mean[1] - truth.y);
        if (da < 1.0) at_a += c.weight;
        if (db < 1.0 && std::abs(wrapAngle(c.mean[2] - truth.yaw - (other.yaw - a.yaw))) < 0.3) at_other += c.weight;
      }
      std::printf("[look-alike] window %d, other turned %.1f rad: A %.3f, other %.3f, held %d times\n", window, other.yaw - a.yaw,
                  at_a, at_other, held);
      if (window > 0 && other.yaw == b.yaw) {
        EXPECT_GT(held, 0);
        EXPECT_GE(at_other, 0.9 * o.look_alike_floor * at_a) << "the look-alike is held at the floor";
        EXPECT_LT(at_a, 0.9) << "never localized at A while B explains the scans as well";
      } else {
        EXPECT_LT(at_other, 1e-3) << "dropped: " << (window > 0 ? "it explains the scans worse" : "no floor");
        EXPECT_GT(at_a, 0.99);
      }
    }
  }
}

// Willow with a 3 m laser: the first scan fits 200 places within the evidence ratio, the search keeps
// 32 and the truth is not among them. The robot turns on the spot (active_loc's random walk, run 10 of
// `active_loc --world willow --range 3 --starts 12`): the held look-alikes fail one by one, and before
// this the last of them was left at weight 1.0, 33 m from the truth. Now the weight the search dropped
// stays unrepresented, no wrong mode is reported above 0.9, and the search the unrepresented weight
// triggers finds the truth.
TEST(BeliefTracker, PlacesTheGlobalSearchLeftOutAreNotRuledOut) {
  SKIP_WITHOUT_SHARED_DATA();
  const World w = loadWorld(sourcePath("config/worlds/willow.yaml"));
  LaserModelOptions lo = simulatedLaserOptions();
  lo.beams.laser_range_max = 3.0;
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 3.0), lo);
  const SceneEvents events(w);
  ActiveLocOptions o;
  o.max_steps = 4;
  const Primitive turn{"turn_right", {Eigen::Vector3d(0.0, 0.0, -M_PI / 2)}};
  const ActiveRun run =
      activeLocalizationRun(model, events, {turn}, ActivePolicy::kRandom, Pose2{40.189, 30.091, 1.387}, 0, o, 7919 + 10);
  std::printf("[unrepresented] willow, 3 m laser: %zu hypotheses, dropped %.3f; %s after %d turns\n", run.hypotheses,
              run.global_dropped_mass,
              run.success           ? "localised right"
              : run.confident_wrong ? "CONFIDENTLY WRONG"
                                    : "not localised",
              run.steps);
  // The premise: the cap drops much of the mass (0.29 here; with max_unrepresented 1, no search
  // again, the run ends not localised after 4 turns).
  EXPECT_GT(run.global_dropped_mass, 0.25);
  EXPECT_FALSE(run.confident_wrong);
  EXPECT_TRUE(run.success);
}

}  // namespace
}  // namespace da_bsp
