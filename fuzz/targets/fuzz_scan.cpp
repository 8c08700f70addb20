// A scan as the node receives it: metadata and ranges (the layout of scripts/dev/fuzz_seeds), through
// checkScan and the BeliefTracker's update (or its global localization), as onScan runs them.
#include "fuzz_common.h"

#include "da_bsp_planner/core/common/laser_scan.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace da_bsp;
  da_bsp_fuzz::Models& m = da_bsp_fuzz::models();
  da_bsp_fuzz::Reader in{data, size};
  const std::uint8_t mode = in.next<std::uint8_t>();
  LaserScan scan;
  scan.angle_min = in.next<double>();
  scan.angle_max = in.next<double>();
  scan.angle_increment = in.next<double>();
  scan.range_min = in.next<double>();
  scan.range_max = in.next<double>();
  while (in.left() >= sizeof(float)) scan.ranges.push_back(in.next<float>());
  if (!checkScan(scan).empty()) return 0;  // the node drops it with this reason
  // One tracker for every input (its global search grids are built once), reset per input. Its global
  // search has a tenth of the node budget: under the sanitizers a full one costs up to a minute (0.4-0.75 s
  // without), which fired the fuzzer's alarm; the search's paths are the same, only sooner cut.
  static BeliefTracker tracker(m.events, m.motion, [] {
    BeliefTrackerOptions o;
    o.global.max_search_nodes /= 10;
    return o;
  }());
  tracker.setBelief(da_bsp_fuzz::startBelief());
  if (mode == 1) tracker.requestGlobalLocalization();  // rarely: a search costs ~1 s under the sanitizers
  tracker.onScan(m.laser, scan, Pose2{0.0, 0.0, 0.0});
  da_bsp_fuzz::requireValid(tracker.belief());
  tracker.onScan(m.laser, scan, Pose2{0.3, 0.0, 0.1});
  da_bsp_fuzz::requireValid(tracker.belief());
  return 0;
}
