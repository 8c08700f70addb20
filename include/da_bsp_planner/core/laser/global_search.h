// Global hypotheses from one scan over every floor: the GMM prior of a kidnapped robot.
//
// The search is exhaustive over a lattice of poses (positions every `search_resolution`, yaws every
// search_resolution / the longest return, so that no return moves more than a cell between two
// yaws), by branch and bound as in cartographer's FastCorrelativeScanMatcher2D: per floor, grids of
// each return's score (the beam model at `global_search_sigma` on the likelihood field, plus the presence
// prior of the pose's cell) max-pooled over 2^h x 2^h blocks bound the score of every pose in a
// block, so whole blocks are discarded at once; at the finest level the bound covers every pose within
// half a cell and half a yaw step of the lattice pose. Nodes are expanded best first (to within
// 0.01 nats: a bucket queue, first in first out among near ties); the bar is the
// best score reached from below at a visited pose (each return anywhere in its cell); a bound's sum
// stops once the returns left cannot lift it to the bar. The threads share the top nodes out by yaw,
// each with its own bar and an even share of the node budget, so that a scan gives the same
// hypotheses at every run. Guarantee: every pose (not just lattice pose) whose score is within
// log(global_evidence_ratio) (+ a margin for the Laplace term) of the best is in a visited leaf, unless
// the node budget runs out first (`complete` says which); then the best ones were. Visited poses are
// kept per bucket of about the scan matcher's basin (0.35 m x 0.15 rad), ranked by the full model,
// refined by the Ceres scan matcher best first (a budget of max_refine) and weighted by their Laplace
// evidence under the tempered beam model and the presence prior. Every distinct optimum within
// global_evidence_ratio of the best becomes a component, up to global_hypotheses; the mass beyond the
// cap is reported.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/world/scene_events.h"

namespace da_bsp {

struct GlobalSearchOptions {
  double global_evidence_ratio = 1e4;  // keep every optimum whose evidence is at least 1/ratio of the best's
  int global_hypotheses = 32;          // cap on the components; the mass beyond it is dropped and reported
  double search_resolution = 0.1;      // [m] of the lattice
  double global_search_sigma = 0.15;   // [m] sigma_hit of the beam model that scores lattice poses
  int global_search_beams = 48;        // returns scored in the global search
  int max_levels = 6;                  // of the block pyramid (blocks of up to 2^6 cells)
  // Budget of scored search nodes, an even share per thread; past it the search is incomplete.
  long max_search_nodes = 2000000;
  int max_refine = 96;              // places refined by Ceres, best first; up to 4x as many while the rest would hold > 1%
  double min_separation = 1.0;      // [m] hypotheses closer than this (and in yaw) are one
  double min_separation_yaw = 0.5;  // [rad]
  double prior_sigma_xy = 10.0;     // [m] the uninformative prior of the final match
  double prior_sigma_yaw = 3.0;     // [rad]
  // Of the branch and bound. The same scan gives the same hypotheses at every run; where the node
  // budget ends the search, they depend on the count (each thread's share is searched alone).
  int threads = 2;

  void validate() const;
};

struct GlobalHypotheses {
  Gmm belief;                    // empty when the scan has too few returns to localise
  std::size_t within_ratio = 0;  // distinct optima within global_evidence_ratio of the best (kept or not)
  double dropped_mass = 0.0;     // weight of those beyond global_hypotheses or max_refine, before renormalising
  bool complete = true;          // false: the node budget ran out before the search ended
  long nodes = 0;                // search nodes scored
  // [s] of wall time in the branch and bound over the lattice, and in ranking, refining (scan
  // matches) and weighing the places it found: where a search's time goes.
  double lattice_seconds = 0.0, refine_seconds = 0.0;
};

// The per-floor grids of the search, built once per world and model (a few ms per floor).
class GlobalSearcher {
 public:
  // Weighs places with `model`'s laser tempered to its global_effective_beams (a copy of the model
  // when that differs from the DA update's tempering).
  GlobalSearcher(const LaserModel& model, const SceneEvents& events, GlobalSearchOptions options);
  ~GlobalSearcher();
  // Throws std::invalid_argument for a scan checkScan rejects.
  GlobalHypotheses search(const LaserScan& scan) const;
  const GlobalSearchOptions& options() const { return options_; }
  const LaserModel& model() const { return model_; }    // the one that weighs the places
  const LaserModel& source() const { return source_; }  // the one it was built for

 private:
  struct FloorGrids;
  class Search;  // one scan's search, by stage (global_search.cpp)
  const LaserModel& source_;
  std::unique_ptr<LaserModel> tempered_;  // when the global search tempers differently
  const LaserModel& model_;
  const SceneEvents& events_;
  GlobalSearchOptions options_;
  double reach_ = 0.0;  // [m] returns farther from the base are left out of the search (not of the refine)
  float peak_ = 0.0f;   // the highest score of one return (on an obstacle)
  std::vector<std::unique_ptr<FloorGrids>> floors_;
};

// One search with grids built for it.
GlobalHypotheses globalHypotheses(const LaserModel& model, const SceneEvents& events, const LaserScan& scan,
                                  const GlobalSearchOptions& options);

}  // namespace da_bsp
