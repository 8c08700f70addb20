// "The same place": two poses closer than a distance and a wrapped yaw difference. One definition for
// the global search's buckets and separation, the tracker's look-alikes, the pose report's and the
// planner's modes and the matcher's converged starts, each with its own bounds.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {

struct PlaceBounds {
  double distance;  // [m] positions closer than this
  double yaw;       // [rad] and yaws closer than this
};

inline bool samePlace(double ax, double ay, double ayaw, double bx, double by, double byaw, const PlaceBounds& bounds) {
  return std::hypot(ax - bx, ay - by) < bounds.distance && std::abs(wrapAngle(ayaw - byaw)) < bounds.yaw;
}

inline bool samePlace(const Pose2& a, const Pose2& b, const PlaceBounds& bounds) {
  return samePlace(a.x, a.y, a.yaw, b.x, b.y, b.yaw, bounds);
}

// Of two means (x, y, yaw, ...): a component's, a lattice pose's vector().
template <typename A, typename B>
bool samePlace(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b, const PlaceBounds& bounds) {
  return samePlace(a[0], a[1], a[2], b[0], b[1], b[2], bounds);
}

}  // namespace da_bsp
