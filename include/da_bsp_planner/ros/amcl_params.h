// AMCL's parameter names, for a launch file written for AMCL (amcl_drop_in.launch): before the
// options are loaded, each AMCL name that is set and has a meaning here is written to the
// parameter it maps to (with its units converted), and each one that has none is warned about by
// name with the reason, so that nothing a user set is ignored in silence. docs/ros_api.md, "Coming
// from AMCL", has the table.
#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

namespace da_bsp_ros {

struct AmclNamesRead {
  std::vector<std::string> mapped;   // "laser_max_beams -> max_beams (30)"
  std::vector<std::string> ignored;  // "min_particles: a mixture, not particles"
};

// Reads pnh's AMCL names into ours (setParam on pnh) and logs each; throws std::invalid_argument
// naming a mapped parameter of the wrong type.
AmclNamesRead readAmclNames(ros::NodeHandle& pnh);

}  // namespace da_bsp_ros
