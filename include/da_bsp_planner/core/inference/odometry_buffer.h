// Odometry by stamp, for the pose at a scan's own stamp. A real laser and its odometry are stamped tens
// of milliseconds apart, and a scan queued behind a global search is seconds older than the newest
// odometry: paired with the newest message, each such scan is weighed at a pose the robot had not
// reached yet (or had left). As AMCL takes odom->base from tf at the scan's stamp, the tracker takes
// it from here, interpolated between the two messages around the stamp.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <utility>

#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {

class OdometryBuffer {
 public:
  // Keeps `span` seconds of odometry behind the newest message.
  explicit OdometryBuffer(double span = 10.0) : span_(span) {}
  // A pose at `stamp` [s]; a stamp not after the newest is ignored (the caller drops it as out of order).
  void add(double stamp, const Pose2& pose);
  void clear() { samples_.clear(); }
  bool empty() const { return samples_.empty(); }
  double newest() const { return samples_.empty() ? 0.0 : samples_.back().first; }
  const Pose2& newestPose() const { return samples_.back().second; }
  // The pose at `stamp`: interpolated between the messages around it (yaw along the shorter arc), the
  // newest one if `stamp` is at most `tolerance` [s] past it; otherwise nullopt and `why`.
  std::optional<Pose2> at(double stamp, double tolerance, std::string* why) const;

 private:
  double span_;
  std::deque<std::pair<double, Pose2>> samples_;  // increasing stamps
};

}  // namespace da_bsp
