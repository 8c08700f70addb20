// The laser as the DA update's measurement model, on a building: p(z | x, A_i) is the beam model on
// the floor of scene A_i, and the per-hypothesis posterior is a Ceres scan match. A tight component
// whose mean lies in scene i starts the match there (a plain scan match: no extra cost without
// aliasing); for another scene, or a component wider than a match's basin, a coarse correlative
// search over the scene's region within the component's gate finds the start, so a component spanning two aliased rooms splits
// into one mode per room; a start that lands on an optimum already found is not solved again.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "da_bsp_planner/core/common/laser_scan.h"
#include "da_bsp_planner/core/laser/beam_model.h"
#include "da_bsp_planner/core/laser/beam_set.h"
#include "da_bsp_planner/core/laser/scan_matcher.h"
#include "da_bsp_planner/core/models/observation_model.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp {

struct LaserModelOptions {
  BeamModelOptions beams;  // beams.effective_beams tempers the DA update (every scan)
  // The global search's tempering: its hypotheses are far-apart places, each found by an exhaustive
  // search, where the update's are the few a local search found near the prior; measured best at 8
  // and 4 (docs/calibration.md). 0: every return independent.
  double global_effective_beams = 8.0;
  ScanMatcherOptions matcher;
  double match_basin = 0.3;          // [m] position sigma up to which a scan match from the mean converges
  double search_step = 0.25;         // [m] translation step of the per-scene correlative search
  double search_yaw_step = 0.05;     // [rad]
  double local_search_extent = 3.0;  // [prior sigmas] the local search covers the scene this far about the prior
  int local_search_beams = 30;       // returns scored in the local search (the global one's: GlobalSearchOptions)
  int max_search_poses = 20000;      // the step grows to stay under this
  int search_starts = 3;             // distinct starts (1 m or 0.5 rad apart) the search gives a scene
  double range_noise = 0.01;         // [m] std. dev. of simulated range noise
  double min_clearance = 0.15;       // [m] planning's simulated poses keep the base this far from obstacles

  void validate() const;
};

// The laser of the package's simulator (aliased_world_sim): ray-cast on the exact map with
// independent noise, so its returns are independent evidence (no tempering; the calibrate tool's sim
// data set). config/simulated_laser.yaml says the same to the node.
LaserModelOptions simulatedLaserOptions();

class LaserModel;

// p(z | x, A_i) for one scan. Borrows its model, which must outlive it.
class LaserLikelihood final : public ObservationLikelihood {
 public:
  LaserLikelihood(const LaserModel& model, const LaserScan& scan);
  double logLikelihood(const Eigen::VectorXd& x, int scene) const override;
  LocalPosterior solve(const Gaussian& prior, int scene) const override;
  std::vector<LocalPosterior> solveAll(const Gaussian& prior, int scene) const override;
  // A degenerate match: its loose direction's profile (LooseProfile) instead of Laplace's curvature.
  void refine(const Gaussian& prior, int scene, LocalPosterior* local) const override;
  void score(int scene, LocalPosterior* local) const override;

  // The tempered log-likelihood of the returns marked repeated (setRepeated), at the whole scan's
  // tempering: the share of logLikelihood they make.
  double repeatedLogLikelihood(const Eigen::VectorXd& x, int scene) const override;
  // Marks the returns of beams() whose part of the scene an earlier update weighed (one flag per point).
  void setRepeated(const std::vector<bool>& repeated);

  // Solves of one update, per likelihood: not for concurrent solves on one likelihood.
  const BeamSet& beams() const { return beams_; }
  const std::string& error() const { return error_; }  // why the scan was rejected, if it was

 private:
  // The best `count` distinct starts of the correlative search over the scene within the prior's gate.
  std::vector<Pose2> searchStarts(const Gaussian& prior, int scene, int count) const;
  // Whether a plain match from the mean suits (the mean in the scene, the prior within the basin).
  bool matchFromMean(const Gaussian& prior, int scene) const;
  // The match from `start`, bound_only with its log-likelihood's bound (none when the match lands on
  // one of `found`: a duplicate its caller drops).
  LocalPosterior solveFrom(const Gaussian& prior, int scene, const Pose2& start,
                           const std::vector<LocalPosterior>& found = {}) const;
  // Whether two optima of one scene's search are one hypothesis.
  bool samePosterior(const LocalPosterior& a, const LocalPosterior& b) const;

  const LaserModel& model_;
  BeamSet beams_;
  BeamSet search_beams_;
  BeamSet repeated_;  // the returns of beams_ marked repeated
  std::string error_;
  // Earlier solves: a scene whose search starts at an optimum already found from the same prior
  // would converge to it again, so it shares that posterior (its weight still takes its own E[P]).
  struct Solved {
    Gaussian prior;
    int floor;
    LocalPosterior local;
    bool bounded;  // local.log_likelihood is set: its bound where local.bound_only
  };
  mutable std::vector<Solved> solved_;
};

class LaserModel final : public ObservationModel {
 public:
  // `layout` gives the beam angles and range limits of simulated scans; the world is borrowed.
  LaserModel(const World& world, const Pose2& base_to_laser, LaserScan layout, LaserModelOptions options);

  std::unique_ptr<LaserLikelihood> bind(const LaserScan& scan) const;
  std::unique_ptr<ObservationLikelihood> simulate(const Eigen::VectorXd& x, int scene, std::mt19937_64& rng) const override;
  // The base on a known free cell of its floor, at least min_clearance from the nearest obstacle.
  bool admissible(const Eigen::VectorXd& x, int floor) const override;
  // The noise-free scan from base pose x on a floor.
  LaserScan expectedScan(const Pose2& x, int floor) const;

  const World& world() const { return world_; }
  const Pose2& baseToLaser() const { return base_to_laser_; }
  const BeamModel& beamModel() const { return beam_model_; }
  const LaserScan& layout() const { return layout_; }
  // Whether this model is the one for a laser at `base_to_laser` taking scans of `layout`'s count,
  // angles and limits (mount within 1 mm and 1 mrad): else a new model, so that planning simulates the
  // laser the robot has now.
  bool isFor(const Pose2& base_to_laser, const LaserScan& layout) const;
  const ScanMatcher& matcher() const { return matcher_; }
  const LaserModelOptions& options() const { return options_; }

  // A floor's score of one return ending anywhere in a cell: the beam model (logBeam) of the
  // likelihood field at the cell's centre. The per-scene search reads it with one load per return,
  // where bilinear interpolation and the beam model had been a third of a plan's time.
  struct ScoreGrid {
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();
    double resolution = 1.0;
    int width = 0, height = 0;
    float outside = 0.0f;  // beyond the map: the field's max_distance
    std::vector<float> values;
  };
  const ScoreGrid& scoreGrid(int floor) const { return score_grids_.at(floor); }

 private:
  const World& world_;
  Pose2 base_to_laser_;
  LaserScan layout_;
  LaserModelOptions options_;
  BeamModel beam_model_;
  ScanMatcher matcher_;
  std::vector<ScoreGrid> score_grids_;  // per floor
};

}  // namespace da_bsp
