// /clock and message stamps as the node meets them (issue "Nothing crashes, round 2"): a sequence of
// clock ticks, odometry, scans and initial poses whose time fields (secs, nsecs) are drawn mostly from
// the corners (0, 2^31, 2^32 - 1 and their neighbours, nsecs past 1e9) and otherwise raw. Each goes
// through the node's time checks in its order: clockJump on the clock (a jump resets the belief),
// checkStamp against the last stamp of its kind, the odometry buffer at the scan's stamp, and
// missedMotion past the odometry timeout; the accepted messages drive the BeliefTracker.
#include "fuzz_common.h"

#include "da_bsp_planner/core/inference/input_checks.h"
#include "da_bsp_planner/core/inference/odometry_buffer.h"

namespace {

// A time field: a corner most of the time, raw bits otherwise.
std::uint32_t field(da_bsp_fuzz::Reader& in) {
  static constexpr std::uint32_t kCorners[] = {0u,          1u,          999999999u,  1000000000u, 2147483647u, 2147483648u,
                                               2147483649u, 4294800000u, 4294967290u, 4294967294u, 4294967295u};
  const std::uint8_t pick = in.next<std::uint8_t>();
  const std::uint32_t raw = in.next<std::uint32_t>();
  if (pick < 128) return kCorners[pick % (sizeof(kCorners) / sizeof(kCorners[0]))];
  if (pick < 192) return kCorners[pick % (sizeof(kCorners) / sizeof(kCorners[0]))] + (raw % 64) - 32;
  return raw;
}

// ros::Time::toSec of the message's fields (deserialisation does not normalise nsecs).
double toSec(std::uint32_t secs, std::uint32_t nsecs) {
  return static_cast<double>(secs) + 1e-9 * static_cast<double>(nsecs);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace da_bsp;
  da_bsp_fuzz::Models& m = da_bsp_fuzz::models();
  static const LaserScan scan = m.laser.expectedScan(Pose2{3.0, 1.8, 0.0}, 0);
  static BeliefTracker tracker(m.events, m.motion, BeliefTrackerOptions());
  tracker.setBelief(da_bsp_fuzz::startBelief());
  da_bsp_fuzz::Reader in{data, size};
  const double max_offset = 1.0 + (in.next<std::uint8_t>() % 2 ? kMaxTimeParameter : 10.0);
  constexpr double kOdomTolerance = 0.1, kOdomTimeout = 1.0;
  OdometryBuffer odom_buffer;
  double now = 0.0, last_now = 0.0, last_odom = 0.0, last_scan = 0.0, odom_gap = 0.0;
  Pose2 odom{};
  for (int k = 0; k < 24 && in.left() > 0; ++k) {
    const std::uint8_t kind = in.next<std::uint8_t>() % 4;
    const double stamp = toSec(field(in), field(in));
    if (kind == 0) {  // /clock
      now = stamp;
      continue;
    }
    if (clockJump(last_now, now, kMaxTimeParameter) != ClockJump::kNone) {
      odom_buffer.clear();
      last_odom = last_scan = odom_gap = 0.0;
      tracker.setBelief(da_bsp_fuzz::startBelief());
    }
    last_now = now;
    if (kind == 1) {  // odometry: 0.1 m on
      if (!checkStamp(stamp, now, max_offset, last_odom).empty()) continue;
      odom.x += 0.1;
      last_odom = stamp;
      odom_buffer.add(stamp, odom);
      odom_gap = 0.0;
    } else if (kind == 2) {  // a scan
      if (!checkStamp(stamp, now, max_offset, last_scan).empty()) continue;
      last_scan = stamp;
      if (odom_buffer.empty()) continue;
      std::string why;
      const std::optional<Pose2> at = odom_buffer.at(stamp, kOdomTolerance, &why);
      if (at) {
        tracker.onScan(m.laser, scan, *at);
      } else if (const double gap = stamp - odom_buffer.newest(); gap > kOdomTimeout && tracker.hasBelief()) {
        tracker.missedMotion(odom_gap, gap);
        odom_gap = gap;
      }
    } else {  // an initial pose: a new belief at its stamp
      if (!checkStamp(stamp, now, max_offset).empty()) continue;
      tracker.setBelief(da_bsp_fuzz::startBelief());
    }
    da_bsp_fuzz::requireValid(tracker.belief());
  }
  return 0;
}
