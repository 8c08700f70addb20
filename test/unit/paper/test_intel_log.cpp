// Scan matching on the real Intel Research Lab log (../shared/data/recordings/intel-corrected.log.gz):
// its corrected poses are the ground truth. Tolerances are stated below; the measured distribution is
// printed (and quoted in the README).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <utility>

#include "da_bsp_planner/paper/carmen_log.h"
#include "laser_fixtures.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

const std::vector<CarmenScan>& intelLog() {
  static const std::vector<CarmenScan> log = readCarmenLog(sharedPath("recordings/intel-corrected.log.gz"));
  return log;
}

// Rasterises the returns of `scans` (at their log poses) into a map of `resolution`, cropped to the box.
OccupancyMap rasterise(const std::vector<const CarmenScan*>& scans, double resolution, const Eigen::Vector2d& lo,
                       const Eigen::Vector2d& hi) {
  const int w = static_cast<int>(std::ceil((hi.x() - lo.x()) / resolution));
  const int h = static_cast<int>(std::ceil((hi.y() - lo.y()) / resolution));
  std::vector<Cell> cells(static_cast<std::size_t>(w) * h, Cell::kFree);
  for (const CarmenScan* s : scans)
    for (const Eigen::Vector2d& p : extractBeams(s->scan, Pose2{}, s->scan.ranges.size()).points) {
      const Pose2 q = compose(s->pose, Pose2{p.x(), p.y(), 0.0});
      const int cx = static_cast<int>((q.x - lo.x()) / resolution), cy = static_cast<int>((q.y - lo.y()) / resolution);
      if (cx >= 0 && cy >= 0 && cx < w && cy < h) cells[static_cast<std::size_t>(cy) * w + cx] = Cell::kOccupied;
    }
  return OccupancyMap(w, h, resolution, lo, cells);
}

struct Distribution {
  std::vector<double> values;
  double quantile(double q) {
    std::sort(values.begin(), values.end());
    return values[static_cast<std::size_t>(q * (values.size() - 1))];
  }
};

BeamModelOptions intelBeams() {
  BeamModelOptions o;
  o.sigma_hit = 0.05;
  o.laser_range_max = 50.0;
  o.max_beams = 180;
  return o;
}

// Printed, and recorded as figures intel_<name>_* (translation [m], yaw [rad]).
void report(const char* what, const char* name, Distribution& t, Distribution& r) {
  const std::string n = std::string("intel_") + name;
  recordFigure(n + "_matches", static_cast<double>(t.values.size()));
  for (const auto& [q, label] : {std::pair<double, const char*>{0.5, "p50"}, {0.9, "p90"}, {0.95, "p95"}, {1.0, "max"}}) {
    recordFigure(n + "_translation_" + label + "_m", t.quantile(q));
    recordFigure(n + "_yaw_" + label + "_rad", r.quantile(q));
  }
  std::printf(
      "[intel] %s: %zu matches; translation error [m] p50 %.4f p90 %.4f p95 %.4f max %.4f; "
      "yaw error [rad] p50 %.4f p90 %.4f p95 %.4f max %.4f\n",
      what, t.values.size(), t.quantile(0.5), t.quantile(0.9), t.quantile(0.95), t.quantile(1.0), r.quantile(0.5),
      r.quantile(0.9), r.quantile(0.95), r.quantile(1.0));
}

TEST(IntelLog, ReadsEveryScan) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto& log = intelLog();
  ASSERT_EQ(log.size(), 910u);
  EXPECT_EQ(log[0].scan.ranges.size(), 180u);
  EXPECT_TRUE(checkScan(log[0].scan).empty()) << checkScan(log[0].scan);
}

TEST(IntelLog, ConsecutiveScansMatchTheCorrectedRelativePoses) {
  SKIP_WITHOUT_SHARED_DATA();
  // Scan k+1 against a map of scan k, started from the raw odometry. Tolerance: median error under
  // 5 cm and 1 degree, 90% under 15 cm and 3 degrees.
  const auto& log = intelLog();
  const BeamModel beams(intelBeams());
  const ScanMatcher matcher(beams, ScanMatcherOptions());
  Distribution t, r;
  for (std::size_t k = 0; k + 1 < log.size(); k += 3) {
    const CarmenScan& a = log[k];
    const CarmenScan& b = log[k + 1];
    const Eigen::Vector2d c(a.pose.x, a.pose.y);
    const OccupancyMap map = rasterise({&a}, 0.05, c - Eigen::Vector2d(12, 12), c + Eigen::Vector2d(12, 12));
    const DistanceField field(map, 1.0);
    const Gaussian prior{b.odometry.vector(), Eigen::Vector3d(0.2 * 0.2, 0.2 * 0.2, 0.1 * 0.1).asDiagonal()};
    const ScanMatch m = matcher.match(extractBeams(b.scan, Pose2{}, 180), field, prior, b.odometry);
    ASSERT_EQ(m.posterior.mean.size(), 3) << "scan " << k + 1 << ": " << toString(m.status);
    const Pose2 estimated = between(a.pose, Pose2::fromVector(m.posterior.mean));
    const Pose2 truth = between(a.pose, b.pose);
    t.values.push_back(std::hypot(estimated.x - truth.x, estimated.y - truth.y));
    r.values.push_back(std::abs(wrapAngle(estimated.yaw - truth.yaw)));
  }
  report("consecutive", "consecutive", t, r);
  EXPECT_LT(t.quantile(0.5), 0.05);
  EXPECT_LT(r.quantile(0.5), 1.0 * M_PI / 180);
  EXPECT_LT(t.quantile(0.9), 0.15);
  EXPECT_LT(r.quantile(0.9), 3.0 * M_PI / 180);
}

TEST(IntelLog, ScansMatchAMapOfTheOtherScans) {
  SKIP_WITHOUT_SHARED_DATA();
  // Even scans against a map rasterised from the odd ones, started 0.2 m and 3 degrees (1 sigma) off
  // the corrected pose. Tolerance: median under 5 cm and 1 degree, 90% under 10 cm and 2 degrees.
  const auto& log = intelLog();
  std::vector<const CarmenScan*> odd;
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (std::size_t k = 1; k < log.size(); k += 2) {
    odd.push_back(&log[k]);
    lo = lo.cwiseMin(Eigen::Vector2d(log[k].pose.x, log[k].pose.y));
    hi = hi.cwiseMax(Eigen::Vector2d(log[k].pose.x, log[k].pose.y));
  }
  const OccupancyMap map = rasterise(odd, 0.05, lo - Eigen::Vector2d(15, 15), hi + Eigen::Vector2d(15, 15));
  const DistanceField field(map, 1.0);
  const BeamModel beams(intelBeams());
  const ScanMatcher matcher(beams, ScanMatcherOptions());
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n01;
  Distribution t, r;
  for (std::size_t k = 0; k < log.size(); k += 2) {
    const Pose2& truth = log[k].pose;
    const Pose2 start{truth.x + 0.2 * n01(rng), truth.y + 0.2 * n01(rng), truth.yaw + 0.05 * n01(rng)};
    const Gaussian prior{start.vector(), Eigen::Vector3d(0.3 * 0.3, 0.3 * 0.3, 0.1 * 0.1).asDiagonal()};
    const ScanMatch m = matcher.match(extractBeams(log[k].scan, Pose2{}, 180), field, prior, start);
    ASSERT_EQ(m.posterior.mean.size(), 3) << "scan " << k << ": " << toString(m.status);
    t.values.push_back(std::hypot(m.posterior.mean[0] - truth.x, m.posterior.mean[1] - truth.y));
    r.values.push_back(std::abs(wrapAngle(m.posterior.mean[2] - truth.yaw)));
  }
  report("against map of other scans", "against_map", t, r);
  EXPECT_LT(t.quantile(0.5), 0.05);
  EXPECT_LT(r.quantile(0.5), 1.0 * M_PI / 180);
  EXPECT_LT(t.quantile(0.9), 0.10);
  EXPECT_LT(r.quantile(0.9), 2.0 * M_PI / 180);
}

}  // namespace
}  // namespace da_bsp
