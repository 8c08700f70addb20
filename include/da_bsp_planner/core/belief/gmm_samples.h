// Poses drawn from the mixture, for viewers that expect a particle cloud (AMCL's `particlecloud`):
// n poses shared among the components by weight (largest remainders), each drawn from its Gaussian.
// Deterministic for a seed, so a cloud drawn twice from one belief is the same cloud.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {

struct PoseSample {
  Pose2 pose;
  int floor = 0;
};

// Empty for an empty mixture; the components must be 3-D (x, y, yaw) with valid covariances.
std::vector<PoseSample> samplePoses(const Gmm& gmm, std::size_t n, std::uint64_t seed);

}  // namespace da_bsp
