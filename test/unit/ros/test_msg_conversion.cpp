// The ROS layer's translations (msg_conversion.h, params.h): what a user sees on the wire must be
// what the core holds.
#include <gtest/gtest.h>

#include <cmath>

#include "da_bsp_planner/core/belief/belief_io.h"
#include "da_bsp_planner/ros/aliased_world_sim_node.h"
#include "da_bsp_planner/ros/msg_conversion.h"
#include "da_bsp_planner/ros/node_options.h"
#include "da_bsp_planner/ros/params.h"
#include "laser_fixtures.h"
#include "test_helpers.h"

namespace da_bsp_ros {
namespace {

TEST(MsgConversion, PlanarCovarianceRoundTripsThroughTheSixBySix) {
  Eigen::Matrix3d c;
  c << 0.04, 0.01, 0.002, 0.01, 0.09, 0.003, 0.002, 0.003, 0.01;
  boost::array<double, 36> six{};
  setPlanarCovariance(c, six);
  EXPECT_DOUBLE_EQ(six[0], 0.04);
  EXPECT_DOUBLE_EQ(six[1 * 6 + 5], 0.003);  // y-yaw
  EXPECT_DOUBLE_EQ(six[5 * 6 + 5], 0.01);   // yaw-yaw
  EXPECT_DOUBLE_EQ(six[2 * 6 + 2], 0.0);    // z untouched
  EXPECT_TRUE(planarCovariance(six).isApprox(c));
}

TEST(MsgConversion, PoseAndYawRoundTrip) {
  const geometry_msgs::Pose p = toPoseMsg(da_bsp::Pose2{1.0, -2.0, 2.5}, 3.0);
  EXPECT_DOUBLE_EQ(p.position.z, 3.0);
  double yaw = 0.0;
  ASSERT_TRUE(yawFromQuaternion(p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w, &yaw));
  EXPECT_NEAR(yaw, 2.5, 1e-12);
  EXPECT_FALSE(yawFromQuaternion(0.0, 0.0, 0.0, 0.5, &yaw));  // not unit
  EXPECT_FALSE(yawFromQuaternion(NAN, 0.0, 0.0, 1.0, &yaw));
}

TEST(MsgConversion, AnUpsideDownLaserIsSeenAndATiltedOneRefused) {
  double yaw = 0.0;
  bool flipped = false;
  // Level, yawed 0.3 rad.
  ASSERT_TRUE(planarMount(0.0, 0.0, std::sin(0.15), std::cos(0.15), &yaw, &flipped));
  EXPECT_NEAR(yaw, 0.3, 1e-12);
  EXPECT_FALSE(flipped);
  // Rolled by pi (upside down), yawed 0.3: q = Rz(0.3) * Rx(pi).
  const double c = std::cos(0.15), s = std::sin(0.15);
  ASSERT_TRUE(planarMount(c, s, 0.0, 0.0, &yaw, &flipped));
  EXPECT_NEAR(yaw, 0.3, 1e-12);
  EXPECT_TRUE(flipped);
  // Pitched 30 degrees: no 2D model of it.
  EXPECT_FALSE(planarMount(0.0, std::sin(M_PI / 12), 0.0, std::cos(M_PI / 12), &yaw, &flipped));
  // A mirrored scan reads the same ranges at negated angles.
  const da_bsp::LaserScan scan = da_bsp::sickLayout();
  const da_bsp::LaserScan m = mirrored(scan);
  EXPECT_DOUBLE_EQ(m.angle(10), -scan.angle(10));
  EXPECT_EQ(m.ranges.size(), scan.ranges.size());
}

TEST(MsgConversion, BeliefAndGridMessagesHoldTheCoresValues) {
  const da_bsp::World world = da_bsp::loadWorld(da_bsp::sourcePath("config/worlds/two_rooms.yaml"));
  da_bsp::Gmm g;
  g.components = {
      da_bsp::makeComponent(0.25, Eigen::Vector3d(3.0, 1.8, 0.1), Eigen::Vector3d(0.04, 0.09, 0.01).asDiagonal(), 0),
      da_bsp::makeComponent(0.75, Eigen::Vector3d(10.0, 5.0, -1.0), Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal(), 0)};
  g.components[1].scene = 1;
  const da_bsp_planner::GmmBelief msg = toBeliefMsg(g, world);
  ASSERT_EQ(msg.components.size(), 2u);
  EXPECT_EQ(msg.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(msg.components[1].weight, 0.75);
  EXPECT_DOUBLE_EQ(msg.components[0].covariance[4], 0.09);
  EXPECT_EQ(msg.components[1].scene_name, world.scenes[1].name);
  EXPECT_EQ(msg.components[0].floor_name, "ground");
  const da_bsp::Floor& f = world.floors[0];
  const nav_msgs::OccupancyGrid grid = toOccupancyGridMsg(f, "map");
  ASSERT_EQ(grid.data.size(), static_cast<std::size_t>(f.map->width()) * f.map->height());
  int occupied = 0, free = 0;
  for (int cy = 0; cy < f.map->height(); ++cy)
    for (int cx = 0; cx < f.map->width(); ++cx) {
      const int8_t v = grid.data[static_cast<std::size_t>(cy) * f.map->width() + cx];
      const da_bsp::Cell c = f.map->at(cx, cy);
      ASSERT_EQ(v, c == da_bsp::Cell::kOccupied ? 100 : (c == da_bsp::Cell::kFree ? 0 : -1));
      occupied += v == 100;
      free += v == 0;
    }
  EXPECT_GT(occupied, 0);
  EXPECT_GT(free, 0);
}

// An executive drives the steps of the response's evaluation (not a parameter of the node's name).
TEST(MsgConversion, AScoreCarriesItsPrimitivesStepsAndPath) {
  da_bsp::PrimitiveScore e;
  e.primitive.name = "fwd_2";
  e.primitive.steps = {Eigen::Vector3d(2.0, 0.0, 0.0), Eigen::Vector3d(2.0, 0.0, 0.5)};
  e.J = 2.5;
  da_bsp::Gmm g;
  g.components = {da_bsp::makeComponent(1.0, Eigen::Vector3d(1.0, 1.0, 0.0), Eigen::Matrix3d::Identity() * 0.01, 0)};
  const da_bsp_planner::PrimitiveScore m = toScoreMsg(e, g);
  EXPECT_EQ(m.name, "fwd_2");
  ASSERT_EQ(m.steps.size(), 2u);
  EXPECT_DOUBLE_EQ(m.steps[1].x, 2.0);
  EXPECT_DOUBLE_EQ(m.steps[1].theta, 0.5);
  ASSERT_EQ(m.predicted_path.size(), 2u);
  EXPECT_DOUBLE_EQ(m.predicted_path[1].x, 5.0);
}

// The node's initial_components go through the same parser as a start file: a floor of 1.7 or a
// weight of 0 is refused the same way.
TEST(MsgConversion, AnAliasingLayerIsAGridDarkerPerLookAlike) {
  da_bsp::AliasingLayer layer;
  layer.cell = 2.0;
  layer.origin = Eigen::Vector2d(-3.0, 1.0);
  layer.width = 4;
  layer.height = 1;
  layer.places = {0, 1, 2, 12};
  const nav_msgs::OccupancyGrid g = toOccupancyGridMsg(layer, "map", 3.0);
  EXPECT_EQ(g.header.frame_id, "map");
  EXPECT_FLOAT_EQ(g.info.resolution, 2.0f);
  EXPECT_DOUBLE_EQ(g.info.origin.position.x, -3.0);
  EXPECT_DOUBLE_EQ(g.info.origin.position.z, 3.0);
  ASSERT_EQ(g.data.size(), 4u);
  EXPECT_EQ(g.data[0], -1);   // not sampled
  EXPECT_EQ(g.data[1], 0);    // one place
  EXPECT_EQ(g.data[2], 14);   // one look-alike
  EXPECT_EQ(g.data[3], 100);  // 8 or more
}

TEST(MsgConversion, AMapServerGridIsAOneFloorWorld) {
  nav_msgs::OccupancyGrid g;
  g.header.frame_id = "map";
  g.info.resolution = 0.5f;
  g.info.width = 20;
  g.info.height = 10;
  g.info.origin.position.x = -2.0;
  g.info.origin.orientation.w = 1.0;
  g.data.assign(200, 0);
  g.data[3 * 20 + 4] = 100;  // row 3, column 4: (0.25, 1.75) at the cell centre
  g.data[5] = -1;
  g.data[6] = 50;  // between map_server's thresholds
  const da_bsp::World w = toWorld(g);
  ASSERT_EQ(w.floors.size(), 1u);
  EXPECT_EQ(w.frame, "map");
  const da_bsp::OccupancyMap& m = *w.floors[0].map;
  EXPECT_EQ(m.at(4, 3), da_bsp::Cell::kOccupied);
  EXPECT_EQ(m.at(5, 0), da_bsp::Cell::kUnknown);
  EXPECT_EQ(m.at(6, 0), da_bsp::Cell::kUnknown);
  EXPECT_EQ(m.at(0, 0), da_bsp::Cell::kFree);
  EXPECT_FALSE(m.isFree(Eigen::Vector2d(0.25, 1.75)));
  EXPECT_FALSE(w.scenes.empty());
  g.data.pop_back();
  EXPECT_THROW(toWorld(g), std::invalid_argument);  // 199 cells for 20 x 10
}

TEST(Params, AParameterListParsesAsTheStartFileWouldAndRefusesTheSame) {
  XmlRpc::XmlRpcValue list;
  list.setSize(1);
  list[0]["x"] = 3.0;
  list[0]["y"] = 1.8;
  list[0]["floor"] = 0;
  const da_bsp::Gmm g = da_bsp::parseBelief(toYaml(list), 1, "initial_components");
  ASSERT_EQ(g.size(), 1u);
  EXPECT_DOUBLE_EQ(g.components[0].cov(0, 0), 0.09);  // the default sigma_xy 0.3
  list[0]["floor"] = 1.7;
  try {
    da_bsp::parseBelief(toYaml(list), 2, "initial_components");
    FAIL() << "floor 1.7 taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("initial_components[0].floor"), std::string::npos) << e.what();
  }
  list[0]["floor"] = 0;
  list[0]["weight"] = 0.0;
  EXPECT_THROW(da_bsp::parseBelief(toYaml(list), 1, "initial_components"), std::invalid_argument);
}

using BadParams = std::vector<std::pair<const char*, XmlRpc::XmlRpcValue>>;

// Each of `bad` set over `good` stops `load` with a message that holds the parameter's name and `says`.
template <typename Load>
void expectEachRefused(const XmlRpc::XmlRpcValue& good, const BadParams& bad, Load load, const std::string& says = "") {
  for (const auto& [name, value] : bad) {
    XmlRpc::XmlRpcValue params = good;
    params[name] = value;
    try {
      load(MapParams(params));
      ADD_FAILURE() << name << " taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name + says), std::string::npos) << e.what();
    }
  }
}

TEST(Params, TheNodesOptionsLoadFromAMapOfParametersAsFromTheServer) {
  // MapParams: the parameter fuzz target's source, read by the same loaders as the node's.
  XmlRpc::XmlRpcValue map;
  map["world"] = std::string(DA_BSP_SOURCE_DIR) + "/config/worlds/two_rooms.yaml";
  map["primitives"] = std::string(DA_BSP_SOURCE_DIR) + "/config/primitives.yaml";
  map["sigma_hit"] = 0.3;
  map["max_beams"] = 30;
  const DaBspPlannerOptions o = DaBspPlannerOptions::fromParams(MapParams(map));
  EXPECT_DOUBLE_EQ(o.laser.beams.sigma_hit, 0.3);
  EXPECT_EQ(o.laser.beams.max_beams, 30);
  EXPECT_DOUBLE_EQ(o.transform_tolerance, DaBspPlannerOptions().transform_tolerance);  // not set: the default
  expectEachRefused(map,
                    {{"sigma_hit", XmlRpc::XmlRpcValue("abc")},
                     {"max_beams", XmlRpc::XmlRpcValue(2.5)},
                     {"world", XmlRpc::XmlRpcValue(5)},
                     // fuzz_parameters' finding: a sigma whose variance underflows to 0
                     {"initial_sigma_yaw", XmlRpc::XmlRpcValue(1e-300)},
                     // below odom_tolerance (0.5 s); -1e300 was UB in a conversion to long
                     {"odom_timeout", XmlRpc::XmlRpcValue(0.3)},
                     {"odom_timeout", XmlRpc::XmlRpcValue(-1e300)},
                     // its third: a cell of 1e-12 m overflowed the cell index
                     {"view_cell", XmlRpc::XmlRpcValue(1e-12)},
                     // its fifth: a plan deadline of 1e180 s was UB in the conversion to nanoseconds;
                     // a save period of 1e300 s (1 / rate) overflows ros::WallDuration alike
                     {"plan_timeout", XmlRpc::XmlRpcValue(9.9e179)},
                     {"save_pose_rate", XmlRpc::XmlRpcValue(1e-300)},
                     // its eighth: a range of 1e10 m made the global search's grid padding 1e11 cells
                     {"laser_range_max", XmlRpc::XmlRpcValue(1e10)}},
                    [](const MapParams& p) { DaBspPlannerOptions::fromParams(p); });
}

TEST(Params, TheSimulatorsOptionsLoadAsThePlannersDo) {
  XmlRpc::XmlRpcValue map;
  map["world"] = std::string(DA_BSP_SOURCE_DIR) + "/config/worlds/two_rooms.yaml";
  map["scan_rate"] = 5.0;
  map["mismatch_seed"] = 3;
  const AliasedWorldSimOptions o = AliasedWorldSimOptions::fromParams(MapParams(map));
  EXPECT_DOUBLE_EQ(o.scan_rate, 5.0);
  EXPECT_EQ(o.mismatch.seed, 3u);
  // A world that is no string is named as such (it read as "world ... is required" before).
  expectEachRefused(
      map,
      {{"world", XmlRpc::XmlRpcValue(5)},
       {"laser_beams", XmlRpc::XmlRpcValue("abc")},
       {"mismatch_seed", XmlRpc::XmlRpcValue(0.5)}},
      [](const MapParams& p) { AliasedWorldSimOptions::fromParams(p); }, " must be");
}

}  // namespace
}  // namespace da_bsp_ros
