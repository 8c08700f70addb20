// The model of the laser the scans come from. Its mount is looked up on tf at every scan (a
// re-calibrated static transform, a new frame take effect), and the model is rebuilt when the frame,
// the mount or the scan's layout change: planning simulates the laser the robot has now, not the
// first scan's. A plan in flight keeps the model it started with (shared).
#pragma once

#include <sensor_msgs/LaserScan.h>

#include <cstddef>
#include <memory>
#include <string>
#include <utility>

#include "da_bsp_planner/core/common/laser_scan.h"
#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/world/world.h"
#include "da_bsp_planner/ros/tf_bridge.h"

namespace da_bsp_ros {

class LaserSource {
 public:
  LaserSource(const da_bsp::World& world, da_bsp::LaserModelOptions options) : world_(world), options_(std::move(options)) {}

  // For `msg`, whose readings are `scan`: the mount at its stamp, `scan` mirrored when the laser is
  // upside down (as an upright laser would have taken it), the model rebuilt when needed (*rebuilt).
  // Empty, or why the scan cannot be used.
  std::string update(TfBridge& tf, const sensor_msgs::LaserScan& msg, da_bsp::LaserScan& scan, bool* rebuilt);

  std::shared_ptr<const da_bsp::LaserModel> model() const { return model_; }
  const std::string& mount() const { return mount_; }  // "frame F at (x, y, yaw)", for /diagnostics
  std::size_t changes() const { return changes_; }     // rebuilds after the first

 private:
  const da_bsp::World& world_;
  const da_bsp::LaserModelOptions options_;
  std::shared_ptr<const da_bsp::LaserModel> model_;
  std::string frame_, mount_;
  bool upside_down_ = false;
  std::size_t changes_ = 0;
};

}  // namespace da_bsp_ros
