#include "da_bsp_planner/core/inference/odometry_buffer.h"

#include <algorithm>
#include <cstdio>

namespace da_bsp {

void OdometryBuffer::add(double stamp, const Pose2& pose) {
  if (!samples_.empty() && !(stamp > samples_.back().first)) return;
  samples_.emplace_back(stamp, pose);
  while (samples_.size() > 2 && samples_.front().first < stamp - span_) samples_.pop_front();
}

std::optional<Pose2> OdometryBuffer::at(double stamp, double tolerance, std::string* why) const {
  char text[160];
  if (samples_.empty()) {
    if (why) *why = "no odometry yet";
    return std::nullopt;
  }
  const double newest = samples_.back().first;
  if (stamp >= newest) {
    if (stamp - newest <= tolerance) return samples_.back().second;
    std::snprintf(text, sizeof text,
                  "no odometry at the scan's stamp (the newest is %.3f s older, more than odom_tolerance %.3g s)", stamp - newest,
                  tolerance);
    if (why) *why = text;
    return std::nullopt;
  }
  if (stamp < samples_.front().first) {
    std::snprintf(text, sizeof text, "the scan is %.3f s older than the odometry kept (%.3g s)", samples_.front().first - stamp,
                  span_);
    if (why) *why = text;
    return std::nullopt;
  }
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), stamp,
                                      [](double t, const std::pair<double, Pose2>& s) { return t < s.first; });
  const auto before = std::prev(after);
  const double f = (stamp - before->first) / (after->first - before->first);
  const Pose2& a = before->second;
  const Pose2& b = after->second;
  return Pose2{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), wrapAngle(a.yaw + f * wrapAngle(b.yaw - a.yaw))};
}

}  // namespace da_bsp
