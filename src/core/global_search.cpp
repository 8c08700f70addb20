#include "da_bsp_planner/core/global_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "da_bsp_planner/core/validation.h"

namespace da_bsp {

void GlobalSearchOptions::validate() const {
  requireAtLeast("max_hypotheses", max_hypotheses, 1);
  requirePositive("coarse_step", coarse_step);
  requireAtLeast("yaw_bins", yaw_bins, 4);
  requireAtLeast("coarse_beams", coarse_beams, 3);
  requirePositive("coarse_sigma", coarse_sigma);
  requireAtLeast("refine_top", refine_top, 1);
  requirePositive("fine_step", fine_step);
  requirePositive("min_separation", min_separation);
  requirePositive("min_separation_yaw", min_separation_yaw);
  requirePositive("prior_sigma_xy", prior_sigma_xy);
  requirePositive("prior_sigma_yaw", prior_sigma_yaw);
}

namespace {

struct Candidate {
  int floor;
  Pose2 pose;
  double score;
};

// Sum of log p over `beams` rotated to yaw (cos c, sin s) and placed at (x, y).
double score(const BeamModel& model, const DistanceField& field, const std::vector<Eigen::Vector2d>& rotated, double x,
             double y) {
  double sum = 0.0;
  for (const Eigen::Vector2d& b : rotated) sum += model.logBeam(field.bilinear(x + b.x(), y + b.y()));
  return sum;
}

std::vector<Eigen::Vector2d> rotate(const std::vector<Eigen::Vector2d>& points, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  for (const Eigen::Vector2d& p : points) out.emplace_back(c * p.x() - s * p.y(), s * p.x() + c * p.y());
  return out;
}

}  // namespace

Gmm globalHypotheses(const LaserModel& model, const LaserScan& scan, const GlobalSearchOptions& o) {
  o.validate();
  const std::string why = checkScan(scan);
  if (!why.empty()) throw std::invalid_argument(why);
  const World& world = model.world();
  const auto likelihood = model.bind(scan);
  const BeamSet coarse_beams = extractBeams(scan, model.baseToLaser(), static_cast<std::size_t>(o.coarse_beams));
  const BeamSet& fine_beams = likelihood->beams();
  if (static_cast<int>(fine_beams.points.size()) < model.matcher().options().min_returns) return Gmm();

  BeamModelOptions coarse_options = model.beamModel().options();
  coarse_options.sigma_hit = o.coarse_sigma;
  const BeamModel coarse(coarse_options);
  const BeamModel& fine = model.beamModel();

  // Coarse pass: every free grid position of every floor, every yaw bin.
  std::vector<std::vector<Eigen::Vector2d>> rotated(o.yaw_bins);
  for (int k = 0; k < o.yaw_bins; ++k) rotated[k] = rotate(coarse_beams.points, -M_PI + 2.0 * M_PI * k / o.yaw_bins);
  std::vector<Candidate> candidates;
  for (std::size_t f = 0; f < world.floors.size(); ++f) {
    const Floor& floor = world.floors[f];
    const Eigen::Vector2d lo = floor.map->minCorner(), hi = floor.map->maxCorner();
    for (double y = lo.y() + 0.5 * o.coarse_step; y < hi.y(); y += o.coarse_step)
      for (double x = lo.x() + 0.5 * o.coarse_step; x < hi.x(); x += o.coarse_step) {
        if (!floor.map->isFree({x, y})) continue;
        int best_k = 0;
        double best = -std::numeric_limits<double>::infinity();
        for (int k = 0; k < o.yaw_bins; ++k) {
          const double s = score(coarse, *floor.field, rotated[k], x, y);
          if (s > best) {
            best = s;
            best_k = k;
          }
        }
        candidates.push_back({static_cast<int>(f), {x, y, -M_PI + 2.0 * M_PI * best_k / o.yaw_bins}, best});
      }
  }
  if (candidates.empty()) return Gmm();
  const std::size_t top = std::min<std::size_t>(o.refine_top, candidates.size());
  std::partial_sort(candidates.begin(), candidates.begin() + top, candidates.end(),
                    [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  candidates.resize(top);

  // Fine pass around each: half a coarse cell and half a yaw bin, with the full model.
  const double yaw_bin = 2.0 * M_PI / o.yaw_bins;
  for (Candidate& c : candidates) {
    const Floor& floor = world.floors[c.floor];
    const Pose2 centre = c.pose;
    c.score = -std::numeric_limits<double>::infinity();
    for (double dyaw = -0.5 * yaw_bin; dyaw <= 0.5 * yaw_bin + 1e-9; dyaw += 0.25 * yaw_bin) {
      const auto r = rotate(fine_beams.points, centre.yaw + dyaw);
      for (double dy = -0.5 * o.coarse_step; dy <= 0.5 * o.coarse_step + 1e-9; dy += o.fine_step)
        for (double dx = -0.5 * o.coarse_step; dx <= 0.5 * o.coarse_step + 1e-9; dx += o.fine_step) {
          const double s = score(fine, *floor.field, r, centre.x + dx, centre.y + dy);
          if (s > c.score) {
            c.score = s;
            c.pose = {centre.x + dx, centre.y + dy, wrapAngle(centre.yaw + dyaw)};
          }
        }
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });

  // Ceres on the best distinct ones; keep K distinct optima.
  Gaussian broad;
  broad.cov = Eigen::Vector3d(o.prior_sigma_xy * o.prior_sigma_xy, o.prior_sigma_xy * o.prior_sigma_xy,
                              o.prior_sigma_yaw * o.prior_sigma_yaw).asDiagonal();
  Gmm out;
  std::vector<double> log_weights;
  auto distinct = [&](int floor, const Eigen::VectorXd& m) {
    for (const Component& c : out.components)
      if (c.floor == floor && (c.mean.head<2>() - m.head<2>()).norm() < o.min_separation &&
          std::abs(wrapAngle(c.mean[2] - m[2])) < o.min_separation_yaw)
        return false;
    return true;
  };
  for (const Candidate& c : candidates) {
    if (static_cast<int>(out.size()) >= o.max_hypotheses) break;
    if (!distinct(c.floor, c.pose.vector())) continue;
    broad.mean = c.pose.vector();
    const ScanMatch m = model.matcher().match(fine_beams, *world.floors[c.floor].field, broad, c.pose);
    if (m.status == SolveStatus::kFailed || m.status == SolveStatus::kNoInformation) continue;
    if (!distinct(c.floor, m.posterior.mean)) continue;
    Component comp;
    comp.mean = m.posterior.mean;
    comp.cov = m.posterior.cov;
    comp.floor = c.floor;
    const Floor& floor = world.floors[c.floor];
    const double ll = fine.logLikelihood(fine_beams, Pose2::fromVector(comp.mean), *floor.field, floor.raycaster.get());
    log_weights.push_back(ll + 0.5 * logDet2Pi(comp.cov));  // Laplace evidence under a flat prior
    out.components.push_back(comp);
  }
  if (out.empty()) return out;
  const double top_log = *std::max_element(log_weights.begin(), log_weights.end());
  for (std::size_t k = 0; k < out.size(); ++k) out.components[k].weight = std::exp(log_weights[k] - top_log);
  normalize(out);
  return out;
}

}  // namespace da_bsp
