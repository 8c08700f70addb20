#include "da_bsp_planner/core/laser/global_search.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <unordered_map>

#include "da_bsp_planner/core/common/same_place.h"
#include "da_bsp_planner/core/common/validation.h"
#include "da_bsp_planner/core/laser/bucket_queue.h"
#include "da_bsp_planner/core/laser/loose_direction.h"

namespace da_bsp {

void GlobalSearchOptions::validate() const {
  requirePositive("global_evidence_ratio", global_evidence_ratio);
  if (!(global_evidence_ratio >= 1.0)) throw std::invalid_argument("global_evidence_ratio must be at least 1");
  requireAtLeast("global_hypotheses", global_hypotheses, 1);
  requirePositive("search_resolution", search_resolution);
  requirePositive("global_search_sigma", global_search_sigma);
  requireAtLeast("global_search_beams", global_search_beams, 3);
  requireAtLeast("max_levels", max_levels, 0);
  if (max_levels > 12) throw std::invalid_argument("max_levels must be at most 12");
  requireAtLeast("max_search_nodes", max_search_nodes, 1);
  requireAtLeast("max_refine", max_refine, 1);
  requireAtLeast("threads", threads, 1);
  requirePositive("min_separation", min_separation);
  requirePositive("min_separation_yaw", min_separation_yaw);
  requirePositive("prior_sigma_xy", prior_sigma_xy);
  requirePositive("prior_sigma_yaw", prior_sigma_yaw);
}

namespace {
constexpr float kImpossible = -std::numeric_limits<float>::infinity();
}  // namespace

// Per floor: the lattice's cells, and per level h the block maxima (blocks of 2^h x 2^h cells starting
// at the cell) of the per-return score and of the log presence prior.
struct GlobalSearcher::FloorGrids {
  int width = 0, height = 0, levels = 0;
  // The score grids reach `pad` cells beyond the lattice on every side, so that a return's block
  // (which may start off the lattice and still reach into it) is read without a bounds check.
  int pad = 0, stride = 0;
  Eigen::Vector2d origin;
  float outside = 0.0f;  // a return's score off the map (no obstacle within the field's cap)
  std::vector<std::vector<float>> score, presence;
  std::vector<float> low;  // per return, a lower bound of its score anywhere in the cell (finest level)

  std::size_t scoreIndex(int i, int j) const { return static_cast<std::size_t>(j + pad) * stride + (i + pad); }
  float scoreAt(int h, int i, int j) const {
    const bool in = i >= -pad && j >= -pad && i < width + pad && j < height + pad;
    return in ? score[h][scoreIndex(i, j)] : outside;
  }
  float presenceAt(int h, int i, int j) const {
    return (i >= 0 && j >= 0 && i < width && j < height) ? presence[h][static_cast<std::size_t>(j) * width + i] : kImpossible;
  }
};

namespace {
// Per lattice cell (width x height of `res` from `origin`): whether a point within `slack` of its
// centre may lie on a cell the map never saw (unknown, or off the map), where a return scores at
// least the beam model's logUnmapped(). The lattice cells that touch such a cell, grown by slack.
std::vector<std::uint8_t> unmappedNear(const OccupancyMap& map, const Eigen::Vector2d& origin, double res, int width, int height,
                                       double slack) {
  std::vector<std::uint8_t> touch(static_cast<std::size_t>(width) * height, 0);
  const auto index = [&](double v, double o, int n) { return std::clamp(static_cast<int>(std::floor((v - o) / res)), 0, n - 1); };
  const double m = map.resolution();
  for (int cy = 0; cy < map.height(); ++cy)
    for (int cx = 0; cx < map.width(); ++cx) {
      if (map.at(cx, cy) != Cell::kUnknown) continue;
      const Eigen::Vector2d lo = map.origin() + m * Eigen::Vector2d(cx, cy);
      const int i1 = index(lo.x() + m, origin.x(), width), j1 = index(lo.y() + m, origin.y(), height);
      for (int j = index(lo.y(), origin.y(), height); j <= j1; ++j)
        for (int i = index(lo.x(), origin.x(), width); i <= i1; ++i) touch[static_cast<std::size_t>(j) * width + i] = 1;
    }
  // Lattice cells that reach beyond the map: off it is unmapped too.
  const Eigen::Vector2d end = map.maxCorner();
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      if (origin.x() + res * (i + 1) > end.x() || origin.y() + res * (j + 1) > end.y() ||
          origin.x() + res * i < map.origin().x() || origin.y() + res * j < map.origin().y())
        touch[static_cast<std::size_t>(j) * width + i] = 1;
  // Grown by k cells (a square holds the disc of radius slack), rows then columns.
  const int k = static_cast<int>(std::ceil(slack / res));
  std::vector<std::uint8_t> rows(touch.size(), 0), out(touch.size(), 0);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      if (touch[static_cast<std::size_t>(j) * width + i])
        for (int q = std::max(0, i - k); q <= std::min(width - 1, i + k); ++q) rows[static_cast<std::size_t>(j) * width + q] = 1;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      if (rows[static_cast<std::size_t>(j) * width + i])
        for (int q = std::max(0, j - k); q <= std::min(height - 1, j + k); ++q) out[static_cast<std::size_t>(q) * width + i] = 1;
  return out;
}

std::unique_ptr<LaserModel> globallyTempered(const LaserModel& model) {
  LaserModelOptions o = model.options();
  if (o.global_effective_beams == o.beams.effective_beams) return nullptr;
  o.beams.effective_beams = o.global_effective_beams;
  return std::make_unique<LaserModel>(model.world(), model.baseToLaser(), model.layout(), o);
}
}  // namespace

GlobalSearcher::GlobalSearcher(const LaserModel& model, const SceneEvents& events, GlobalSearchOptions options)
    : source_(model),
      tempered_(globallyTempered(model)),
      model_(tempered_ ? *tempered_ : model),
      events_(events),
      options_(options) {
  options_.validate();
  BeamModelOptions bo = model_.beamModel().options();
  bo.sigma_hit = options_.global_search_sigma;
  const BeamModel scorer(bo);
  const double res = options_.search_resolution;
  reach_ = std::max(model_.beamModel().options().laser_range_max, model_.layout().range_max);
  const double min_presence = events.options().unknown_prior;
  peak_ = static_cast<float>(scorer.logBeam(0.0));
  // sqrt(2)/2 cells for the pose's position, half a cell for half a yaw step at the longest return
  // (search() spaces the yaws so), sqrt(2)/2 for the return's own cell.
  const double slack = (std::sqrt(2.0) + 0.5) * res;
  const World& world = model.world();
  for (std::size_t f = 0; f < world.floors.size(); ++f) {
    const Floor& floor = world.floors[f];
    auto g = std::make_unique<FloorGrids>();
    g->origin = floor.map->minCorner();
    const Eigen::Vector2d size = floor.map->maxCorner() - floor.map->minCorner();
    g->width = std::max(1, static_cast<int>(std::ceil(size.x() / res)));
    g->height = std::max(1, static_cast<int>(std::ceil(size.y() / res)));
    int levels = 0;
    while (levels < options_.max_levels && (1 << levels) < std::max(g->width, g->height)) ++levels;
    g->levels = levels + 1;
    g->outside = static_cast<float>(std::max(scorer.logBeam(floor.field->maxDistance()), scorer.logUnmapped()));
    g->pad = (1 << levels) + static_cast<int>(std::ceil(reach_ / res)) + 1;
    g->stride = g->width + 2 * g->pad;
    const std::size_t n = static_cast<std::size_t>(g->width) * g->height;
    g->score.assign(g->levels, std::vector<float>(static_cast<std::size_t>(g->stride) * (g->height + 2 * g->pad), g->outside));
    g->presence.assign(g->levels, std::vector<float>(n));
    g->low.assign(g->score[0].size(), g->outside);
    const std::vector<std::uint8_t> unmapped = unmappedNear(*floor.map, g->origin, res, g->width, g->height, slack);
    const float unmapped_score = static_cast<float>(scorer.logUnmapped());
    for (int j = 0; j < g->height; ++j)
      for (int i = 0; i < g->width; ++i) {
        const Eigen::Vector2d c = g->origin + res * Eigen::Vector2d(i + 0.5, j + 0.5);
        // An upper bound over the leaf's poses: a return lands at most `slack` from where the cell's
        // centre puts it (the pose anywhere in its cell and half a yaw step, the return anywhere in
        // its cell), and the score falls with the distance to the obstacle.
        float& score = g->score[0][g->scoreIndex(i, j)];
        score = static_cast<float>(scorer.logBeam(std::max(0.0, floor.field->bilinear(c.x(), c.y()) - slack)));
        if (unmapped[static_cast<std::size_t>(j) * g->width + i]) score = std::max(score, unmapped_score);
        g->low[g->scoreIndex(i, j)] = static_cast<float>(scorer.logBeam(floor.field->bilinear(c.x(), c.y()) + M_SQRT1_2 * res));
        const double p = events.presence(static_cast<int>(f), c);
        g->presence[0][static_cast<std::size_t>(j) * g->width + i] =
            p >= min_presence ? static_cast<float>(std::log(p)) : kImpossible;
      }
    for (int h = 1; h < g->levels; ++h) {
      const int s = 1 << (h - 1);
      for (int j = -g->pad; j < g->height + g->pad; ++j)
        for (int i = -g->pad; i < g->width + g->pad; ++i)
          g->score[h][g->scoreIndex(i, j)] = std::max({g->scoreAt(h - 1, i, j), g->scoreAt(h - 1, i + s, j),
                                                       g->scoreAt(h - 1, i, j + s), g->scoreAt(h - 1, i + s, j + s)});
      for (int j = 0; j < g->height; ++j)
        for (int i = 0; i < g->width; ++i)
          g->presence[h][static_cast<std::size_t>(j) * g->width + i] =
              std::max({g->presenceAt(h - 1, i, j), g->presenceAt(h - 1, i + s, j), g->presenceAt(h - 1, i, j + s),
                        g->presenceAt(h - 1, i + s, j + s)});
    }
    floors_.push_back(std::move(g));
  }
}

GlobalSearcher::~GlobalSearcher() = default;

namespace {

struct Node {
  std::int16_t floor, level;
  std::int32_t i, j, yaw;
  float bound;  // on the score of every lattice pose in the node (its exact score at level 0)
};

struct Leaf {
  int floor;
  Pose2 pose;
  double score;
};

// A pseudo-random number of a leaf's pose (splitmix64 of its bits).
std::uint64_t scramble(const Leaf& l) {
  std::uint64_t h = static_cast<std::uint64_t>(l.floor);
  for (const double v : {l.pose.x, l.pose.y, l.pose.yaw}) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) + 0x9e3779b97f4a7c15ULL;
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
    h ^= h >> 31;
  }
  return h;
}

// Higher score first, ties in a pseudo-random order of the pose: a total order, so that the result
// does not depend on which thread recorded a leaf first, and that favours no floor or corner when
// the refine budget cuts among ties (a building of identical floors ties often).
bool better(const Leaf& a, const Leaf& b) {
  if (a.score != b.score) return a.score > b.score;
  const std::uint64_t ha = scramble(a), hb = scramble(b);
  if (ha != hb) return ha < hb;
  return std::tie(a.floor, a.pose.x, a.pose.y, a.pose.yaw) < std::tie(b.floor, b.pose.x, b.pose.y, b.pose.yaw);
}

}  // namespace

namespace {

// The best leaf per bucket, buckets about the scan matcher's basin: a coarser one would keep a
// better-scoring neighbour from which the match does not reach the place's optimum.
constexpr double kBucket = 0.35, kBucketYaw = 0.15;
using Places = std::unordered_map<long long, Leaf>;

// One thread's share of the branch and bound.
struct Run {
  Places places;
  double best = -std::numeric_limits<double>::infinity();  // the bar: the best leaf's score so far
  long nodes = 0;
  bool complete = true;
};

}  // namespace

// One scan's search, stage by stage: the scan on the lattice (its returns, yaws and cell offsets),
// the branch and bound over it, the places ranked by the full model, the refine of each, and their
// weights.
class GlobalSearcher::Search {
 public:
  Search(const GlobalSearcher& searcher, const LaserScan& scan);
  GlobalHypotheses run();

 private:
  bool onLattice(const LaserScan& scan);
  double bound(int f, int h, int i, int j, int k, double bar) const;
  double leafScore(const Node& n) const;
  void record(const Node& n, Places& places, double& best) const;
  void branchAndBound(int t, int threads, long share, Run& out) const;
  Places searchLattice(GlobalHypotheses* result, double* best) const;
  std::vector<Leaf> rankPlaces(const Places& places, double best) const;
  double fullScore(int f, const Pose2& pose) const;
  double alongPlateau(int f, double peak, Component* comp) const;
  int near(int floor, const Eigen::VectorXd& m) const;
  double unrefinedShare(const std::vector<Leaf>& leaves, std::size_t next) const;
  void refine(const Leaf& l);
  void refineAll(const std::vector<Leaf>& leaves);
  void seedOtherFloors();
  void weigh(GlobalHypotheses* result) const;

  const GlobalSearcher& s_;
  const GlobalSearchOptions& o_;
  const World& world_;
  const BeamModel& fine_;
  std::unique_ptr<LaserLikelihood> likelihood_;
  const double res_, log_ratio_;
  // The margin below the best leaf within which a place may still win: the evidence ratio, and the
  // few nats by which the Laplace term moves a weight.
  const double margin_;
  // The scan on the lattice.
  std::vector<Eigen::Vector2d> beams_;  // the search's returns, within the grids' reach
  double temper_ = 1.0;
  int n_yaw_ = 0;
  double yaw_step_ = 0.0;
  std::vector<std::vector<std::vector<std::ptrdiff_t>>> linear_;  // per floor and yaw, each return's offset in the grids
  // The refine's places.
  Gaussian broad_;
  std::vector<Component> found_;
  std::vector<double> log_weights_;
  double best_log_ = -std::numeric_limits<double>::infinity();
  double best_leaf_refined_ = -std::numeric_limits<double>::infinity();
  std::vector<double> unrefined_;  // lattice scores of the places the refine budget left out
};

GlobalSearcher::Search::Search(const GlobalSearcher& searcher, const LaserScan& scan)
    : s_(searcher),
      o_(searcher.options_),
      world_(searcher.model_.world()),
      fine_(searcher.model_.beamModel()),
      likelihood_(searcher.model_.bind(scan)),
      res_(o_.search_resolution),
      log_ratio_(std::log(o_.global_evidence_ratio)),
      margin_(log_ratio_ + 3.0) {
  broad_.cov = Eigen::Vector3d(o_.prior_sigma_xy * o_.prior_sigma_xy, o_.prior_sigma_xy * o_.prior_sigma_xy,
                               o_.prior_sigma_yaw * o_.prior_sigma_yaw)
                   .asDiagonal();
  onLattice(scan);
}

bool GlobalSearcher::Search::onLattice(const LaserScan& scan) {
  for (const Eigen::Vector2d& p :
       extractBeams(scan, s_.model_.baseToLaser(), static_cast<std::size_t>(o_.global_search_beams)).points)
    if (p.norm() < s_.reach_) beams_.push_back(p);
  if (beams_.size() < 3) return false;
  // In golden-ratio order along the scan, so that the first returns of a bound already sample the
  // whole scan and the sum of a hopeless node stops early.
  std::vector<std::size_t> idx(beams_.size());
  for (std::size_t b = 0; b < idx.size(); ++b) idx[b] = b;
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return std::fmod(static_cast<double>(a) * phi, 1.0) < std::fmod(static_cast<double>(b) * phi, 1.0);
  });
  std::vector<Eigen::Vector2d> spread;
  for (std::size_t b : idx) spread.push_back(beams_[b]);
  beams_.swap(spread);
  temper_ = fine_.tempering(beams_.size());
  // Yaws: no return moves more than a cell between two neighbours.
  double reach = res_;
  for (const Eigen::Vector2d& p : beams_) reach = std::max(reach, p.norm());
  n_yaw_ = std::clamp(static_cast<int>(std::ceil(2.0 * M_PI * reach / res_)), 16, 4096);
  yaw_step_ = 2.0 * M_PI / n_yaw_;
  // Per yaw, each return's cell offset from the pose's cell (the pose at its cell's centre), as an
  // index into each floor's score grids.
  linear_.assign(s_.floors_.size(), std::vector<std::vector<std::ptrdiff_t>>(n_yaw_, std::vector<std::ptrdiff_t>(beams_.size())));
  for (int k = 0; k < n_yaw_; ++k) {
    const double yaw = -M_PI + k * yaw_step_, c = std::cos(yaw), s = std::sin(yaw);
    for (std::size_t b = 0; b < beams_.size(); ++b) {
      const Eigen::Vector2d& p = beams_[b];
      const Eigen::Vector2i cell(static_cast<int>(std::floor(0.5 + (c * p.x() - s * p.y()) / res_)),
                                 static_cast<int>(std::floor(0.5 + (s * p.x() + c * p.y()) / res_)));
      for (std::size_t f = 0; f < s_.floors_.size(); ++f)
        linear_[f][k][b] = static_cast<std::ptrdiff_t>(cell.y()) * s_.floors_[f]->stride + cell.x();
    }
  }
  return true;
}

// The bound of a node, or -inf as soon as it provably falls below `bar`: no return scores above
// peak_, so a partial sum that the returns left cannot lift to the bar ends the sum.
double GlobalSearcher::Search::bound(int f, int h, int i, int j, int k, double bar) const {
  const FloorGrids& g = *s_.floors_[f];
  const float prior = g.presenceAt(h, i, j);
  if (prior == kImpossible) return -std::numeric_limits<double>::infinity();
  const float* base = g.score[h].data() + g.scoreIndex(i, j);
  const std::vector<std::ptrdiff_t>& offsets = linear_[f][k];
  const std::size_t n = offsets.size();
  const double need = (bar - prior) / temper_ - 1e-3;  // the margin covers float rounding
  constexpr std::size_t kChunk = 8;
  float sum = 0.0f;
  for (std::size_t b = 0; b < n;) {
    for (const std::size_t end = std::min(n, b + kChunk); b < end; ++b) sum += base[offsets[b]];
    if (b < n && sum + static_cast<float>(n - b) * s_.peak_ < need) return -std::numeric_limits<double>::infinity();
  }
  return temper_ * sum + prior;
}

// A leaf's score at its lattice pose, from below (each return anywhere in its cell): a score that pose
// surely reaches, so the bar it sets never prunes a place that beats it (its bound covers its cell).
double GlobalSearcher::Search::leafScore(const Node& n) const {
  const FloorGrids& g = *s_.floors_[n.floor];
  const float* base = g.low.data() + g.scoreIndex(n.i, n.j);
  float sum = 0.0f;
  for (const std::ptrdiff_t d : linear_[n.floor][n.yaw]) sum += base[d];
  return temper_ * sum + g.presenceAt(0, n.i, n.j);
}

void GlobalSearcher::Search::record(const Node& n, Places& places, double& best) const {
  const FloorGrids& g = *s_.floors_[n.floor];
  const Eigen::Vector2d p = g.origin + res_ * Eigen::Vector2d(n.i + 0.5, n.j + 0.5);
  const double yaw = -M_PI + n.yaw * yaw_step_;
  const double score = leafScore(n);
  best = std::max(best, score);
  const long long key =
      ((static_cast<long long>(n.floor) * 100003 + static_cast<long long>(std::floor(p.x() / kBucket))) * 100003 +
       static_cast<long long>(std::floor(p.y() / kBucket))) *
          256 +
      static_cast<long long>((yaw + M_PI) / kBucketYaw);
  const Leaf leaf{n.floor, {p.x(), p.y(), yaw}, score};
  auto it = places.find(key);
  if (it == places.end() || better(leaf, it->second)) places[key] = leaf;
}

// Best first: the node of the highest bound is expanded next, so leaves (whose bound is their exact
// lattice score) come out best first, and when the budget ends the search the best places are in.
// Thread t takes every threads-th yaw of the top level into its own queue (the yaws near the truth's
// are shared out alike), with its own bar and its share of the node budget: nothing one thread does
// depends on when another does it, so a scan gives the same hypotheses every time (a shared bar and
// budget made them depend on the threads' timing wherever the budget ends the search).
void GlobalSearcher::Search::branchAndBound(int t, int threads, long share, Run& out) const {
  constexpr int kDepthFirstLevel = 2;  // blocks of 4 x 4 cells are searched depth first
  // The children of a node that can still beat the bar, to `keep`.
  auto expand = [&](const Node& n, auto&& keep) {
    const FloorGrids& g = *s_.floors_[n.floor];
    const int s = 1 << (n.level - 1);
    for (const Eigen::Vector2i& c :
         {Eigen::Vector2i(0, 0), Eigen::Vector2i(s, 0), Eigen::Vector2i(0, s), Eigen::Vector2i(s, s)}) {
      if (n.i + c.x() >= g.width || n.j + c.y() >= g.height) continue;
      const double bar = out.best - margin_;
      const double b = bound(n.floor, n.level - 1, n.i + c.x(), n.j + c.y(), n.yaw, bar);
      ++out.nodes;
      if (b >= bar)
        keep(Node{n.floor, static_cast<std::int16_t>(n.level - 1), n.i + c.x(), n.j + c.y(), n.yaw, static_cast<float>(b)});
    }
  };
  std::vector<Node> first;
  float highest = -std::numeric_limits<float>::infinity();
  for (std::size_t f = 0; f < s_.floors_.size(); ++f) {
    const FloorGrids& g = *s_.floors_[f];
    const int top = g.levels - 1, step = 1 << top;
    for (int j = 0; j < g.height; j += step)
      for (int i = 0; i < g.width; i += step)
        for (int k = t; k < n_yaw_; k += threads) {
          const double b = bound(static_cast<int>(f), top, i, j, k, -std::numeric_limits<double>::infinity());
          ++out.nodes;
          if (!std::isfinite(b)) continue;
          first.push_back({static_cast<std::int16_t>(f), static_cast<std::int16_t>(top), i, j, k, static_cast<float>(b)});
          highest = std::max(highest, first.back().bound);
        }
  }
  // Best first to within 0.01 nats; bounds 655 nats below the first in their exact order.
  BucketQueue<Node> open(highest, 0.01, std::size_t{1} << 16);
  for (const Node& n : first) open.push(n);
  std::vector<Node> stack;
  while (!open.empty()) {
    if (open.ceiling() < out.best - margin_) break;  // every node left is worse
    const Node n = open.top();
    if (n.bound < out.best - margin_) {  // one of its bucket's below the bar
      open.pop();
      continue;
    }
    if (out.nodes > share) {
      out.complete = false;
      break;
    }
    open.pop();
    if (n.level == 0) {
      record(n, out.places, out.best);
      continue;
    }
    if (n.level <= kDepthFirstLevel) {
      // A small block: its leaves by depth first, without the queue's cost per node.
      stack.assign(1, n);
      while (!stack.empty()) {
        const Node m = stack.back();
        stack.pop_back();
        if (m.level == 0)
          record(m, out.places, out.best);
        else
          expand(m, [&](const Node& c) { stack.push_back(c); });
      }
      continue;
    }
    expand(n, [&](const Node& c) { open.push(c); });
  }
}

// The branch and bound on o_.threads threads, their places merged; *best: the best leaf's score.
Places GlobalSearcher::Search::searchLattice(GlobalHypotheses* result, double* best) const {
  const int threads = std::max(1, o_.threads);
  const long share = (o_.max_search_nodes + threads - 1) / threads;
  std::vector<Run> runs(threads);
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
      pool.emplace_back([this, t, threads, share, &runs] { branchAndBound(t, threads, share, runs[t]); });
    branchAndBound(0, threads, share, runs[0]);
    for (std::thread& th : pool) th.join();
  }
  Places places = std::move(runs[0].places);
  *best = -std::numeric_limits<double>::infinity();
  for (int t = 0; t < threads; ++t) {
    *best = std::max(*best, runs[t].best);
    result->nodes += runs[t].nodes;
    result->complete = result->complete && runs[t].complete;
    if (t == 0) continue;
    for (const auto& [key, leaf] : runs[t].places) {
      auto it = places.find(key);
      if (it == places.end() || better(leaf, it->second)) places[key] = leaf;
    }
  }
  return places;
}

// The places ranked by the full model at their leaf's pose (the lattice's smooth model cannot see a
// return that went through an obstacle, so where floors differ by what stands in the way it ranks
// every floor's copy alike), the best `kRanked` by the lattice; then one start per matcher's basin,
// best first, so that a neighbour the lattice preferred does not hide the leaf closest to the optimum.
std::vector<Leaf> GlobalSearcher::Search::rankPlaces(const Places& places, double best) const {
  constexpr std::size_t kRanked = 4000;
  std::vector<Leaf> leaves;
  for (const auto& [key, leaf] : places)
    if (leaf.score >= best - margin_) leaves.push_back(leaf);
  std::sort(leaves.begin(), leaves.end(), better);
  if (leaves.size() > kRanked) leaves.resize(kRanked);
  for (Leaf& l : leaves) l.score = fullScore(l.floor, l.pose);
  std::sort(leaves.begin(), leaves.end(), better);
  std::vector<Leaf> distinct;
  for (const Leaf& l : leaves) {
    const bool apart = std::none_of(distinct.begin(), distinct.end(), [&](const Leaf& k) {
      return k.floor == l.floor && samePlace(k.pose.vector(), l.pose.vector(), {kBucket, kBucketYaw});
    });
    if (apart) distinct.push_back(l);
  }
  return distinct;
}

// The beam model's score of a pose on a floor, the presence prior included (-inf where it is 0).
double GlobalSearcher::Search::fullScore(int f, const Pose2& pose) const {
  const Floor& floor = world_.floors[f];
  return fine_.logLikelihood(likelihood_->beams(), pose, *floor.field, floor.raycaster.get()) +
         std::log(s_.events_.presence(f, Eigen::Vector2d(pose.x, pose.y)));
}

// A scan that leaves a direction loose (a corridor without an end in range) has no curvature there:
// Laplace would count the broad prior's 10 m as the place's extent and outweigh every well-defined
// look-alike (two_rooms, four_floors: 0.92-0.95 on a corridor against the truth's office). Along that
// direction the place's evidence and spread come from the beam model itself, summed over a line of
// poses until it falls 12 nats below the optimum (or off the free space): returns the correction to
// the Laplace evidence, and moves `comp`'s mean and variance along the line to the profile's.
double GlobalSearcher::Search::alongPlateau(int f, double peak, Component* comp) const {
  // Steps of half a cell, or of reach / 100 along a long line, so that a corridor of tens of metres
  // costs at most 200 evaluations.
  const Eigen::Matrix3d cov = comp->cov;
  const LooseProfile p = profileAlongLoosest([&](const Eigen::Vector3d& x) { return fullScore(f, Pose2::fromVector(x)); },
                                             comp->mean, cov, peak, cov, LooseSteps{0.5 * res_, 100, 0.0});
  comp->mean = p.mean;
  comp->cov = p.cov;
  return p.log_correction;
}

// The optimum already found within min_separation of m, if any.
int GlobalSearcher::Search::near(int floor, const Eigen::VectorXd& m) const {
  for (std::size_t k = 0; k < found_.size(); ++k)
    if (found_[k].floor == floor && samePlace(found_[k].mean, m, {o_.min_separation, o_.min_separation_yaw}))
      return static_cast<int>(k);
  return -1;
}

// The share of the mass that the places from `next` on would hold, at their unrefined scores (an
// underestimate: a refine only raises a place).
double GlobalSearcher::Search::unrefinedShare(const std::vector<Leaf>& leaves, std::size_t next) const {
  if (found_.empty()) return 1.0;
  double kept = 0.0, left = 0.0;
  for (double w : log_weights_)
    if (w >= best_log_ - log_ratio_) kept += std::exp(w - best_log_);
  for (std::size_t k = next; k < leaves.size(); ++k)
    if (leaves[k].score - best_leaf_refined_ >= -log_ratio_) left += std::exp(leaves[k].score - best_leaf_refined_);
  return left / (kept + left);
}

// Ceres from a leaf; its Laplace evidence weighs the place. The matcher's cost is a smooth surrogate
// of the beam model (no ray casting): where the scan leaves a direction loose (a corridor) it can
// slide off the model's optimum, so the place's pose is the better of the optimum and the leaf by the
// model itself (four_floors: a refine 7 cm along a corridor lost 19 nats).
void GlobalSearcher::Search::refine(const Leaf& l) {
  broad_.mean = l.pose.vector();
  const ScanMatch m = s_.model_.matcher().match(likelihood_->beams(), *world_.floors[l.floor].field, broad_, l.pose);
  if (m.status == SolveStatus::kFailed || m.status == SolveStatus::kNoInformation) return;
  Component comp;
  comp.mean = m.posterior.mean;
  comp.cov = m.posterior.cov;
  comp.floor = l.floor;
  double score = fullScore(l.floor, Pose2::fromVector(comp.mean));
  const bool at_leaf = !(score >= l.score);
  if (at_leaf) {
    comp.mean = l.pose.vector();
    score = l.score;
  }
  if (!std::isfinite(score)) return;  // no presence there
  // Laplace evidence under a flat prior, times the presence prior.
  double log_w = score + 0.5 * logDet2Pi(comp.cov);
  // A leaf is a lattice pose, within half a cell and half a yaw step of the place's optimum: its
  // spread covers that (the next scan's match would otherwise pay for the offset in its prior term).
  if (at_leaf) comp.cov += Eigen::Vector3d(res_ * res_, res_ * res_, yaw_step_ * yaw_step_).asDiagonal() * (1.0 / 12.0);
  if (m.status == SolveStatus::kDegenerate) log_w += alongPlateau(l.floor, score, &comp);
  comp.scene = s_.events_.sceneAt(l.floor, comp.mean.head<2>());
  // One place, one hypothesis: the better of two optima closer than min_separation.
  const int k = near(l.floor, comp.mean);
  if (k >= 0 && log_weights_[k] >= log_w) return;
  if (k >= 0) {
    found_[k] = comp;
    log_weights_[k] = log_w;
  } else {
    found_.push_back(comp);
    log_weights_.push_back(log_w);
  }
  if (log_w > best_log_) {
    best_log_ = log_w;
    best_leaf_refined_ = l.score;
  }
}

// The refine budget: max_refine places, and more, in batches up to four times that, while the places
// left would hold more than 1% of the mass (a building aliased in many places).
void GlobalSearcher::Search::refineAll(const std::vector<Leaf>& leaves) {
  constexpr int kBatch = 32;
  int refined = 0, budget = o_.max_refine;
  for (std::size_t index = 0; index < leaves.size(); ++index) {
    const Leaf& l = leaves[index];
    // A start beside an optimum already found converges to it: not worth a refine.
    const bool known = std::any_of(found_.begin(), found_.end(), [&](const Component& c) {
      return c.floor == l.floor && samePlace(c.mean, l.pose.vector(), {kBucket, kBucketYaw});
    });
    if (known) continue;
    if (refined >= budget && budget < 4 * o_.max_refine && unrefinedShare(leaves, index) > 0.01) budget += kBatch;
    if (refined >= budget) {
      unrefined_.push_back(l.score);
      continue;
    }
    ++refined;
    refine(l);
  }
}

// Identical floors are the commonest aliasing, and the lattice's best leaf on one copy can lie outside
// the matcher's basin where another copy's does not (four_floors: the truth's floor missing, weight 1
// on its copy): each optimum within the ratio seeds the same pose on every other floor that scores it
// within the ratio (refine keeps the better of it and an optimum found there).
void GlobalSearcher::Search::seedOtherFloors() {
  for (std::size_t k = 0; k < found_.size() && world_.floors.size() > 1; ++k) {
    if (log_weights_[k] < best_log_ - log_ratio_) continue;
    const Pose2 pose = Pose2::fromVector(found_[k].mean);
    const double own = fullScore(found_[k].floor, pose);
    for (int f = 0; f < static_cast<int>(world_.floors.size()); ++f) {
      if (f == found_[k].floor) continue;
      const double score = fullScore(f, pose);
      if (score >= own - log_ratio_) refine(Leaf{f, pose, score});
    }
  }
}

// Every optimum within the ratio, heaviest first; the cap drops the lightest, and says how much. A
// place the refine budget left out is counted at its score before the refine, offset as the best
// one's was.
void GlobalSearcher::Search::weigh(GlobalHypotheses* result) const {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < found_.size(); ++k)
    if (log_weights_[k] >= best_log_ - log_ratio_) order.push_back(k);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return log_weights_[a] > log_weights_[b]; });
  double total = 0.0, left_out = 0.0;
  for (std::size_t k : order) total += std::exp(log_weights_[k] - best_log_);
  for (double s : unrefined_)
    if (s - best_leaf_refined_ >= -log_ratio_) left_out += std::exp(s - best_leaf_refined_);
  total += left_out;
  result->within_ratio = order.size();
  result->dropped_mass = left_out / total;
  for (std::size_t r = 0; r < order.size(); ++r) {
    const double w = std::exp(log_weights_[order[r]] - best_log_) / total;
    if (static_cast<int>(r) >= o_.global_hypotheses) {
      result->dropped_mass += w;
      continue;
    }
    Component comp = found_[order[r]];
    comp.weight = w;
    result->belief.components.push_back(std::move(comp));
  }
  normalize(result->belief);
}

GlobalHypotheses GlobalSearcher::Search::run() {
  GlobalHypotheses result;
  if (static_cast<int>(likelihood_->beams().points.size()) < s_.model_.matcher().options().min_returns) return result;
  if (beams_.size() < 3) return result;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  double best = 0.0;
  const Places places = searchLattice(&result, &best);
  const Clock::time_point searched = Clock::now();
  result.lattice_seconds = std::chrono::duration<double>(searched - start).count();
  if (places.empty()) return result;
  refineAll(rankPlaces(places, best));
  seedOtherFloors();
  if (!found_.empty()) weigh(&result);
  result.refine_seconds = std::chrono::duration<double>(Clock::now() - searched).count();
  return result;
}

GlobalHypotheses GlobalSearcher::search(const LaserScan& scan) const {
  const std::string why = checkScan(scan);
  if (!why.empty()) throw std::invalid_argument(why);
  return Search(*this, scan).run();
}

GlobalHypotheses globalHypotheses(const LaserModel& model, const SceneEvents& events, const LaserScan& scan,
                                  const GlobalSearchOptions& options) {
  return GlobalSearcher(model, events, options).search(scan);
}

}  // namespace da_bsp
