// Candidate actions drawn from the map: paths from the heaviest mode to viewpoints spread over the free
// space it can reach. Fixed primitives (2 m forward, a quarter turn) cannot leave an office or turn a
// corner; these can. A shortest-path search over a lattice on the heaviest mode's floor, every lattice
// point kept `viewpoint_clearance` from obstacles, reaches the viewpoints within `viewpoint_max_length`;
// `viewpoints` of them are chosen spread out (each the farthest from the start and those chosen
// before), and each path, shortened to straight segments through free space, becomes a primitive of
// body-frame increments (turn, then drive, per segment) that the planner scores as any other and an
// executive drives as any other. The path is free in the heaviest mode; the planner's collision check
// drives it from every other mode's mean, where it may hit a wall.
#pragma once

#include <vector>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/laser/aliasing_map.h"
#include "da_bsp_planner/core/models/primitive.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp {

struct ViewpointOptions {
  int viewpoints = 3;                 // paths generated per plan, >= 0 (0: the configured primitives only)
  double viewpoint_max_length = 6.0;  // [m] of a path along the lattice, > 0
  double viewpoint_min_length = 1.5;  // [m] a viewpoint is at least this far along its path, >= 0
  double viewpoint_lattice = 0.25;    // [m] spacing of the search lattice, > 0
  double viewpoint_clearance = 0.3;   // [m] from the nearest obstacle, >= 0

  void validate() const;
};

// Named view_1 ... view_N, the farthest first; fewer (or none) when fewer viewpoints are reachable.
// An empty belief, or a heaviest mode off its floor's map, gives none. With the aliasing map
// (core/laser/aliasing_map.h), a viewpoint's spread is divided by the number of places that look like
// it: of two as far, the one fewer places mimic, where a scan tells more.
std::vector<Primitive> viewpointPaths(const Gmm& belief, const World& world, const ViewpointOptions& options,
                                      const std::vector<AliasingLayer>& aliasing = {});

}  // namespace da_bsp
