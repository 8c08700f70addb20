#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <utility>

#include <ceres/jet.h>

#include "da_bsp_planner/core/world/map_io.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

// A closed 10 x 6 m box at 0.05 m, walls one cell thick at its border.
OccupancyMap boxMap() {
  const int w = 200, h = 120;
  std::vector<Cell> cells(w * h, Cell::kFree);
  for (int x = 0; x < w; ++x) cells[x] = cells[(h - 1) * w + x] = Cell::kOccupied;
  for (int y = 0; y < h; ++y) cells[y * w] = cells[y * w + w - 1] = Cell::kOccupied;
  return OccupancyMap(w, h, 0.05, Eigen::Vector2d(0, 0), cells);
}

// Reference: march in 1 mm steps until an occupied cell.
double bruteForce(const OccupancyMap& m, const Eigen::Vector2d& o, double angle, double max_range) {
  for (double t = 0.0; t <= max_range; t += 0.001) {
    const Eigen::Vector2i c = m.cellOf(o + t * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    if (!m.contains(c.x(), c.y())) return INFINITY;
    if (m.at(c.x(), c.y()) == Cell::kOccupied) return t;
  }
  return INFINITY;
}

TEST(DistanceField, MatchesBruteForceAndIsCapped) {
  const OccupancyMap m = boxMap();
  const DistanceField f(m, 1.0);
  // The field is stored as float: a micrometre is its precision here.
  EXPECT_NEAR(f.at({0.025, 3.0}), 0.0, 1e-6);
  EXPECT_NEAR(f.at({0.525, 3.025}), 0.5, 1e-6);  // 10 cells from the wall's centres
  EXPECT_NEAR(f.at({5.0, 3.0}), 1.0, 1e-6);      // capped
  EXPECT_NEAR(f.at({-3.0, 3.0}), 1.0, 1e-6);     // outside
  // Interpolated between the cells: exact at centres, close in between, flat along the wall.
  EXPECT_NEAR(f.distance(0.525, 3.025), 0.5, 1e-6);
  EXPECT_NEAR(f.distance(0.3, 3.01), 0.275, 1e-3);
  EXPECT_NEAR(f.distance(0.3, 3.01), f.distance(0.3, 3.04), 1e-6);
  EXPECT_NEAR(f.distance(0.025, 3.025), 0.0, 1e-6);
  EXPECT_NEAR(f.distance(5.0, 3.0), 1.0, 1e-6);
  EXPECT_NEAR(f.bilinear(0.55, 3.025), 0.525, 1e-6);
}

// The inlined bicubic is Ceres' BiCubicInterpolator, value and gradient, inside and outside the map.
TEST(DistanceField, InlinedBicubicIsCeresInterpolator) {
  const OccupancyMap m = boxMap();
  const DistanceField f(m, 1.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-1.0, 11.0), uy(-1.0, 7.0);
  for (int k = 0; k < 2000; ++k) {
    const double x = ux(rng), y = uy(rng);
    using Jet = ceres::Jet<double, 2>;
    const Jet ceres_d = f.distance(Jet(x, 0), Jet(y, 1));  // through ceres::BiCubicInterpolator
    double gx, gy;
    const double d = f.distance(x, y, &gx, &gy);
    EXPECT_NEAR(d, ceres_d.a, 1e-12) << x << ", " << y;
    EXPECT_NEAR(gx, ceres_d.v[0], 1e-9) << x << ", " << y;
    EXPECT_NEAR(gy, ceres_d.v[1], 1e-9) << x << ", " << y;
    EXPECT_EQ(f.distance(x, y), d);
  }
}

// fuzz_parameters' seventh finding: a scan match that diverged asked the field at a pose that is not
// a number, and the cell index was cast from it (undefined behaviour; the value came back NaN). Far
// off or not a number, a point reads the flat edge: max_distance and no gradient.
TEST(DistanceField, AFarPointOrNotANumberReadsTheFlatEdge) {
  const OccupancyMap m = boxMap();
  const DistanceField f(m, 1.0);
  for (const auto& [x, y] : {std::pair{std::nan(""), 3.0}, std::pair{2.0, std::nan("")}, std::pair{1e300, 3.0},
                             std::pair{2.0, -1e300}, std::pair{-3e9, 3e9}}) {
    double gx = -1.0, gy = -1.0;
    EXPECT_DOUBLE_EQ(f.distance(x, y, &gx, &gy), 1.0) << x << ", " << y;
    EXPECT_EQ(gx, 0.0) << x << ", " << y;
    EXPECT_EQ(gy, 0.0) << x << ", " << y;
  }
}

// The batch that the scan cost and the beam model use is distance() at each point, to the bit: on a
// real map, at points inside it, along its edge, far off and not a number, in a count that is not a
// whole number of the batch's blocks. Whichever clone the CPU gets (AVX2 here) must round as the
// scalar code does, or the weights would move with the machine.
TEST(DistanceField, TheBatchIsEachPointToTheBit) {
  SKIP_WITHOUT_SHARED_DATA();
  const OccupancyMap m = loadMapServerMap(sharedPath("maps/wean.yaml"));
  const DistanceField f(m, 2.0);
  std::mt19937_64 rng(7);
  const Eigen::Vector2d lo = m.origin() - Eigen::Vector2d(1.0, 1.0);
  const Eigen::Vector2d size = Eigen::Vector2d(m.width(), m.height()) * m.resolution() + Eigen::Vector2d(2.0, 2.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> x, y;
  for (int k = 0; k < 5000; ++k) {
    x.push_back(lo.x() + size.x() * unit(rng));
    y.push_back(lo.y() + size.y() * unit(rng));
  }
  for (const auto& [px, py] : {std::pair{std::nan(""), 3.0}, std::pair{2.0, -1e300}, std::pair{-3e9, 3e9}}) {
    x.push_back(px);
    y.push_back(py);
  }
  const std::size_t n = x.size();
  ASSERT_NE(n % 64, 0u);
  std::vector<double> value(n), d_dx(n), d_dy(n);
  f.distances(n, x.data(), y.data(), value.data(), d_dx.data(), d_dy.data());
  int differ = 0, nonzero_gradient = 0;
  for (std::size_t k = 0; k < n; ++k) {
    double gx, gy;
    const double d = f.distance(x[k], y[k], &gx, &gy);
    differ += d != value[k] || gx != d_dx[k] || gy != d_dy[k];
    nonzero_gradient += gx != 0.0;
  }
  EXPECT_EQ(differ, 0) << "of " << n << " points";
  EXPECT_GT(nonzero_gradient, 500);  // the points reach the walls' slopes, not the flat far field alone
}

TEST(Raycaster, BoxDistancesWithinHalfACell) {
  const OccupancyMap m = boxMap();
  const DistanceField f(m, 2.0);
  const Raycaster rc(m, f);
  // From (2, 3): the left wall's inner face is at x = 0.05, its cells' centres at 0.025.
  EXPECT_NEAR(rc.cast({2.0, 3.0}, M_PI, 8.0), 1.975, 0.002);
  EXPECT_NEAR(rc.cast({2.0, 3.0}, 0.0, 9.0), 7.975, 0.002);
  EXPECT_EQ(rc.cast({2.0, 3.0}, 0.0, 5.0), INFINITY);  // beyond max range
}

TEST(Raycaster, AgreesWithBruteForceOnWillow) {
  SKIP_WITHOUT_SHARED_DATA();
  const World w = loadWorld(sourcePath("config/worlds/willow.yaml"));
  const Floor& floor = w.floors[0];
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  int agree = 0, total = 0;
  for (int k = 0; k < 300; ++k) {
    const Pose2 p = sampleFreePose(w, 0, rng, 0.2);
    const double a = angle(rng);
    const double fast = floor.raycaster->cast({p.x, p.y}, a, 8.0);
    const double ref = bruteForce(*floor.map, {p.x, p.y}, a, 8.0);
    ++total;
    // The caster returns half a cell past the face the reference finds.
    if ((std::isinf(fast) && std::isinf(ref)) || std::abs(fast - 0.5 * floor.map->resolution() - ref) <= 0.01)
      ++agree;
    else if (getenv("DA_BSP_DEBUG"))
      std::printf("ray %d: from %.17g %.17g at %.17g: fast %.4f ref %.4f\n", k, p.x, p.y, a, fast, ref);
  }
  EXPECT_GT(static_cast<double>(agree) / total, 0.99);
}

}  // namespace
}  // namespace da_bsp
