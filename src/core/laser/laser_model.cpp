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
  o.beams.unmapped_hit_share = 0.0;  // its map is the world: nothing there is unmapped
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
// v0: in cells), `at` reading the grid. Eight poses at a time, each lane adding its returns in order:
// each sum is the float sum one pose at a time makes, and the compiler vectorises the lanes (inlined
// into each of the clones below).
template <typename At>
[[gnu::always_inline]] inline void sumScores(const double* u0, const double* v0, std::size_t n, const double* bu,
                                             const double* bv, std::size_t n_beams, float* sums, const At& at) {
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

// Poses whose returns all fall inside the grid: no test per return. The cell's indices through int,
// which x86-64 converts in one instruction (to an unsigned type it takes a test and a branch).
DA_BSP_VECTOR_CLONES
void sumScoresInside(const LaserModel::ScoreGrid& grid, const double* u0, const double* v0, std::size_t n, const double* bu,
                     const double* bv, std::size_t n_beams, float* sums) {
  const float* values = grid.values.data();
  const std::size_t width = static_cast<std::size_t>(grid.width);
  sumScores(u0, v0, n, bu, bv, n_beams, sums, [&](double u, double v) {
    return values[static_cast<std::size_t>(static_cast<int>(v)) * width + static_cast<std::size_t>(static_cast<int>(u))];
  });
}

// Poses some of whose returns fall outside the grid, each such return scoring the grid's `outside`:
// the cell index is taken only where the return is inside, so the lanes load from the grid alone.
DA_BSP_VECTOR_CLONES
void sumScoresAtEdge(const LaserModel::ScoreGrid& grid, const double* u0, const double* v0, std::size_t n, const double* bu,
                     const double* bv, std::size_t n_beams, float* sums) {
  const float* values = grid.values.data();
  const std::size_t width = static_cast<std::size_t>(grid.width);
  const double w = grid.width, h = grid.height;
  const float outside = grid.outside;
  sumScores(u0, v0, n, bu, bv, n_beams, sums, [&](double u, double v) {
    const bool in = u >= 0.0 && v >= 0.0 && u < w && v < h;
    const std::size_t cell =
        in ? static_cast<std::size_t>(static_cast<int>(v)) * width + static_cast<std::size_t>(static_cast<int>(u)) : 0;
    return in ? values[cell] : outside;
  });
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
  // The free positions of the lattice inside the scene, the same at every yaw.
  std::vector<Eigen::Vector2d> cells;
  for (double y = lo.y(); y <= hi.y() + 1e-9; y += step)
    for (double x = lo.x(); x <= hi.x() + 1e-9; x += step) {
      const Eigen::Vector2d p(x, y);
      if (floor.map->isFree(p) && s.region.contains(p)) cells.push_back(p);
    }
  const std::size_t n_cells = cells.size();
  if (n_cells == 0) return {Pose2{start.x(), start.y(), prior.mean[2]}};
  // Pose k * n_cells + i: cell i at yaw k.
  std::vector<double> scores(n_cells * static_cast<std::size_t>(n_yaw)), yaws(static_cast<std::size_t>(n_yaw));
  std::vector<double> u0(n_cells), v0(n_cells);
  // The poses whose returns all fall inside the grid (most of them: no test per return), then the
  // others: their cells in cell units, their indices into cells, and their sums.
  std::vector<double> part_u[2], part_v[2];
  std::vector<std::size_t> part[2];
  std::vector<float> part_sums[2];
  for (int q = 0; q < 2; ++q) {
    part_u[q].resize(n_cells);
    part_v[q].resize(n_cells);
    part_sums[q].resize(n_cells);
    part[q].reserve(n_cells);
  }
  std::vector<float> sums(n_cells);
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
    const double yaw_offset = wrapAngle(yaw - prior.mean[2]);
    yaws[static_cast<std::size_t>(k)] = wrapAngle(yaw);
    for (int q = 0; q < 2; ++q) part[q].clear();
    for (std::size_t i = 0; i < n_cells; ++i) {
      u0[i] = (cells[i].x() - grid.origin.x()) * inv_res;
      v0[i] = (cells[i].y() - grid.origin.y()) * inv_res;
      const int q = u0[i] + u_lo >= 0.0 && v0[i] + v_lo >= 0.0 && u0[i] + u_hi < grid.width && v0[i] + v_hi < grid.height ? 0 : 1;
      part_u[q][part[q].size()] = u0[i];
      part_v[q][part[q].size()] = v0[i];
      part[q].push_back(i);
    }
    sumScoresInside(grid, part_u[0].data(), part_v[0].data(), part[0].size(), bu.data(), bv.data(), n_beams, part_sums[0].data());
    sumScoresAtEdge(grid, part_u[1].data(), part_v[1].data(), part[1].size(), bu.data(), bv.data(), n_beams, part_sums[1].data());
    for (int q = 0; q < 2; ++q)
      for (std::size_t j = 0; j < part[q].size(); ++j) sums[part[q][j]] = part_sums[q][j];
    double* score = scores.data() + static_cast<std::size_t>(k) * n_cells;
    for (std::size_t i = 0; i < n_cells; ++i) {
      // Scaled to the full (tempered) beam count, so the prior weighs as it will in the match.
      const Eigen::Vector2d& p = cells[i];
      const Eigen::Vector3d d(p.x() - prior.mean[0], p.y() - prior.mean[1], yaw_offset);
      score[i] = scale * sums[i] - 0.5 * d.dot(info * d);
    }
  }
  // The best first, greedily kept when 1 m or 0.5 rad from those kept: `count` passes, each taking
  // the best pose (the earliest of equals) away from those kept, which is what walking the poses
  // sorted best first would keep.
  const auto pose = [&](std::size_t at) {
    const Eigen::Vector2d& p = cells[at % n_cells];
    return Pose2{p.x(), p.y(), yaws[at / n_cells]};
  };
  std::vector<Pose2> out;
  while (static_cast<int>(out.size()) < count) {
    std::size_t best = scores.size();
    double best_score = -std::numeric_limits<double>::infinity();
    for (std::size_t at = 0; at < scores.size(); ++at) {
      if (!(scores[at] > best_score)) continue;
      const Pose2 c = pose(at);
      if (std::any_of(out.begin(), out.end(), [&](const Pose2& q) { return samePlace(q, c, {1.0, 0.5}); })) continue;
      best = at;
      best_score = scores[at];
    }
    if (best == scores.size()) break;
    out.push_back(pose(best));
  }
  if (out.empty()) out.push_back(Pose2{start.x(), start.y(), prior.mean[2]});
  return out;
}

bool LaserLikelihood::matchFromMean(const Gaussian& prior, int scene) const {
  const double spread = std::sqrt(std::max(prior.cov(0, 0), prior.cov(1, 1)));
  return model_.world().scenes.at(scene).region.contains(prior.mean.head<2>()) && spread <= model_.options().match_basin;
}

bool LaserLikelihood::samePosterior(const LocalPosterior& a, const LocalPosterior& b) const {
  const LaserModelOptions& o = model_.options();
  return samePlace(a.posterior.mean, b.posterior.mean, {o.search_step, 2.0 * o.search_yaw_step});
}

LocalPosterior LaserLikelihood::solveFrom(const Gaussian& prior, int scene, const Pose2& start,
                                          const std::vector<LocalPosterior>& found) const {
  const World& world = model_.world();
  const Scene& s = world.scenes.at(scene);
  const Floor& floor = world.floors[s.floor];
  const LaserModelOptions& o = model_.options();
  Solved* done = nullptr;
  for (Solved& d : solved_) {
    if (d.floor != s.floor || d.prior.mean != prior.mean || d.prior.cov != prior.cov) continue;
    if (samePlace(d.local.posterior.mean, start.vector(), {o.search_step, 2.0 * o.search_yaw_step})) {
      done = &d;
      break;
    }
  }
  if (!done) {
    LocalPosterior out;
    const ScanMatch m = model_.matcher().match(beams_, *floor.field, prior, start);
    out.status = m.status;
    if (!out.usable()) return out;
    out.posterior = m.posterior;
    solved_.push_back({prior, s.floor, out, false});
    done = &solved_.back();
  }
  const bool duplicate =
      std::any_of(found.begin(), found.end(), [&](const LocalPosterior& f) { return samePosterior(f, done->local); });
  if (!done->bounded && !duplicate) {
    LocalPosterior& local = done->local;
    const BeamModel& bm = model_.beamModel();
    // The returns' hit parts alone bound it: the see-through check only moves a return towards a
    // random reading, below its hit part, and a repeated return takes at least its random part away
    // (which bounds nothing without a random part). Without the check, or such a bound: exactly.
    const bool check = floor.raycaster && bm.options().see_through_margin > 0.0;
    if (check && (repeated_.points.empty() || std::isfinite(bm.logRandom()))) {
      const Pose2 x{local.posterior.mean[0], local.posterior.mean[1], local.posterior.mean[2]};
      local.log_likelihood = bm.logLikelihood(beams_, x, *floor.field);
      if (!repeated_.points.empty())
        local.log_likelihood -=
            bm.tempering(beams_.points.size()) * static_cast<double>(repeated_.points.size()) * bm.logRandom();
      local.bound_only = true;
    } else {
      local.log_likelihood = logLikelihood(local.posterior.mean, scene);
    }
    done->bounded = true;
  }
  return done->local;
}

void LaserLikelihood::score(int scene, LocalPosterior* local) const {
  if (!local->bound_only) return;
  local->log_likelihood = logLikelihood(local->posterior.mean, scene);
  local->bound_only = false;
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
    LocalPosterior local = solveFrom(prior, scene, start, out);
    if (!local.usable()) continue;
    // Two starts that converge to one optimum are one hypothesis.
    const bool seen = std::any_of(out.begin(), out.end(), [&](const LocalPosterior& o) { return samePosterior(o, local); });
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
  score(scene, local);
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
    g.outside = static_cast<float>(std::max(beam_model_.logBeam(floor.field->maxDistance()), beam_model_.logUnmapped()));
    g.values.resize(static_cast<std::size_t>(g.width) * g.height);
    for (int cy = 0; cy < g.height; ++cy)
      for (int cx = 0; cx < g.width; ++cx) {
        const Eigen::Vector2d c = floor.map->centerOf(cx, cy);
        g.values[static_cast<std::size_t>(cy) * g.width + cx] =
            static_cast<float>(beam_model_.logEndpoint(floor.field->atCell(cx, cy), c.x(), c.y(), *floor.field));
      }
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
