#include "da_bsp_planner/core/laser/laser_model.h"

#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "da_bsp_planner/core/common/same_place.h"
#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/common/state_space.h"
#include "da_bsp_planner/core/common/validation.h"
#include "da_bsp_planner/core/common/vector_clones.h"
#include "da_bsp_planner/core/laser/loose_direction.h"

namespace da_bsp {

void LaserModelOptions::validate() const {
  beams.validate();
  matcher.validate();
  requireNonNegative("global_effective_beams", global_effective_beams);
  requirePositive("match_basin", match_basin);
  requirePositive("search_step", search_step);
  requirePositive("search_yaw_step", search_yaw_step);
  requirePositive("local_search_extent", local_search_extent);
  requireAtLeast("local_search_beams", local_search_beams, 1);
  requireAtLeast("max_search_poses", max_search_poses, 1);
  requireAtLeast("search_starts", search_starts, 1);
  requireNonNegative("range_noise", range_noise);
  requireNonNegative("min_clearance", min_clearance);
}

LaserModelOptions simulatedLaserOptions() {
  LaserModelOptions o;
  o.beams.effective_beams = 0.0;
  o.global_effective_beams = 0.0;
  o.beams.see_through_tolerance = 0.05;
  return o;
}

LaserLikelihood::LaserLikelihood(const LaserModel& model, const LaserScan& scan) : model_(model) {
  error_ = checkScan(scan);
  if (!error_.empty()) return;
  beams_ = extractBeams(scan, model.baseToLaser(), model.options().beams.max_beams);
  search_beams_ = extractBeams(scan, model.baseToLaser(), static_cast<std::size_t>(model.options().local_search_beams));
}

double LaserLikelihood::logLikelihood(const Eigen::VectorXd& x, int scene) const {
  const Floor& floor = model_.world().floors[model_.world().scenes.at(scene).floor];
  return model_.beamModel().logLikelihood(beams_, Pose2{x[0], x[1], x[2]}, *floor.field, floor.raycaster.get());
}

double LaserLikelihood::repeatedLogLikelihood(const Eigen::VectorXd& x, int scene) const {
  if (repeated_.points.empty()) return 0.0;
  const Floor& floor = model_.world().floors[model_.world().scenes.at(scene).floor];
  const BeamModel& bm = model_.beamModel();
  // logLikelihood tempers by the subset's size; the whole scan's tempering applies to its part.
  const double rescale = bm.tempering(beams_.points.size()) / bm.tempering(repeated_.points.size());
  return rescale * bm.logLikelihood(repeated_, Pose2{x[0], x[1], x[2]}, *floor.field, floor.raycaster.get());
}

void LaserLikelihood::setRepeated(const std::vector<bool>& repeated) {
  if (repeated.size() != beams_.points.size())
    throw std::invalid_argument("setRepeated: " + std::to_string(repeated.size()) + " flags for " +
                                std::to_string(beams_.points.size()) + " returns");
  repeated_ = BeamSet();
  repeated_.origin = beams_.origin;
  for (std::size_t k = 0; k < repeated.size(); ++k)
    if (repeated[k]) repeated_.points.push_back(beams_.points[k]);
}

namespace {

// The score grid summed over the returns (bu, bv: in cells from the pose) from each of n poses (u0,
// v0: in cells) whose returns all fall inside it. Eight poses at a time, each lane adding its returns
// in order: each sum is the float sum one pose at a time makes, and the compiler vectorises the lanes.
DA_BSP_VECTOR_CLONES
void sumScoresInside(const LaserModel::ScoreGrid& grid, const double* u0, const double* v0, std::size_t n, const double* bu,
                     const double* bv, std::size_t n_beams, float* sums) {
  const float* values = grid.values.data();
  const std::size_t width = static_cast<std::size_t>(grid.width);
  // The cell's indices through int, which x86-64 converts in one instruction (to an unsigned type it
  // takes a test and a branch).
  auto at = [&](double u, double v) {
    return values[static_cast<std::size_t>(static_cast<int>(v)) * width + static_cast<std::size_t>(static_cast<int>(u))];
  };
  constexpr std::size_t kLanes = 8;
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    float lane[kLanes] = {};
    for (std::size_t b = 0; b < n_beams; ++b)
      for (std::size_t j = 0; j < kLanes; ++j) lane[j] += at(u0[i + j] + bu[b], v0[i + j] + bv[b]);
    std::copy(lane, lane + kLanes, sums + i);
  }
  for (; i < n; ++i) {
    float sum = 0.0f;
    for (std::size_t b = 0; b < n_beams; ++b) sum += at(u0[i] + bu[b], v0[i] + bv[b]);
    sums[i] = sum;
  }
}

}  // namespace

std::vector<Pose2> LaserLikelihood::searchStarts(const Gaussian& prior, int scene, int count) const {
  const World& world = model_.world();
  const Scene& s = world.scenes[scene];
  const Floor& floor = world.floors[s.floor];
  const LaserModelOptions& o = model_.options();
  const Eigen::Vector2d half(o.local_search_extent * std::sqrt(prior.cov(0, 0)),
                             o.local_search_extent * std::sqrt(prior.cov(1, 1)));
  const Eigen::Vector2d lo = (prior.mean.head<2>() - half).cwiseMax(s.region.min());
  const Eigen::Vector2d hi = (prior.mean.head<2>() + half).cwiseMin(s.region.max());
  const Eigen::Vector2d start = s.region.clampToBox(prior.mean.head<2>());
  if ((hi - lo).minCoeff() < 0.0) return {Pose2{start.x(), start.y(), prior.mean[2]}};  // the gate misses the scene
  const double yaw_half = std::min(M_PI, o.local_search_extent * std::sqrt(prior.cov(2, 2)));
  const int n_yaw = 1 + 2 * static_cast<int>(yaw_half / o.search_yaw_step);
  double step = o.search_step;
  auto poses = [&](double st) { return (1.0 + (hi.x() - lo.x()) / st) * (1.0 + (hi.y() - lo.y()) / st) * n_yaw; };
  while (poses(step) > o.max_search_poses) step *= 1.5;

  const BeamModel& bm = model_.beamModel();
  const Eigen::Matrix3d info = Eigen::Matrix3d(prior.cov).inverse();
  const double scale = bm.tempering(beams_.points.size()) * static_cast<double>(beams_.points.size()) /
                       static_cast<double>(std::max<std::size_t>(1, search_beams_.points.size()));
  const LaserModel::ScoreGrid& grid = model_.scoreGrid(s.floor);
  const double inv_res = 1.0 / grid.resolution;
  const std::size_t n_beams = search_beams_.points.size();
  std::vector<double> bu(n_beams), bv(n_beams);  // the returns at one yaw, in cells from the pose
  struct Scored {
    Pose2 pose;
    double score;
  };
  // The free positions of the lattice inside the scene, the same at every yaw.
  std::vector<Eigen::Vector2d> cells;
  for (double y = lo.y(); y <= hi.y() + 1e-9; y += step)
    for (double x = lo.x(); x <= hi.x() + 1e-9; x += step) {
      const Eigen::Vector2d p(x, y);
      if (floor.map->isFree(p) && s.region.contains(p)) cells.push_back(p);
    }
  std::vector<Scored> scored;
  scored.reserve(cells.size() * static_cast<std::size_t>(n_yaw));
  std::vector<double> u0(cells.size()), v0(cells.size()), inside_u(cells.size()), inside_v(cells.size());
  std::vector<float> inside_sums(cells.size());
  std::vector<std::size_t> inside;  // indices into cells
  inside.reserve(cells.size());
  for (int k = 0; k < n_yaw; ++k) {
    const double yaw = prior.mean[2] + (n_yaw == 1 ? 0.0 : -yaw_half + 2.0 * yaw_half * k / (n_yaw - 1));
    const double c = std::cos(yaw), sn = std::sin(yaw);
    double u_lo = 0.0, u_hi = 0.0, v_lo = 0.0, v_hi = 0.0;  // the returns' extent, in cells from the pose
    for (std::size_t b = 0; b < n_beams; ++b) {
      const Eigen::Vector2d& p = search_beams_.points[b];
      bu[b] = (c * p.x() - sn * p.y()) * inv_res;
      bv[b] = (sn * p.x() + c * p.y()) * inv_res;
      u_lo = std::min(u_lo, bu[b]);
      u_hi = std::max(u_hi, bu[b]);
      v_lo = std::min(v_lo, bv[b]);
      v_hi = std::max(v_hi, bv[b]);
    }
    const double yaw_offset = wrapAngle(yaw - prior.mean[2]), wrapped = wrapAngle(yaw);
    // Every return inside the grid (most poses): no test per return, and many poses at once.
    inside.clear();
    for (std::size_t i = 0; i < cells.size(); ++i) {
      u0[i] = (cells[i].x() - grid.origin.x()) * inv_res;
      v0[i] = (cells[i].y() - grid.origin.y()) * inv_res;
      if (u0[i] + u_lo >= 0.0 && v0[i] + v_lo >= 0.0 && u0[i] + u_hi < grid.width && v0[i] + v_hi < grid.height) {
        inside_u[inside.size()] = u0[i];
        inside_v[inside.size()] = v0[i];
        inside.push_back(i);
      }
    }
    sumScoresInside(grid, inside_u.data(), inside_v.data(), inside.size(), bu.data(), bv.data(), n_beams, inside_sums.data());
    for (std::size_t j = 0, i = 0; i < cells.size(); ++i) {
      float sum = 0.0f;
      if (j < inside.size() && inside[j] == i) {
        sum = inside_sums[j++];
      } else {
        for (std::size_t b = 0; b < n_beams; ++b) {
          const double u = u0[i] + bu[b], v = v0[i] + bv[b];
          sum += u >= 0.0 && v >= 0.0 && u < grid.width && v < grid.height
                     ? grid.values[static_cast<std::size_t>(static_cast<int>(v)) * grid.width +
                                   static_cast<std::size_t>(static_cast<int>(u))]
                     : grid.outside;
        }
      }
      // Scaled to the full (tempered) beam count, so the prior weighs as it will in the match.
      const Eigen::Vector2d& p = cells[i];
      const Eigen::Vector3d d(p.x() - prior.mean[0], p.y() - prior.mean[1], yaw_offset);
      scored.push_back({{p.x(), p.y(), wrapped}, scale * sum - 0.5 * d.dot(info * d)});
    }
  }
  if (scored.empty()) return {Pose2{start.x(), start.y(), prior.mean[2]}};
  // The best first, greedily kept when 1 m or 0.5 rad from those kept: the head of the ranking is
  // selected and sorted (a few dozen per start usually suffice), the rest only if the head runs out.
  const auto higher = [](const Scored& a, const Scored& b) { return a.score > b.score; };
  const std::size_t head = std::min(scored.size(), static_cast<std::size_t>(64 * count));
  const auto head_end = scored.begin() + static_cast<std::ptrdiff_t>(head);
  std::nth_element(scored.begin(), head_end - 1, scored.end(), higher);
  std::sort(scored.begin(), head_end, higher);
  std::vector<Pose2> out;
  for (std::size_t i = 0; i < scored.size() && static_cast<int>(out.size()) < count; ++i) {
    if (i == head) std::sort(scored.begin() + static_cast<std::ptrdiff_t>(head), scored.end(), higher);
    const Scored& c = scored[i];
    const bool near = std::any_of(out.begin(), out.end(), [&](const Pose2& q) { return samePlace(q, c.pose, {1.0, 0.5}); });
    if (!near) out.push_back(c.pose);
  }
  return out;
}

bool LaserLikelihood::matchFromMean(const Gaussian& prior, int scene) const {
  const double spread = std::sqrt(std::max(prior.cov(0, 0), prior.cov(1, 1)));
  return model_.world().scenes.at(scene).region.contains(prior.mean.head<2>()) && spread <= model_.options().match_basin;
}

LocalPosterior LaserLikelihood::solveFrom(const Gaussian& prior, int scene, const Pose2& start) const {
  LocalPosterior out;
  const World& world = model_.world();
  const Scene& s = world.scenes.at(scene);
  const Floor& floor = world.floors[s.floor];
  const LaserModelOptions& o = model_.options();
  for (const Solved& done : solved_) {
    if (done.floor != s.floor || done.prior.mean != prior.mean || done.prior.cov != prior.cov) continue;
    const Eigen::VectorXd& m = done.local.posterior.mean;
    if (samePlace(m, start.vector(), {o.search_step, 2.0 * o.search_yaw_step})) return done.local;
  }
  const ScanMatch m = model_.matcher().match(beams_, *floor.field, prior, start);
  out.status = m.status;
  if (!out.usable()) return out;
  out.posterior = m.posterior;
  out.log_likelihood = logLikelihood(out.posterior.mean, scene);
  solved_.push_back({prior, s.floor, out});
  return out;
}

LocalPosterior LaserLikelihood::solve(const Gaussian& prior, int scene) const {
  if (!error_.empty() || prior.mean.size() != 3) return LocalPosterior();  // kNoInformation
  // A plain scan match from the mean, when the mean is in this scene and the component is tight
  // enough for the match's basin; otherwise the search finds where in the scene to start.
  const Pose2 start =
      matchFromMean(prior, scene) ? Pose2{prior.mean[0], prior.mean[1], prior.mean[2]} : searchStarts(prior, scene, 1).front();
  return solveFrom(prior, scene, start);
}

std::vector<LocalPosterior> LaserLikelihood::solveAll(const Gaussian& prior, int scene) const {
  if (!error_.empty() || prior.mean.size() != 3) return {LocalPosterior()};
  if (matchFromMean(prior, scene)) return {solve(prior, scene)};
  std::vector<LocalPosterior> out;
  for (const Pose2& start : searchStarts(prior, scene, model_.options().search_starts)) {
    LocalPosterior local = solveFrom(prior, scene, start);
    if (!local.usable()) continue;
    // Two starts that converge to one optimum are one hypothesis.
    const bool seen = std::any_of(out.begin(), out.end(), [&](const LocalPosterior& o) {
      return samePlace(o.posterior.mean, local.posterior.mean,
                       {model_.options().search_step, 2.0 * model_.options().search_yaw_step});
    });
    if (!seen) out.push_back(std::move(local));
  }
  if (out.empty()) out.push_back(LocalPosterior());
  return out;
}

void LaserLikelihood::refine(const Gaussian& prior, int scene, LocalPosterior* local) const {
  // A degenerate match (the scan leaves a direction looser than degenerate_sigma: a corridor's axis)
  // has a near-flat likelihood along that direction, where Laplace's spread is the inverse curvature
  // of the matcher's robust cost at one point, which moves with which returns are inliers there
  // (copies of one corridor place 7 cm apart: 0.105 m against 0.452 m along the axis, 1.5 nats).
  // Along the loosest direction, the beam model times the prior is summed over a line of poses in
  // half sigmas out to 3 of the prior's sigmas there, as the global search does along a plateau.
  if (local->status != SolveStatus::kDegenerate) return;
  const Eigen::Matrix3d cov = local->posterior.cov;
  const StateSpace se2 = StateSpace::se2();
  const Floor& floor = model_.world().floors[model_.world().scenes.at(scene).floor];
  auto score = [&](const Eigen::Vector3d& x) { return logLikelihood(x, scene) + logDensity(prior, x, se2); };
  const Eigen::Vector3d mean = local->posterior.mean;
  const double peak = local->log_likelihood + logDensity(prior, mean, se2);
  const LooseProfile p =
      profileAlongLoosest(score, mean, cov, peak, prior.cov, LooseSteps{0.5 * floor.map->resolution(), 1000, 0.5});
  local->log_evidence = peak + 0.5 * logDet2Pi(cov) + p.log_correction;
  local->posterior.mean = p.mean;
  local->posterior.mean[2] = wrapAngle(local->posterior.mean[2]);
  local->posterior.cov = p.cov;
}

LaserModel::LaserModel(const World& world, const Pose2& base_to_laser, LaserScan layout, LaserModelOptions options)
    : world_(world),
      base_to_laser_(base_to_laser),
      layout_(std::move(layout)),
      options_(options),
      beam_model_(options.beams),
      matcher_(beam_model_, options.matcher) {
  options_.validate();
  const std::string why = checkScan(layout_);
  if (!why.empty()) throw std::invalid_argument("laser layout: " + why);
  for (const Floor& floor : world_.floors) {
    ScoreGrid g;
    g.origin = floor.map->origin();
    g.resolution = floor.map->resolution();
    g.width = floor.map->width();
    g.height = floor.map->height();
    g.outside = static_cast<float>(beam_model_.logBeam(floor.field->maxDistance()));
    g.values.resize(static_cast<std::size_t>(g.width) * g.height);
    for (int cy = 0; cy < g.height; ++cy)
      for (int cx = 0; cx < g.width; ++cx)
        g.values[static_cast<std::size_t>(cy) * g.width + cx] =
            static_cast<float>(beam_model_.logBeam(floor.field->atCell(cx, cy)));
    score_grids_.push_back(std::move(g));
  }
}

std::unique_ptr<LaserLikelihood> LaserModel::bind(const LaserScan& scan) const {
  return std::make_unique<LaserLikelihood>(*this, scan);
}

LaserScan LaserModel::expectedScan(const Pose2& x, int floor) const {
  LaserScan scan = layout_;
  scan.ranges = world_.floors.at(floor).raycaster->castScan(x, base_to_laser_, layout_);
  return scan;
}

bool LaserModel::admissible(const Eigen::VectorXd& x, int floor) const {
  if (floor < 0 || floor >= static_cast<int>(world_.floors.size()) || !x.allFinite()) return false;
  const Floor& f = world_.floors[floor];
  const Eigen::Vector2i c = f.map->cellOf(Eigen::Vector2d(x[0], x[1]));
  return f.map->contains(c.x(), c.y()) && f.map->at(c.x(), c.y()) == Cell::kFree &&
         f.field->atCell(c.x(), c.y()) >= options_.min_clearance;
}

std::unique_ptr<ObservationLikelihood> LaserModel::simulate(const Eigen::VectorXd& x, int scene, std::mt19937_64& rng) const {
  LaserScan scan = expectedScan(Pose2{x[0], x[1], x[2]}, world_.scenes.at(scene).floor);
  std::normal_distribution<double> noise(0.0, options_.range_noise);
  for (float& r : scan.ranges)
    if (std::isfinite(r)) r = static_cast<float>(std::max(scan.range_min, r + noise(rng)));
  return bind(scan);
}

bool LaserModel::isFor(const Pose2& m, const LaserScan& l) const {
  return samePlace(base_to_laser_, m, {1e-3, 1e-3}) && layout_.ranges.size() == l.ranges.size() &&
         layout_.angle_min == l.angle_min && layout_.angle_increment == l.angle_increment && layout_.range_min == l.range_min &&
         layout_.range_max == l.range_max;
}

}  // namespace da_bsp
