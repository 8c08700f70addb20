// The returns of the last few updates with the odometry pose of each: how well a place explains the
// recent scans, not only the newest one. A place held now at x explains update k's returns from
// compose(x, between(odom_now, odom_k)), the pose the odometry since then puts it at.
#pragma once

#include <cstddef>
#include <deque>

#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/laser/beam_model.h"
#include "da_bsp_planner/core/laser/beam_set.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp {

class RecentScans {
 public:
  explicit RecentScans(std::size_t capacity) : capacity_(capacity) {}
  void add(const BeamSet& beams, const Pose2& odom);
  void clear() { scans_.clear(); }
  std::size_t size() const { return scans_.size(); }
  // The mean log-likelihood per return (untempered) of the kept scans' returns for a place at `x`
  // on `floor` now, odometry `odom_now`; 0 with no scan kept. The likelihood field only: the
  // free-space check's ray casts would cost more than the update itself, for a score that only
  // holds places (a lenient score holds more, never fewer).
  double perReturn(const BeamModel& model, const Floor& floor, const Pose2& x, const Pose2& odom_now) const;

 private:
  struct Scan {
    BeamSet beams;
    Pose2 odom;
  };
  std::size_t capacity_;
  std::deque<Scan> scans_;
};

}  // namespace da_bsp
