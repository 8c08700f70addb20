// The paper's abstract example (sec. "An Abstract Example for DA-BSP", Table 1, Fig. 3): a 2D pose,
// three objects A_1..A_3 in a row, f(x, u) = x + d u and h_i(x) = (x - x_i) + s_i (eq:models). Objects
// with equal shifts s_i are perceptually aliased. Scene A_i is observed from the stripe of poses whose
// x-coordinate is nearest to object i. Actions: up (u1) keeps the belief across the stripes; right (u2)
// moves it well inside the stripe of A_3, so its observations are unambiguous whatever the aliasing.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "da_bsp_planner/core/models/motion_model.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/paper/linear_gaussian_model.h"
#include "da_bsp_planner/paper/linear_motion_model.h"
#include "da_bsp_planner/paper/stripe_events.h"

namespace da_bsp {

enum class Aliasing { kNone, kAll, kA1A2, kA1A3 };  // the four configurations of Table 1
std::vector<Aliasing> allAliasings();
std::string toString(Aliasing a);

struct AbstractExampleOptions {
  double prior_sigma = 0.5;        // std. dev. of the prior N(0, Sigma_k) per axis [m]
  double process_sigma = 0.1;      // std. dev. of the motion noise per axis [m]
  double measurement_sigma = 0.1;  // std. dev. of the observation noise per axis [m]
  double step = 3.0;               // d of eq:models [m]
  double object_spacing = 1.0;     // distance between neighbouring objects along x [m]
  double distinct_shift = 3.0;     // |s_i - s_j| between objects that are not aliased [m]
  int samples = 1000;              // simulated observations per primitive
  std::uint64_t seed = 7;
  CostOptions cost;

  void validate() const;
};

struct AbstractWorld {
  std::vector<Eigen::Vector2d> objects;  // x_i
  std::vector<Eigen::Vector2d> shifts;   // s_i
  std::unique_ptr<StripeEvents> events;
  std::unique_ptr<LinearGaussianModel> model;
  std::unique_ptr<LinearMotionModel> motion;
  Gmm prior;
  std::vector<Primitive> primitives;  // {u1 = up, u2 = right}
};
AbstractWorld makeAbstractWorld(Aliasing aliasing, const AbstractExampleOptions& options);

// One row of Table 1: a configuration and an primitive, evaluated over the same sampled observations.
struct TableRow {
  Aliasing aliasing;
  std::string primitive;
  double worst = 0.0;          // E[tr Sigma] of the worst-case component
  double max_weight = 0.0;     // E[tr Sigma] of the heaviest component
  double kl_u = 0.0;           // E[KL_u of the posterior weights], over the samples with more than one mode
  bool kl_applicable = false;  // false: every posterior had one mode ("-na-" in the paper)
  double modes = 0.0;          // E[number of posterior modes]
  double eps_bsp = 0.0;        // RMS error of the `ml` posterior mean against the true pose [m]
  double eps_da = 0.0;         // RMS error of the DA posterior mean (collapsed mixture) [m]
  double J = 0.0;              // DA-BSP expected cost
  bool chosen = false;         // least J of this configuration's primitives
};
std::vector<TableRow> runAbstractExample(const AbstractExampleOptions& options);

// Fig. 3: one observation under u1 from a fixed true pose, and what each policy makes of it.
struct FigurePanel {
  Aliasing aliasing;
  Gaussian propagated;  // b[x_{k+1}^-]
  Eigen::Vector2d true_pose;
  int true_scene = -1;
  Gmm posterior;  // DA posterior components with their weights
};
std::vector<FigurePanel> abstractFigure(const AbstractExampleOptions& options, const Eigen::Vector2d& offset);

}  // namespace da_bsp
