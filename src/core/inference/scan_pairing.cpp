#include "da_bsp_planner/core/inference/scan_pairing.h"

#include <utility>

namespace da_bsp {

std::optional<PairedScan> ScanPairing::addOdometry(double stamp, const Pose2& pose, bool jumped) {
  if (jumped) odometry_.clear();
  odometry_.add(stamp, pose);
  gap_ = 0.0;
  if (!pending_ || pending_->stamp() > stamp) return std::nullopt;
  StampedScan waited = std::move(*pending_);
  pending_.reset();
  return pair(std::move(waited));
}

std::vector<PairedScan> ScanPairing::addScan(StampedScan scan) {
  std::vector<PairedScan> ready;
  if (scan.stamp() <= odometry_.newest()) {
    ready.push_back(pair(std::move(scan)));
    return ready;
  }
  if (pending_) {
    StampedScan waited = std::move(*pending_);
    pending_.reset();
    ready.push_back(pair(std::move(waited)));
  }
  pending_ = std::move(scan);
  return ready;
}

PairedScan ScanPairing::pair(StampedScan scan) {
  PairedScan out;
  out.odom = odometry_.at(scan.stamp(), tolerance_, &out.why);
  out.last_gap = gap_;
  if (!out.odom && !odometry_.empty()) {
    const double silent = scan.stamp() - odometry_.newest();
    if (silent > timeout_) out.gap = gap_ = silent;
  }
  out.scan = std::move(scan);
  return out;
}

void ScanPairing::reset() {
  odometry_.clear();
  pending_.reset();
  gap_ = 0.0;
}

}  // namespace da_bsp
