#include "da_bsp_planner/core/belief/pose_report.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "da_bsp_planner/core/common/same_place.h"
#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

void PoseReportOptions::validate() const {
  requireNonNegative("mode_switch_margin", mode_switch_margin);
  requirePositive("same_mode_xy", same_mode_xy);
  requirePositive("same_mode_yaw", same_mode_yaw);
  requireOpenUnit("localized_weight", localized_weight);
  requirePositive("localized_sigma_xy", localized_sigma_xy);
}

const char* toString(LocalizationState state) {
  switch (state) {
    case LocalizationState::kUninitialized:
      return "uninitialized";
    case LocalizationState::kLocalized:
      return "localized";
    case LocalizationState::kAmbiguous:
      return "ambiguous";
    case LocalizationState::kLost:
      return "lost";
  }
  return "?";
}

PoseReporter::PoseReporter(PoseReportOptions options) : options_(options) {
  options_.validate();
}

namespace {

bool near(const Component& c, const Eigen::Vector3d& m, int floor, const PoseReportOptions& o) {
  return c.floor == floor && samePlace(c.mean, m, {o.same_mode_xy, o.same_mode_yaw});
}

}  // namespace

bool sameMode(const Component& c, const Component& at, const PoseReportOptions& o) {
  return near(c, at.mean, at.floor, o);
}

double modeWeight(const Gmm& g, const Component& at, const PoseReportOptions& o) {
  double w = 0.0;
  for (const Component& c : g.components)
    if (near(c, at.mean, at.floor, o)) w += c.weight;
  return w;
}

double floorVariance(const Gmm& belief, const std::vector<double>& elevations, int floor) {
  double var = 0.0;
  for (const Component& c : belief.components) {
    const double dz = elevations.at(c.floor) - elevations.at(floor);
    var += c.weight * dz * dz;
  }
  return var;
}

int shownFloor(const Gmm& belief, int floors, int shown, double margin) {
  if (belief.empty() || floors <= 0) return shown;
  std::vector<double> on_floor(floors, 0.0);
  for (const Component& c : belief.components) on_floor.at(c.floor) += c.weight;
  const int best = static_cast<int>(std::max_element(on_floor.begin(), on_floor.end()) - on_floor.begin());
  return shown < 0 || shown >= floors || on_floor[best] > on_floor[shown] + margin ? best : shown;
}

const Component& heaviestMode(const Gmm& belief, const PoseReportOptions& o) {
  if (belief.empty()) throw std::invalid_argument("heaviestMode: empty belief");
  const Component* best = &belief.components.front();
  double best_w = -1.0;
  for (const Component& c : belief.components) {
    const double w = modeWeight(belief, c, o);
    if (w > best_w) {
      best_w = w;
      best = &c;
    }
  }
  return *best;
}

PoseReport PoseReporter::report(const Gmm& belief, const std::optional<Pose2>& previous_now, int previous_floor) {
  if (belief.empty()) throw std::invalid_argument("PoseReporter: empty belief");
  const Component* best = &heaviestMode(belief, options_);
  double best_w = modeWeight(belief, *best, options_);
  if (previous_now) {
    // The incumbent: the heaviest component where the last report's mode is now.
    const Component* incumbent = nullptr;
    const Eigen::Vector3d prev = previous_now->vector();
    for (const Component& c : belief.components)
      if (near(c, prev, previous_floor, options_) && (!incumbent || c.weight > incumbent->weight)) incumbent = &c;
    if (incumbent) {
      const double w = modeWeight(belief, *incumbent, options_);
      if (!(best_w > w + options_.mode_switch_margin)) {
        best = incumbent;
        best_w = w;
      }
    }
  }
  PoseReport r;
  r.mean = best->mean.head<3>();
  r.floor = best->floor;
  r.weight = best_w;
  r.cov.setZero();
  for (const Component& c : belief.components) {
    Eigen::Vector3d d = c.mean.head<3>() - r.mean;
    d[2] = wrapAngle(d[2]);
    r.cov += c.weight * (c.cov.topLeftCorner<3, 3>() + d * d.transpose());
  }
  r.cov = 0.5 * (r.cov + r.cov.transpose());
  return r;
}

LocalizationState PoseReporter::state(const PoseReport& r, bool lost) const {
  if (lost) return LocalizationState::kLost;
  const double sigma =
      std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(r.cov.topLeftCorner<2, 2>()).eigenvalues().maxCoeff());
  return r.weight > options_.localized_weight && sigma < options_.localized_sigma_xy ? LocalizationState::kLocalized
                                                                                     : LocalizationState::kAmbiguous;
}

}  // namespace da_bsp
