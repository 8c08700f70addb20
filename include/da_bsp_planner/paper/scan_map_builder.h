// An occupancy map from scans at known laser poses (a log's corrected poses): every return's cell is
// hit, every cell its ray crosses is missed; a cell is occupied when hit at least `occupied_ratio` of
// the times it was seen, free when only missed, unknown (grey) when never seen. What a mapper such as
// gmapping saves, so that the tools and tests can localise in a real building's own map.
#pragma once

#include <vector>

#include "da_bsp_planner/core/common/laser_scan.h"
#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/world/occupancy_map.h"

namespace da_bsp {

struct ScanMapOptions {
  double resolution = 0.05;      // [m]
  double max_range = 20.0;       // [m] returns beyond this are not used
  double occupied_ratio = 0.25;  // hits / (hits + misses) from which a cell is occupied
  double margin = 2.0;           // [m] around the returns

  void validate() const;
};

struct PosedScan {
  Pose2 laser;  // the laser's pose in the map
  LaserScan scan;
};

// Throws std::invalid_argument for bad options or when no scan has a usable return.
OccupancyMap buildScanMap(const std::vector<PosedScan>& scans, const ScanMapOptions& options = ScanMapOptions());

}  // namespace da_bsp
