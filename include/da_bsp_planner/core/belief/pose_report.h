// What the node reports as `pose` and map->odom from a mixture, without claiming more than the belief
// knows. The position is a real mode (the reported component), not a blend of two offices; its
// covariance is the mixture's second moment about that mode,
//   Sigma = sum_k w_k (Sigma_k + (mu_k - m)(mu_k - m)^T),
// so two modes 7 m apart at 0.5 / 0.5 report metres of sigma, not the few cm of either mode.
// The reported mode changes only when another one outweighs it by `mode_switch_margin` (hysteresis), so
// near-ties (0.5003 / 0.4997) do not flip map->odom back and forth.
#pragma once

#include <optional>
#include <vector>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {

struct PoseReportOptions {
  double mode_switch_margin = 0.1;  // weight by which another mode must outweigh the reported one
  double same_mode_xy = 1.0;        // [m] the reported mode is the component this close to the last report
  double same_mode_yaw = 0.5;       // [rad]
  double localized_weight = 0.9;    // the state is `localized` above this weight ...
  double localized_sigma_xy = 0.5;  // [m] ... and below this position sigma (of the reported covariance)

  void validate() const;
};

// uninitialized: no belief yet; localized: one mode, heavy and tight; ambiguous: several modes (or one
// wide one) that all explain the scans; lost: no mode explains the scans (BeliefTracker::lost).
enum class LocalizationState { kUninitialized, kLocalized, kAmbiguous, kLost };
const char* toString(LocalizationState state);

struct PoseReport {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Identity();  // the mixture's second moment about `mean`
  int floor = 0;
  double weight = 0.0;  // of the reported mode (merged with the components within same_mode_xy)
};

// Whether `c` belongs to the mode at component `at` (its floor, within same_mode_xy and same_mode_yaw).
bool sameMode(const Component& c, const Component& at, const PoseReportOptions& options = PoseReportOptions());
// The weight of the mode at component `at`: every component of its floor within same_mode of it.
double modeWeight(const Gmm& belief, const Component& at, const PoseReportOptions& options = PoseReportOptions());
// The component whose mode weighs most (the report's mode when there is no previous report).
const Component& heaviestMode(const Gmm& belief, const PoseReportOptions& options = PoseReportOptions());

// The variance of the floors' elevations under the mixture, about the elevation of `floor`: a belief
// shared by identical floors has a tight x, y and a wide z. `elevations`: each floor's [m].
double floorVariance(const Gmm& belief, const std::vector<double>& elevations, int floor);

// The floor a one-floor viewer (`map`) shows: the one holding the most weight, switched from `shown`
// only when it holds `margin` more than `shown` does (so that a tie does not flip it); -1 for none yet.
int shownFloor(const Gmm& belief, int floors, int shown, double margin = 0.1);

class PoseReporter {
 public:
  explicit PoseReporter(PoseReportOptions options = PoseReportOptions());
  // The report for `belief`; `previous_now` is where the last report's mode is now (the last reported
  // pose carried by the odometry since), when there was one.
  PoseReport report(const Gmm& belief, const std::optional<Pose2>& previous_now, int previous_floor);
  // lost when `lost`; else localized when the report's weight and sigma are within the bounds;
  // ambiguous otherwise.
  LocalizationState state(const PoseReport& r, bool lost) const;
  const PoseReportOptions& options() const { return options_; }

 private:
  PoseReportOptions options_;
};

}  // namespace da_bsp
