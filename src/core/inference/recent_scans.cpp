#include "da_bsp_planner/core/inference/recent_scans.h"

namespace da_bsp {

void RecentScans::add(const BeamSet& beams, const Pose2& odom) {
  if (capacity_ == 0 || beams.points.empty()) return;
  scans_.push_back({beams, odom});
  while (scans_.size() > capacity_) scans_.pop_front();
}

double RecentScans::perReturn(const BeamModel& model, const Floor& floor, const Pose2& x, const Pose2& odom_now) const {
  double sum = 0.0;
  std::size_t n = 0;
  for (const Scan& s : scans_) {
    const Pose2 at = compose(x, between(odom_now, s.odom));
    sum += model.logLikelihood(s.beams, at, *floor.field) / model.tempering(s.beams.points.size());
    n += s.beams.points.size();
  }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace da_bsp
