// The belief and plan results as ROS messages.
#pragma once

#include <string>

#include "da_bsp_planner/GmmBelief.h"
#include "da_bsp_planner/PrimitiveEvaluation.h"
#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp_ros {

da_bsp_planner::GmmBelief toBeliefMsg(const da_bsp::Gmm& belief, const da_bsp::World& world);
// The evaluation, with the predicted path of the belief's heaviest component through the steps.
da_bsp_planner::PrimitiveEvaluation toEvaluationMsg(const da_bsp::ActionEvaluation& e, const da_bsp::Gmm& belief);

}  // namespace da_bsp_ros
