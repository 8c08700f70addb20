// The scene space {A_i} and the event likelihood P(A_i | x): from which poses each scene is observed.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/gaussian.h"

namespace da_bsp {

class EventLikelihood {
 public:
  virtual ~EventLikelihood() = default;

  virtual int numScenes() const = 0;
  // The floor scene A_i lies on; components only associate with scenes of their own floor.
  // kAnyFloor: the scene is seen from every floor (models without floors).
  static constexpr int kAnyFloor = -1;
  virtual int floorOf(int /*scene*/) const { return kAnyFloor; }
  // P(A_scene | x); over all scenes it sums to at most 1 (the rest: nothing observable).
  virtual double probability(int scene, const Eigen::VectorXd& x) const = 0;
  // E[P(A_scene | x)] for x ~ g. The default evaluates at the mean (Laplace); models with a closed
  // form override it, which makes the linear-Gaussian weight of eq:wi_def exact.
  virtual double expectedProbability(int scene, const Gaussian& g) const;
  // Scenes worth a hypothesis for component c: those whose region meets its n_sigma region
  // (parsimonious data association). The default returns every scene.
  virtual std::vector<int> candidateScenes(const Component& c, double n_sigma) const;

  // Draws the observed scene at x on `floor` by P(A_i | x); -1 when no scene is observable from x.
  int sampleScene(const Eigen::VectorXd& x, int floor, std::mt19937_64& rng) const;
};

// Every scene equally likely from everywhere: no information on association from the pose alone.
class UniformEvents final : public EventLikelihood {
 public:
  explicit UniformEvents(int num_scenes);  // throws std::invalid_argument unless num_scenes >= 1
  int numScenes() const override { return n_; }
  double probability(int, const Eigen::VectorXd&) const override { return 1.0 / n_; }

 private:
  int n_;
};

}  // namespace da_bsp
