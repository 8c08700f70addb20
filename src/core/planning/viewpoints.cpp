#include "da_bsp_planner/core/planning/viewpoints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <string>

#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

void ViewpointOptions::validate() const {
  requireAtLeast("viewpoints", viewpoints, 0);
  requirePositive("viewpoint_max_length", viewpoint_max_length);
  requireAtMost("viewpoint_max_length", viewpoint_max_length, 1000.0, "a path across a building, not beyond it");
  requireNonNegative("viewpoint_min_length", viewpoint_min_length);
  requirePositive("viewpoint_lattice", viewpoint_lattice);
  requireNonNegative("viewpoint_clearance", viewpoint_clearance);
}

namespace {

// The lattice around the start: node (a, b) is the map cell start + k (a, b), |a|, |b| <= radius.
class Lattice {
 public:
  Lattice(const Floor& floor, const Eigen::Vector2d& start, const ViewpointOptions& o)
      : map_(*floor.map), field_(*floor.field), start_(start), clearance_(o.viewpoint_clearance) {
    k_ = std::max(1, static_cast<int>(std::lround(o.viewpoint_lattice / map_.resolution())));
    spacing_ = k_ * map_.resolution();
    // No farther than the map reaches from any start on it: the lattice's memory is the map's.
    const int reach = (std::max(map_.width(), map_.height()) + k_ - 1) / k_ + 1;
    radius_ = std::min(reach, static_cast<int>(std::ceil(o.viewpoint_max_length / spacing_)) + 1);
    side_ = 2 * radius_ + 1;
    start_cell_ = map_.cellOf(start);
  }
  int size() const { return side_ * side_; }
  int startNode() const { return index(0, 0); }
  int index(int a, int b) const { return (a + radius_) + (b + radius_) * side_; }
  int a(int node) const { return node % side_ - radius_; }
  int b(int node) const { return node / side_ - radius_; }
  bool inside(int a, int b) const { return std::abs(a) <= radius_ && std::abs(b) <= radius_; }
  double spacing() const { return spacing_; }
  Eigen::Vector2d position(int node) const {
    if (node == startNode()) return start_;
    return map_.centerOf(start_cell_.x() + k_ * a(node), start_cell_.y() + k_ * b(node));
  }
  // Free, and clear of obstacles, except next to the start: a mode's mean may be closer to a wall
  // than the clearance, and the robot must still be able to drive away from it.
  bool clear(const Eigen::Vector2d& p) const {
    const Eigen::Vector2i c = map_.cellOf(p);
    if (!map_.contains(c.x(), c.y()) || map_.at(c.x(), c.y()) != Cell::kFree) return false;
    return field_.atCell(c.x(), c.y()) >= clearance_ || (p - start_).norm() <= 1.5 * spacing_;
  }
  bool segmentClear(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const {
    const int n = std::max(1, static_cast<int>(std::ceil((q - p).norm() / (0.5 * map_.resolution()))));
    for (int i = 0; i <= n; ++i)
      if (!clear(p + (q - p) * (static_cast<double>(i) / n))) return false;
    return true;
  }

 private:
  const OccupancyMap& map_;
  const DistanceField& field_;
  Eigen::Vector2d start_;
  double clearance_;
  int k_ = 1, radius_ = 0, side_ = 1;
  double spacing_ = 0.0;
  Eigen::Vector2i start_cell_;
};

// The polyline from the start to `node` along the search's parents, shortened greedily: from each
// point, straight to the farthest later point in free sight.
std::vector<Eigen::Vector2d> shortcut(const Lattice& lattice, const std::vector<int>& parent, int node) {
  std::vector<Eigen::Vector2d> chain;
  for (int n = node; n >= 0; n = parent[n]) chain.push_back(lattice.position(n));
  std::reverse(chain.begin(), chain.end());
  std::vector<Eigen::Vector2d> out{chain.front()};
  std::size_t i = 0;
  while (i + 1 < chain.size()) {
    std::size_t j = chain.size() - 1;
    while (j > i + 1 && !lattice.segmentClear(chain[i], chain[j])) --j;
    out.push_back(chain[j]);
    i = j;
  }
  return out;
}

}  // namespace

std::vector<Primitive> viewpointPaths(const Gmm& belief, const World& world, const ViewpointOptions& o,
                                      const std::vector<AliasingLayer>& aliasing) {
  o.validate();
  std::vector<Primitive> out;
  if (belief.empty() || o.viewpoints == 0) return out;
  const Component& h = heaviest(belief);
  if (h.floor < 0 || h.floor >= static_cast<int>(world.floors.size()) || h.mean.size() < 3 || !h.mean.allFinite()) return out;
  const Eigen::Vector2d start(h.mean[0], h.mean[1]);
  const Lattice lattice(world.floors[h.floor], start, o);
  if (!lattice.clear(start)) return out;

  // Dijkstra over the 8-connected lattice, up to the maximum length.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(lattice.size(), inf);
  std::vector<int> parent(lattice.size(), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  dist[lattice.startNode()] = 0.0;
  queue.push({0.0, lattice.startNode()});
  while (!queue.empty()) {
    const auto [d, n] = queue.top();
    queue.pop();
    if (d > dist[n]) continue;
    for (int da = -1; da <= 1; ++da)
      for (int db = -1; db <= 1; ++db) {
        if (da == 0 && db == 0) continue;
        const int a = lattice.a(n) + da, b = lattice.b(n) + db;
        if (!lattice.inside(a, b)) continue;
        const int m = lattice.index(a, b);
        const double nd = d + lattice.spacing() * std::hypot(da, db);
        if (nd >= dist[m] || nd > o.viewpoint_max_length) continue;
        if (!lattice.segmentClear(lattice.position(n), lattice.position(m))) continue;
        dist[m] = nd;
        parent[m] = n;
        queue.push({nd, m});
      }
  }

  // Spread out: each viewpoint the farthest (straight line) from the start and the ones before.
  std::vector<int> reached;
  for (int n = 0; n < lattice.size(); ++n)
    if (dist[n] >= o.viewpoint_min_length && dist[n] < inf) reached.push_back(n);
  const AliasingLayer* layer = nullptr;
  for (const AliasingLayer& l : aliasing)
    if (l.floor == h.floor) layer = &l;
  // Look-alike places at a viewpoint (1 without the aliasing map or where it has no sample).
  auto places = [&](int n) { return layer ? std::max(1, layer->atPoint(lattice.position(n))) : 1; };
  std::vector<Eigen::Vector2d> taken{start};
  const double min_spread = std::max(2.0 * lattice.spacing(), 0.5 * o.viewpoint_min_length);
  for (int v = 0; v < o.viewpoints; ++v) {
    int best = -1;
    double best_score = 0.0;
    for (int n : reached) {
      double gap = inf;
      for (const Eigen::Vector2d& t : taken) gap = std::min(gap, (lattice.position(n) - t).norm());
      const double score = gap / places(n);
      if (gap > min_spread && score > best_score) {
        best_score = score;
        best = n;
      }
    }
    if (best < 0) break;
    taken.push_back(lattice.position(best));

    Primitive p;
    p.name = "view_" + std::to_string(v + 1);
    double heading = h.mean[2];
    const std::vector<Eigen::Vector2d> path = shortcut(lattice, parent, best);
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const Eigen::Vector2d d = path[i + 1] - path[i];
      const double yaw = std::atan2(d.y(), d.x()), turn = wrapAngle(yaw - heading);
      if (std::abs(turn) > 1e-3) p.steps.push_back(Eigen::Vector3d(0.0, 0.0, turn));
      p.steps.push_back(Eigen::Vector3d(d.norm(), 0.0, 0.0));
      heading = yaw;
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace da_bsp
