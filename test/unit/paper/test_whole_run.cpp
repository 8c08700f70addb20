// The whole-run evaluation's inputs (paper/whole_run.h): a reference track read from its CSV, with a
// clear error naming the file and line for a bad one; interpolated between rows, nothing outside.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "da_bsp_planner/core/world/scene_events.h"
#include "da_bsp_planner/paper/whole_run.h"

namespace da_bsp {
namespace {

std::string writeTemp(const std::string& text) {
  char name[] = "/tmp/da_bsp_reference_XXXXXX";
  const int fd = mkstemp(name);
  EXPECT_GE(fd, 0);
  std::ofstream(name) << text;
  return name;
}

std::string errorOf(const std::string& text) {
  const std::string path = writeTemp(text);
  try {
    readReferenceCsv(path);
  } catch (const std::runtime_error& e) {
    std::remove(path.c_str());
    return e.what();
  }
  std::remove(path.c_str());
  return "";
}

TEST(ReferenceTrack, ABadRowIsRefusedNamingFileAndLine) {
  EXPECT_NE(errorOf("t_s,x_m,y_m\n0.0,1,2\n0.5,x,2\n").find(":3: not a number: 'x'"), std::string::npos);
  EXPECT_NE(errorOf("t_s,x_m,y_m\n0.0,1,2\n0.5,1\n").find(":3: expected t_s, x_m, y_m"), std::string::npos);
  EXPECT_NE(errorOf("t_s,x_m,y_m\n0.5,1,2\n0.5,1,2\n").find(":3: times must increase"), std::string::npos);
  EXPECT_NE(errorOf("t_s,x_m,y_m\n0.0,nan,2\n").find(":2: a value is not finite"), std::string::npos);
  EXPECT_NE(errorOf("t_s,x_m,y_m\n").find("no rows"), std::string::npos);
  EXPECT_NE(errorOf("t_s,x_m,y_m,yaw_rad\n0.0,1,2\n").find(":2: expected t_s, x_m, y_m, yaw_rad"), std::string::npos);
  EXPECT_THROW(readReferenceCsv("/nonexistent/reference.csv"), std::runtime_error);
}

TEST(ReferenceTrack, InterpolatesBetweenRowsAndGivesNothingOutside) {
  const std::string path = writeTemp("t_s,x_m,y_m,yaw_rad\n10.0,0,0,3.0\n10.2,1,2,-3.0\n20.0,5,5,0\n");
  const ReferenceTrack t = readReferenceCsv(path, 100.0);
  std::remove(path.c_str());
  ASSERT_TRUE(t.has_yaw);
  const auto mid = t.at(110.1);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->x, 0.5, 1e-9);
  EXPECT_NEAR(mid->y, 1.0, 1e-9);
  EXPECT_NEAR(std::abs(mid->yaw), M_PI, 1e-6);  // through +-pi, not through 0
  EXPECT_FALSE(t.at(115.0));                    // between rows 9.8 s apart: no reference
  EXPECT_FALSE(t.at(50.0));
  EXPECT_FALSE(t.at(121.0));
  EXPECT_TRUE(t.at(120.3));  // within max_gap of the last row
}

TEST(CarmenBuilding, ALogTooShortToSplitIsRefused) {
  std::vector<CarmenScan> log(12);
  EXPECT_THROW(splitCarmenLog(log, "tiny"), std::invalid_argument);
  EXPECT_THROW(splitCarmenLog(log, "tiny", 1.0), std::invalid_argument);
}

// A run in the simulator in two_rooms, its world its map.
struct TwoRoomsRun {
  explicit TwoRoomsRun(int scans)
      : world(loadWorld(std::string(DA_BSP_SOURCE_DIR) + "/config/worlds/two_rooms.yaml")),
        run(simulateRun(world, options(scans))),
        model(world, run.base_to_laser, run.layout, LaserModelOptions()),
        events(world) {}
  static SimulatedRunOptions options(int scans) {
    SimulatedRunOptions o;
    o.scans = scans;
    o.mismatch.added_per_100m2 = o.mismatch.removed_per_100m2 = 0.0;
    return o;
  }
  World world;
  SimulatedRun run;
  LaserModel model;
  SceneEvents events;
};

// make bench's global localizations on real logs: every scan it says it timed is localised at each
// thread count, and the truth among the hypotheses is counted (in the simulator, whose world is its
// map, every search holds it; two_rooms' look-alike room too).
TEST(GlobalBench, LocalisesEachScanAtEveryThreadCountAndCountsTheTruth) {
  const TwoRoomsRun t(40);
  const GlobalBench b =
      benchGlobalLocalization(t.model, t.events, GlobalSearchOptions(), t.run.log, t.run.reference, Pose2{}, 5, {1, 2});
  ASSERT_EQ(b.seconds.size(), 2u);
  EXPECT_EQ(b.seconds[0].size(), 5u);
  EXPECT_EQ(b.seconds[1].size(), 5u);
  EXPECT_EQ(b.scans, 5u);
  EXPECT_EQ(b.truth_held, 5u);
  EXPECT_GT(b.lattice_seconds, 0.0);
  EXPECT_GT(b.returns, 5u * 50u);
}

// The truth pruned is counted once, where the belief first lets go of it, and the truth dropped in
// every message after: a run tracked right, scored against a reference that jumps 6 m away halfway
// (the belief, which follows the scans, no longer holds it), and the same run against its own reference.
TEST(WholeRun, CountsTheTruthPrunedOnceAndDroppedAfter) {
  const TwoRoomsRun t(60);
  const SimulatedRun& run = t.run;
  const Se2MotionModel motion{Se2MotionOptions()};
  ReferenceTrack moved = run.reference;
  moved.has_yaw = false;  // the map holds every place: each message is scored
  const std::size_t half = moved.pose.size() / 2;
  for (std::size_t k = half; k < moved.pose.size(); ++k) moved.pose[k].x += 6.0;
  WholeRunOptions o;
  o.global_every = 0.0;
  const WholeRunSummary right = runWholeLog(t.model, t.events, motion, simulatedTrackerOptions(), PoseReportOptions(), run.log,
                                            run.reference, run.base_to_laser, o)
                                    .summary;
  const WholeRun jumped = runWholeLog(t.model, t.events, motion, simulatedTrackerOptions(), PoseReportOptions(), run.log, moved,
                                      run.base_to_laser, o);
  EXPECT_EQ(right.truth_dropped, 0u);
  EXPECT_EQ(right.truth_pruned, 0u);
  EXPECT_EQ(jumped.summary.truth_pruned, 1u);
  std::size_t after = 0;
  for (const RunSample& r : jumped.samples) after += r.t >= moved.t[half];
  EXPECT_EQ(jumped.summary.truth_dropped, after);
}

}  // namespace
}  // namespace da_bsp
