// Each scan with the odometry of its own stamp. A scan newer than every odometry message waits for the
// next one (a real laser is stamped tens of milliseconds before the odometry of the same instant); a
// second scan arriving first sends the waiting one on with the newest odometry (within the tolerance).
// A scan with no odometry to pair says why, and how long the odometry has been silent past the
// timeout: the motion the belief may have missed (BeliefTracker::missedMotion).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "da_bsp_planner/core/common/laser_scan.h"
#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/inference/odometry_buffer.h"
#include "da_bsp_planner/core/laser/laser_model.h"

namespace da_bsp {

struct StampedScan {
  std::int64_t stamp_ns = 0;  // [ns] exact, so that what is published for it carries its stamp
  double stamp() const { return 1e-9 * static_cast<double>(stamp_ns); }  // [s]
  LaserScan scan;
  std::shared_ptr<const LaserModel> laser;  // the model of its frame, mount and layout
};

struct PairedScan {
  StampedScan scan;
  std::optional<Pose2> odom;  // odom->base at the scan's stamp; nullopt: not usable (why)
  std::string why;
  double gap = 0.0;       // [s] odometry silent past the timeout at this scan (0: within it)
  double last_gap = 0.0;  // [s] the gap the scan before reported
};

class ScanPairing {
 public:
  // `tolerance` [s]: how far past the newest odometry a scan still takes it; `timeout` [s]: how long
  // the odometry may be silent before a scan reports the gap.
  ScanPairing(double tolerance, double timeout) : tolerance_(tolerance), timeout_(timeout) {}

  // Odometry odom->base at `stamp` [s]. `jumped`: the odometry frame moved under the robot, so no scan
  // is weighed at a pose between the two sides. Returns the waiting scan once this message covers it.
  std::optional<PairedScan> addOdometry(double stamp, const Pose2& pose, bool jumped);
  // The scans ready now, in order: the waiting one (pushed on) and this one if its odometry has come.
  std::vector<PairedScan> addScan(StampedScan scan);

  bool hasOdometry() const { return !odometry_.empty(); }
  double gap() const { return gap_; }  // [s] the odometry gap reported last (0 once odometry came)
  void reset();                        // forgets the odometry, the waiting scan and the gap

 private:
  PairedScan pair(StampedScan scan);

  const double tolerance_, timeout_;
  OdometryBuffer odometry_;  // the last 10 s
  std::optional<StampedScan> pending_;
  double gap_ = 0.0;
};

}  // namespace da_bsp
