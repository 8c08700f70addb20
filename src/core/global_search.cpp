#include "da_bsp_planner/core/global_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "da_bsp_planner/core/validation.h"

namespace da_bsp {

void GlobalSearchOptions::validate() const {
  requirePositive("evidence_ratio", evidence_ratio);
  if (!(evidence_ratio >= 1.0)) throw std::invalid_argument("evidence_ratio must be at least 1");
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

// The best `top` candidates, no two of them neighbours on the coarse grid with the same yaw bin: the
// slots go to distinct places, not to the cells around one optimum.
std::vector<Candidate> bestDistinct(std::vector<Candidate> all, std::size_t top, double step, double yaw_bin) {
  std::sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  std::vector<Candidate> out;
  for (const Candidate& c : all) {
    if (out.size() >= top) break;
    const bool near = std::any_of(out.begin(), out.end(), [&](const Candidate& o) {
      return o.floor == c.floor && std::abs(o.pose.x - c.pose.x) <= 1.01 * step &&
             std::abs(o.pose.y - c.pose.y) <= 1.01 * step && std::abs(wrapAngle(o.pose.yaw - c.pose.yaw)) <= 1.01 * yaw_bin;
    });
    if (!near) out.push_back(c);
  }
  return out;
}

}  // namespace

GlobalHypotheses globalHypotheses(const LaserModel& model, const SceneEvents& events, const LaserScan& scan,
                                  const GlobalSearchOptions& o) {
  o.validate();
  const std::string why = checkScan(scan);
  if (!why.empty()) throw std::invalid_argument(why);
  GlobalHypotheses result;
  const World& world = model.world();
  const auto likelihood = model.bind(scan);
  const BeamSet coarse_beams = extractBeams(scan, model.baseToLaser(), static_cast<std::size_t>(o.coarse_beams));
  const BeamSet& fine_beams = likelihood->beams();
  if (static_cast<int>(fine_beams.points.size()) < model.matcher().options().min_returns) return result;

  BeamModelOptions coarse_options = model.beamModel().options();
  coarse_options.sigma_hit = o.coarse_sigma;
  const BeamModel coarse(coarse_options);
  const BeamModel& fine = model.beamModel();
  const double coarse_temper = coarse.tempering(coarse_beams.points.size());
  const double fine_temper = fine.tempering(fine_beams.points.size());

  // Coarse pass: every grid position of every floor where the robot may be (free, or unknown at a
  // lower prior), every yaw bin.
  std::vector<std::vector<Eigen::Vector2d>> rotated(o.yaw_bins);
  for (int k = 0; k < o.yaw_bins; ++k) rotated[k] = rotate(coarse_beams.points, -M_PI + 2.0 * M_PI * k / o.yaw_bins);
  std::vector<Candidate> candidates;
  const double min_presence = events.options().unknown_prior;
  for (std::size_t f = 0; f < world.floors.size(); ++f) {
    const Floor& floor = world.floors[f];
    const Eigen::Vector2d lo = floor.map->minCorner(), hi = floor.map->maxCorner();
    for (double y = lo.y() + 0.5 * o.coarse_step; y < hi.y(); y += o.coarse_step)
      for (double x = lo.x() + 0.5 * o.coarse_step; x < hi.x(); x += o.coarse_step) {
        const double presence = events.presence(static_cast<int>(f), {x, y});
        if (presence < min_presence) continue;
        int best_k = 0;
        double best = -std::numeric_limits<double>::infinity();
        for (int k = 0; k < o.yaw_bins; ++k) {
          const double s = score(coarse, *floor.field, rotated[k], x, y);
          if (s > best) {
            best = s;
            best_k = k;
          }
        }
        candidates.push_back({static_cast<int>(f), {x, y, -M_PI + 2.0 * M_PI * best_k / o.yaw_bins},
                              coarse_temper * best + std::log(presence)});
      }
  }
  if (candidates.empty()) return result;
  const double yaw_bin = 2.0 * M_PI / o.yaw_bins;
  candidates = bestDistinct(std::move(candidates), static_cast<std::size_t>(o.refine_top), o.coarse_step, yaw_bin);

  // Fine pass around each: half a coarse cell and half a yaw bin, with the full (tempered) model.
  for (Candidate& c : candidates) {
    const Floor& floor = world.floors[c.floor];
    const Pose2 centre = c.pose;
    c.score = -std::numeric_limits<double>::infinity();
    for (double dyaw = -0.5 * yaw_bin; dyaw <= 0.5 * yaw_bin + 1e-9; dyaw += 0.25 * yaw_bin) {
      const auto r = rotate(fine_beams.points, centre.yaw + dyaw);
      for (double dy = -0.5 * o.coarse_step; dy <= 0.5 * o.coarse_step + 1e-9; dy += o.fine_step)
        for (double dx = -0.5 * o.coarse_step; dx <= 0.5 * o.coarse_step + 1e-9; dx += o.fine_step) {
          const Eigen::Vector2d p(centre.x + dx, centre.y + dy);
          const double presence = events.presence(c.floor, p);
          if (!(presence > 0.0)) continue;
          const double s = fine_temper * score(fine, *floor.field, r, p.x(), p.y()) + std::log(presence);
          if (s > c.score) {
            c.score = s;
            c.pose = {p.x(), p.y(), wrapAngle(centre.yaw + dyaw)};
          }
        }
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });

  // Ceres on the distinct ones, best first, until the fine score cannot come within the ratio of the
  // best evidence found (the Laplace term moves a weight by a few nats at most: a margin covers it).
  const double log_ratio = std::log(o.evidence_ratio);
  constexpr double kLaplaceMargin = 10.0;
  Gaussian broad;
  broad.cov = Eigen::Vector3d(o.prior_sigma_xy * o.prior_sigma_xy, o.prior_sigma_xy * o.prior_sigma_xy,
                              o.prior_sigma_yaw * o.prior_sigma_yaw).asDiagonal();
  std::vector<Component> found;
  std::vector<double> log_weights;
  double best_log = -std::numeric_limits<double>::infinity();
  auto distinct = [&](int floor, const Eigen::VectorXd& m) {
    for (const Component& c : found)
      if (c.floor == floor && (c.mean.head<2>() - m.head<2>()).norm() < o.min_separation &&
          std::abs(wrapAngle(c.mean[2] - m[2])) < o.min_separation_yaw)
        return false;
    return true;
  };
  for (const Candidate& c : candidates) {
    if (c.score < best_log - log_ratio - kLaplaceMargin) break;
    if (!distinct(c.floor, c.pose.vector())) continue;
    broad.mean = c.pose.vector();
    const ScanMatch m = model.matcher().match(fine_beams, *world.floors[c.floor].field, broad, c.pose);
    if (m.status == SolveStatus::kFailed || m.status == SolveStatus::kNoInformation) continue;
    if (!distinct(c.floor, m.posterior.mean)) continue;
    const double presence = events.presence(c.floor, m.posterior.mean.head<2>());
    if (!(presence > 0.0)) continue;
    Component comp;
    comp.mean = m.posterior.mean;
    comp.cov = m.posterior.cov;
    comp.floor = c.floor;
    comp.scene = events.sceneAt(c.floor, comp.mean.head<2>());
    const Floor& floor = world.floors[c.floor];
    const double ll = fine.logLikelihood(fine_beams, Pose2::fromVector(comp.mean), *floor.field, floor.raycaster.get());
    // Laplace evidence under a flat prior, times the presence prior.
    log_weights.push_back(ll + 0.5 * logDet2Pi(comp.cov) + std::log(presence));
    best_log = std::max(best_log, log_weights.back());
    found.push_back(comp);
  }
  if (found.empty()) return result;

  // Every optimum within the ratio, heaviest first; the cap drops the lightest, and says how much.
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < found.size(); ++k)
    if (log_weights[k] >= best_log - log_ratio) order.push_back(k);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return log_weights[a] > log_weights[b]; });
  double total = 0.0;
  for (std::size_t k : order) total += std::exp(log_weights[k] - best_log);
  result.within_ratio = order.size();
  for (std::size_t r = 0; r < order.size(); ++r) {
    const double w = std::exp(log_weights[order[r]] - best_log) / total;
    if (static_cast<int>(r) >= o.max_hypotheses) {
      result.dropped_mass += w;
      continue;
    }
    Component comp = found[order[r]];
    comp.weight = w;
    result.belief.components.push_back(std::move(comp));
  }
  normalize(result.belief);
  return result;
}

}  // namespace da_bsp
