#include "da_bsp_planner/core/inference/track_report.h"

#include <stdexcept>

namespace da_bsp {

TrackReport TrackReporter::report(const BeliefTracker& tracker) {
  if (!tracker.hasBelief()) throw std::invalid_argument("TrackReporter: the tracker has no belief");
  const std::optional<Pose2>& odom_at_update = tracker.odomAtUpdate();
  std::optional<Pose2> previous;
  if (map_to_odom_ && odom_at_update) previous = compose(*map_to_odom_, *odom_at_update);
  TrackReport r;
  r.pose = reporter_.report(tracker.belief(), previous, floor_);
  r.pose.weight *= 1.0 - tracker.unrepresented();  // the places the mixture does not hold (belief_tracker.h)
  floor_ = r.pose.floor;
  r.state = reporter_.state(r.pose, tracker.lost());
  if (odom_at_update) map_to_odom_ = compose(Pose2::fromVector(r.pose.mean), inverse(*odom_at_update));
  r.map_to_odom = map_to_odom_;
  return r;
}

}  // namespace da_bsp
