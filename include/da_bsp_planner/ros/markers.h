// RViz markers of the belief (per component: an ellipse at its floor's elevation, opacity by weight,
// a heading arrow, a weight label) and of a plan (each primitive's predicted path coloured by J, the
// chosen one highlighted). Every published number is checked finite first.
#pragma once

#include <visualization_msgs/MarkerArray.h>

#include <vector>

#include "da_bsp_planner/PrimitiveScore.h"
#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp_ros {

visualization_msgs::MarkerArray beliefMarkers(const da_bsp::Gmm& belief, const da_bsp::World& world, const ros::Time& stamp);
visualization_msgs::MarkerArray planMarkers(const std::vector<da_bsp_planner::PrimitiveScore>& scores, const std::string& best,
                                            const da_bsp::Gmm& belief, const da_bsp::World& world, const ros::Time& stamp);

}  // namespace da_bsp_ros
