#include "da_bsp_planner/paper/calibration.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "da_bsp_planner/core/belief/pose_report.h"

namespace da_bsp {

bool holdsTruth(const Component& c, const Pose2& truth, int truth_floor, const TruthBounds& b) {
  if (c.floor != truth_floor || c.mean.size() < 3) return false;
  const Eigen::Vector2d d(c.mean[0] - truth.x, c.mean[1] - truth.y);
  const double yaw = std::abs(wrapAngle(c.mean[2] - truth.yaw));
  if (d.norm() <= b.xy && yaw <= b.yaw) return true;
  if (!(b.spread_sigmas > 0.0) || c.cov.rows() < 3) return false;
  const Eigen::Matrix2d xy = c.cov.topLeftCorner<2, 2>();
  const Eigen::LLT<Eigen::Matrix2d> llt(xy);
  if (llt.info() != Eigen::Success) return false;
  const double g2 = b.spread_sigmas * b.spread_sigmas;
  return d.dot(llt.solve(d)) <= g2 && (yaw <= b.yaw || yaw * yaw <= g2 * c.cov(2, 2));
}

bool modeHoldsTruth(const Gmm& belief, const Component& mode, const Pose2& truth, int truth_floor, const TruthBounds& bounds) {
  for (const Component& c : belief.components)
    if (sameMode(c, mode) && holdsTruth(c, truth, truth_floor, bounds)) return true;
  return false;
}

double weightOnTruth(const Gmm& belief, const Pose2& truth, int truth_floor, const TruthBounds& bounds) {
  double w = 0.0;
  for (const Component& c : belief.components)
    if (holdsTruth(c, truth, truth_floor, bounds)) w += c.weight;
  return w;
}

namespace {

// Top-label ECE over `bins` equal-width bins of confidence.
double expectedCalibrationError(const std::vector<double>& confidence, const std::vector<bool>& right, int bins) {
  std::vector<double> sum_c(bins, 0.0), sum_r(bins, 0.0);
  std::vector<std::size_t> count(bins, 0);
  for (std::size_t k = 0; k < confidence.size(); ++k) {
    const int b = std::min(bins - 1, static_cast<int>(confidence[k] * bins));
    ++count[b];
    sum_c[b] += confidence[k];
    sum_r[b] += right[k] ? 1.0 : 0.0;
  }
  double ece = 0.0;
  for (int b = 0; b < bins; ++b)
    if (count[b] > 0) ece += std::abs(sum_c[b] - sum_r[b]) / static_cast<double>(confidence.size());
  return ece;
}

}  // namespace

CalibrationRecorder::CalibrationRecorder(TruthBounds bounds, int bins) : bounds_(bounds), bins_(bins) {
  if (bins < 1) throw std::invalid_argument("calibration bins must be >= 1");
}

void CalibrationRecorder::add(const Gmm& belief, const Pose2& truth, int truth_floor, double unrepresented) {
  if (belief.empty()) {
    confidence_.push_back(0.0);
    right_.push_back(false);
    on_truth_.push_back(0.0);
    ++truth_missing_;
    return;
  }
  // The claim the node makes: its pose report's mode (pose_report.h: the components within 1 m and
  // 0.5 rad of the one whose neighbourhood weighs most), at that mode's weight; right when one of the
  // mode's components holds the truth. The weight of the places the mixture does not hold (a global
  // search's cap) is in none of them, as the node's pose report says (track_report.h).
  const Component& h = heaviestMode(belief);
  const double held = 1.0 - unrepresented;
  confidence_.push_back(held * modeWeight(belief, h));
  right_.push_back(modeHoldsTruth(belief, h, truth, truth_floor, bounds_));
  const double on_truth = held * weightOnTruth(belief, truth, truth_floor, bounds_);
  on_truth_.push_back(on_truth);
  if (!(on_truth > 0.0)) ++truth_missing_;
}

void CalibrationRecorder::merge(const CalibrationRecorder& other) {
  confidence_.insert(confidence_.end(), other.confidence_.begin(), other.confidence_.end());
  right_.insert(right_.end(), other.right_.begin(), other.right_.end());
  on_truth_.insert(on_truth_.end(), other.on_truth_.begin(), other.on_truth_.end());
  truth_missing_ += other.truth_missing_;
}

CalibrationSummary CalibrationRecorder::summary() const {
  CalibrationSummary s;
  s.trials = confidence_.size();
  s.truth_missing = truth_missing_;
  s.bins.resize(bins_);
  for (int b = 0; b < bins_; ++b) {
    s.bins[b].lo = static_cast<double>(b) / bins_;
    s.bins[b].hi = static_cast<double>(b + 1) / bins_;
  }
  for (std::size_t k = 0; k < s.trials; ++k) {
    const double c = confidence_[k];
    const int b = std::min(bins_ - 1, static_cast<int>(c * bins_));
    ReliabilityBin& bin = s.bins[b];
    ++bin.count;
    bin.mean_confidence += c;
    bin.frequency += right_[k] ? 1.0 : 0.0;
    s.right += right_[k];
    s.brier += (c - (right_[k] ? 1.0 : 0.0)) * (c - (right_[k] ? 1.0 : 0.0));
    s.confident_wrong += c > bounds_.confident && !right_[k];
    s.mean_weight_on_truth += on_truth_[k];
  }
  if (s.trials == 0) return s;
  for (ReliabilityBin& bin : s.bins) {
    if (bin.count == 0) continue;
    bin.mean_confidence /= bin.count;
    bin.frequency /= bin.count;
  }
  s.ece = expectedCalibrationError(confidence_, right_, bins_);
  // Outcomes drawn as the claims say (a fixed seed: the same trials give the same floor).
  constexpr int kDraws = 200;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<bool> drawn(s.trials);
  std::vector<double> floors(kDraws);
  for (int d = 0; d < kDraws; ++d) {
    for (std::size_t k = 0; k < s.trials; ++k) drawn[k] = unit(rng) < confidence_[k];
    floors[d] = expectedCalibrationError(confidence_, drawn, bins_);
    s.ece_floor += floors[d] / kDraws;
  }
  std::sort(floors.begin(), floors.end());
  s.ece_floor_p95 = floors[kDraws * 95 / 100];
  s.brier /= s.trials;
  s.mean_weight_on_truth /= s.trials;
  return s;
}

}  // namespace da_bsp
