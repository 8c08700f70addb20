// How honest the belief's weights are, on data where the truth is known. Per trial (one global
// localization, or one DA update) the claim the node would make is a prediction "the robot is here":
// its pose report's mode (pose_report.h: the components within 1 m and 0.5 rad of the one whose
// neighbourhood weighs most) at that mode's weight; it is right when one of the mode's components
// holds the truth (within 1 m and 0.5 rad on the true floor, the bounds, or within 3 sigmas
// of the component's own spread). Over many trials: the reliability diagram (binned confidence
// against the frequency of being right), the expected calibration error (ECE, top-label, as Guo et
// al. 2017), the Brier score of that prediction, and the confident-wrong count (weight > 0.9 on a
// mode that does not hold the truth), the failure DA-BSP exists to avoid.
#pragma once

#include <cstddef>
#include <vector>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {

struct TruthBounds {
  double xy = 1.0;         // [m]
  double yaw = 0.5;        // [rad]
  double confident = 0.9;  // a weight above this is a confident claim
  // Or the truth lies within this many sigmas of the component's own spread: a hypothesis spread along
  // a corridor the scan cannot place it in holds a truth 2 m from its mean (0: the mean's distance only).
  double spread_sigmas = 3.0;
};

bool holdsTruth(const Component& c, const Pose2& truth, int truth_floor, const TruthBounds& bounds = TruthBounds());
// Whether a component of the pose report's mode at `mode` holds the truth.
bool modeHoldsTruth(const Gmm& belief, const Component& mode, const Pose2& truth, int truth_floor,
                    const TruthBounds& bounds = TruthBounds());
// The weight of the components that hold the truth.
double weightOnTruth(const Gmm& belief, const Pose2& truth, int truth_floor, const TruthBounds& bounds = TruthBounds());

struct ReliabilityBin {
  double lo = 0.0, hi = 0.0;
  std::size_t count = 0;
  double mean_confidence = 0.0;
  double frequency = 0.0;  // of being right
};

struct CalibrationSummary {
  std::size_t trials = 0;
  std::size_t right = 0;          // the heaviest holds the truth
  std::size_t truth_missing = 0;  // no component holds the truth
  std::size_t confident_wrong = 0;
  double ece = 0.0;
  // The ECE that claims right exactly as often as they say would read with these confidences and this
  // many trials (the mean over 200 draws of the outcomes): the estimate's sampling noise. An ECE near
  // it says nothing about miscalibration; 150 mid-range claims read 0.06-0.07 when exactly calibrated.
  double ece_floor = 0.0;
  // The 95th percentile of those draws: an ECE above it is miscalibration, not noise (p < 0.05).
  double ece_floor_p95 = 0.0;
  double brier = 0.0;
  double mean_weight_on_truth = 0.0;
  std::vector<ReliabilityBin> bins;
};

class CalibrationRecorder {
 public:
  explicit CalibrationRecorder(TruthBounds bounds = TruthBounds(), int bins = 10);
  // One trial's belief against the truth; an empty belief counts as a wrong prediction of confidence 0.
  // `unrepresented`: the weight of the places `belief` does not hold (its weights are shares of the rest).
  void add(const Gmm& belief, const Pose2& truth, int truth_floor, double unrepresented = 0.0);
  void merge(const CalibrationRecorder& other);
  CalibrationSummary summary() const;
  std::size_t trials() const { return confidence_.size(); }

 private:
  TruthBounds bounds_;
  int bins_;
  std::vector<double> confidence_;
  std::vector<bool> right_;
  std::vector<double> on_truth_;
  std::size_t truth_missing_ = 0;
};

}  // namespace da_bsp
