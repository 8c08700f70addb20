// The inference loop of a localiser, ROS-free: the belief, kept over laser scans and odometry.
// Per scan: gate on odometry travel (update_min_d / update_min_a, as AMCL), propagate every component
// by the odometry increment (Se2MotionModel), run the DA update (association.h), then watch how well
// the mixture explains the scans. A global localization, when requested, replaces the belief.
//
// Lost detection: `explained` is the scan's mean log-likelihood per return at the heaviest mode,
// placed between what the sensor model gives a return that is pure noise (0) and what it expects of a
// return from a right pose (1):
//   explained = (mean_k log p(z_k | x*) - log p_rand) / (E_right[log p(z_k | x)] - log p_rand),
// smoothed over scans twice, as Augmented MCL's w_fast and w_slow (Thrun et al., Probabilistic
// Robotics 8.3.5): a fast average (the last few scans) and a slow one (what this laser in this
// building usually gives). The belief is lost when the fast one falls below `lost_explained` (no mode
// explains what the laser sees: a kidnapped robot, a belief that ran into a wall) or `explained_drop`
// below the slow one (the mode explains the scans markedly worse than it used to: carried to a
// look-alike place that is starting to differ). Then, with `recover`, the global hypotheses of the scan
// join the mixture with `recovery_share` of the weight while the current components stay, and the
// following scans decide between them.
//
// Evidence per newly seen part of the scene: consecutive scans are not independent. Driving along a
// corridor, the robot sees the same walls, the same open door, the same map error from twenty poses in a
// row; multiplied in at every update, one map error moved the weight from the truth to a look-alike 6 m
// away within eight updates on the real Wean Hall log (make realdata). So each update's weights count only
// the returns whose end falls in a cell of the odometry frame (view_cell) that no update of the last
// view_memory updates saw: the others' share of each hypothesis' log-likelihood is taken out of its weight
// (ObservationLikelihood::repeatedLogLikelihood), not out of its pose. A part of the scene seen again
// after the memory, or after a new belief, a recovery or a kidnap, counts again.
//
// Unrepresented mass: a global search that keeps 32 of 201 look-alike places has not ruled out the
// other 169; renormalising the 32 would claim it had (willow, a 3 m laser: the truth among the dropped,
// weight 1.0 on a wrong office after one turn). The weight it drops stays in the belief as
// `unrepresented`, the places the mixture does not hold. Each update weighs them as explaining the scan
// as well as the best hypothesis held (they are look-alikes; nothing observed tells them apart), so
// the mass only moves to them as held hypotheses fail: the reported weight of a mode is its share of
// what is held times (1 - unrepresented), and one lucky survivor of the cap is never `localized`.
// Above `max_unrepresented`, at most every recovery_cooldown updates, the scan is searched again
// (from where the robot has moved or turned to, the look-alikes may be fewer): the unrepresented weight
// goes to the places it finds by their evidence (to a held component at a place found again, as a new
// one elsewhere), and what that search drops in turn stays unrepresented.
//
// Confirmation: a belief found by a search (a global localization, a recovery) is weighed from then on
// only among the places it holds, and a place that explains a map of another time a little better
// than the truth can win among them while the truth, pruned or never found, explains the scans better
// still (freiburg-101, make realdata: `localized` 20 m off after a recovery). So the first time one
// place of such a belief passes `confirm_weight`, that scan is searched again and its places join with
// 1 - confirm_weight of the weight, by their evidence (the held place among them, if the scan fits it); the
// next scans decide between them. A wide initial pose bounds its search: its belief is not confirmed
// beyond it. Off by default (0): since look-alikes are held over time (below) it changes no confidently
// wrong count on the real logs, and leaving one building out chooses 0 in every fold (docs/realdata.md).
//
// Look-alikes held over time: on a map of another time, a look-alike can explain a run of scans a
// little better than the truth (a door the map has closed, shelves moved), and the evidence of each
// scan, multiplied in, prunes the truth and claims the look-alike (freiburg-101, intel: weights of
// 0.91-0.98 on places 5-28 m off). What an old map cannot tell is how well a place explains the scans
// within its error. So every place is scored on the returns of the last `look_alike_window` updates
// (RecentScans, from where the odometry since puts it), on the `explained` scale above; a place within
// `look_alike_margin` of the best keeps at least `look_alike_floor` of the heaviest place's weight (two
// such places: at most 1 / (1 + floor) each, never `localized`), and a place the mixture dropped is
// carried by the odometry for the window and joins again at that floor when it scores so. Once the
// robot sees where they differ, the recent scans tell them apart by more than the margin and the
// floor lets go. The simulator's world is its map (simulatedTrackerOptions: window 0, off).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "da_bsp_planner/core/inference/association.h"
#include "da_bsp_planner/core/inference/mount_check.h"
#include "da_bsp_planner/core/inference/recent_scans.h"
#include "da_bsp_planner/core/laser/global_search.h"
#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/world/scene_events.h"

namespace da_bsp {

struct BeliefTrackerOptions {
  double update_min_d = 0.2;               // [m] odometry translation since the last update that triggers one
  double update_min_a = 0.2;               // [rad] rotation that triggers one
  double fit_distance = 0.2;               // [m] scan_fit counts the returns this close to an obstacle
  double explained_smoothing = 0.3;        // weight of the newest scan in the fast average, (0, 1]
  double explained_slow_smoothing = 0.05;  // in the slow average, (0, 1]
  double lost_explained = 0.45;            // lost below this fast average, [0, 1)
  double explained_drop = 0.15;            // lost this far below the slow average, > 0
  bool recover = true;                     // when lost, add the scan's global hypotheses to the mixture
  double recovery_share = 0.5;             // the weight they get, (0, 1)
  double max_unrepresented = 0.1;          // search again above this unrepresented weight, [0, 1]
  int recovery_cooldown = 5;               // updates to wait after a recovery before the next one
  // mount_alarm_recoveries recoveries within mount_alarm_window updates, and either the recovering
  // scan explains clearly better with its ranges reversed, or the scans after mount_alarm_recoveries - 1
  // of the turns before them fit one other mount (mount_check.h): the laser is likely upside down or
  // its tf wrong (mountSuspect), and each further recovery waits twice as long (up to 32x) until the
  // tracker goes a window without being lost; 0: never.
  int mount_alarm_recoveries = 4;
  int mount_alarm_window = 50;     // [updates], >= 1
  double confirm_weight = 0.0;     // a searched belief's place passing this: search that scan again; 0: never
  double view_cell = 0.5;          // [m] cell of the odometry frame a seen return marks; 0: every
                                   // return of every scan counts, as independent evidence
  int view_memory = 100;           // updates a cell stays seen, >= 1
  double unseen_speed = 1.0;       // [m/s] how fast the robot may have moved while no odometry was usable ...
  double unseen_yaw_rate = 1.0;    // [rad/s] ... and turned (missedMotion), > 0
  int look_alike_window = 10;      // updates whose returns score a place (see above); 0: off
  double look_alike_margin = 0.1;  // a place this close to the best one's score (explained scale), >= 0 ...
  double look_alike_floor = 0.15;  // ... keeps this share of the heaviest place's weight, [0, 1)
  UpdateOptions update;
  GlobalSearchOptions global;

  void validate() const;
};

// The tracker behind the package's simulator (aliased_world_sim on the exact map, the active_loc
// tool): its returns are independent scan after scan too (independent noise on the map itself), so no
// return counts as seen before (view_cell 0), as simulatedLaserOptions() does not temper them;
// config/simulated_laser.yaml says the same to the node. A simulator with map mismatch is a real
// robot's case: the defaults.
BeliefTrackerOptions simulatedTrackerOptions();

struct TrackStep {
  bool updated = false;              // the belief changed (an update or a global localization)
  bool informative = false;          // the update's scan was explained by some hypothesis
  bool global = false;               // a requested global localization replaced the belief
  bool recovered = false;            // lost: global hypotheses joined the mixture
  std::size_t hypotheses = 0;        // components after the update (after a global localization: its hypotheses)
  double pruned_mass = 0.0;          // weight the update's pruning dropped
  double global_dropped_mass = 0.0;  // weight the global search's cap dropped
  double unrepresented = 0.0;        // weight of the places the mixture does not hold, after this scan
  double repeated_share = 0.0;       // of the update's returns, those whose part of the scene was seen before
  bool researched = false;           // the unrepresented weight made the scan be searched again
  bool confirmed = false;            // a searched belief's place passed confirm_weight: the scan was searched again
  int held_look_alikes = 0;          // places the ambiguity floor held (or brought back from the dropped)
  double scan_fit = 0.0;             // share of returns within fit_distance of an obstacle at the heaviest mode
  double explained = 0.0;            // this scan's (see above), before smoothing; above 1 for a scan that fits
                                     // better than the sensor model expects of a right pose
  bool rejected = false;             // the update gave a non-finite or invalid belief: the previous one is kept
  bool mount_suspect = false;        // mountSuspect() after this scan
  std::string message;               // why the scan was not informative, or what the global search found
};

class BeliefTracker {
 public:
  // The events and motion model are borrowed.
  BeliefTracker(const SceneEvents& events, const Se2MotionModel& motion, BeliefTrackerOptions options);

  // Validates (checkGmm) and normalises; throws std::invalid_argument naming the problem. Cancels a
  // pending global localization or kidnap.
  void setBelief(Gmm belief);
  void clear();
  // Starts again, as after a clock jump (every stamp and odometry pose before it belong to another run):
  // from `start` when it has components (as robot_localization resets to its initial state), else from a
  // global localization at the next scan. True: from `start`.
  bool restart(const Gmm& start);
  // Global hypotheses from the next scan replace the belief. With a `prior` (a wide initial pose),
  // they are weighted by its density and those beyond its 99.9% region left out; when none is left
  // the prior itself is the belief.
  void requestGlobalLocalization(std::optional<Component> prior = std::nullopt);
  // The next scan updates the belief even if the robot has not moved (AMCL's request_nomotion_update).
  void requestUpdate() { state_.update_pending = true; }
  // Forget the odometry reference (odometry restarted, time jumped): the next scan re-anchors it.
  void resetOdometry() {
    state_.odom_at_update.reset();
    forgetViews();
  }
  // An initial pose (a user's, e.g. RViz's initialpose): one component when it is narrower than two
  // distinct places (the global search's min_separation, min_separation_yaw); wider, it holds
  // several places and one Gaussian would slide to the nearest match, so it becomes the global
  // hypotheses of the next scan inside it. Throws std::invalid_argument for an invalid component.
  // Returns true when it was split.
  bool setInitialPose(const Component& pose);
  // No usable odometry from `gap_before` to `gap_now` seconds after the last usable message: the robot
  // may have moved unseen, by up to unseen_speed and unseen_yaw_rate, so every component's variance
  // grows from (v gap_before)^2 to (v gap_now)^2 (its sigma with the gap). The next scan with
  // odometry updates without waiting for motion.
  void missedMotion(double gap_before, double gap_now);
  // The robot moved in a way odometry did not follow (odometry jumped, a kidnap): forget the odometry
  // reference, and at the next scan add the global hypotheses as a lost belief does (with `recover`).
  void reportKidnap();
  // The laser model passed to onScan is a new one: the global search's grids are rebuilt for it, and
  // the mount alarm starts over (a corrected tf is its remedy).
  void laserChanged() {
    searcher_.reset();
    right_explained_.reset();
    clearMountAlarm();
  }

  // One scan with the odometry pose at its time, through `laser` (the model of this scan's laser).
  TrackStep onScan(const LaserModel& laser, const LaserScan& scan, const Pose2& odom);

  const Gmm& belief() const { return state_.belief; }
  bool hasBelief() const { return !state_.belief.empty(); }
  bool globalPending() const { return state_.global_pending; }
  const std::optional<Pose2>& odomAtUpdate() const { return state_.odom_at_update; }
  double smoothedExplained() const { return state_.explained; }
  // The weight of the places the mixture does not hold (see above); the belief's weights are shares of
  // the rest, so a mode's weight is w (1 - unrepresented()).
  double unrepresented() const { return state_.unrepresented; }
  double usualExplained() const { return state_.explained_slow; }
  bool lost() const;
  // The scans cannot be right for the mount the laser model declares (an upside-down laser read the
  // right way up, a tf that puts the laser 0.6 m from where it is): recovery after recovery finds no
  // place that holds, and the scans read the other way round explain the map clearly better, or the
  // scans after the turns before the recoveries fit one other mount (see mount_alarm_recoveries). A
  // robot off the map recovers as often, but its scans read reversed explain nothing better, and the
  // mounts that would explain its scans after turns (odometry that slipped) do not agree. Recoveries then back off; a window not
  // lost, a new laser or a global localization clears it.
  bool mountSuspect() const { return state_.mount_suspect; }
  const BeliefTrackerOptions& options() const { return options_; }

 private:
  // The scan's `explained` and scan_fit at the heaviest mode.
  void measureFit(const LaserModel& laser, const LaserLikelihood& z, TrackStep& step);
  // The global search of `laser`, its grids built at the first use.
  GlobalHypotheses searchGlobally(const LaserModel& laser, const LaserScan& scan);
  TrackStep step(const LaserModel& laser, const LaserScan& scan, const Pose2& odom);
  // The belief moved by the odometry `delta` (and the dropped look-alikes carried alike).
  Gmm propagate(const Pose2& delta);
  // The mount alarm's count of a recovery that found `found` for `scan` (mount_alarm_recoveries), and
  // its reset.
  void countRecovery(const LaserModel& laser, const LaserScan& scan, const Pose2& odom, const GlobalHypotheses& found,
                     TrackStep& step);
  // The mount the recovering `scan` fits across the turn since the last well-explained update
  // (fitMountAcrossTurn), kept when it explains the scan clearly better than the declared one; true
  // when mount_alarm_recoveries - 1 of those in the window agree (`why` says on what).
  bool fitsAnotherMount(const LaserModel& laser, const LaserScan& scan, const Pose2& odom, std::string* why);
  // Whether `scan` with its ranges reversed explains the place a global search finds for it clearly
  // better than `scan` explains `found`'s best; `why` says by how much.
  bool readWrongWayRound(const LaserModel& laser, const LaserScan& scan, const GlobalHypotheses& found, std::string* why);
  // `explained` of `beams` at `c`'s mean.
  double explainedAt(const LaserModel& laser, const BeamSet& beams, const Component& c);
  void clearMountAlarm();
  // The fast and slow averages of `explained` with this scan's.
  void averageExplained(double explained);
  // After an update: the recovery search when lost or kidnapped, the confirming search before a
  // searched belief says `localized`, or the re-search of the unrepresented places.
  void searchAfterUpdate(const LaserModel& laser, const LaserScan& scan, const Pose2& odom, TrackStep& step);
  void globalStep(const LaserModel& laser, const LaserScan& scan, const Pose2& odom, TrackStep& step);
  // The global hypotheses of `scan` join the belief with `share` of the weight; the weight they and the
  // components cap drop stays unrepresented (with `carried`, what was unrepresented and is not searched).
  void joinGlobal(const GlobalHypotheses& found, double share, double carried);
  // Above max_unrepresented: the places the search finds take the unrepresented weight over.
  void researchUnrepresented(const GlobalHypotheses& found);
  // Normalises and caps the components; `held` and `missing` are the held and unrepresented weight.
  void capAndKeepUnrepresented(double held, double missing);
  // The returns of `z` whose cell of the odometry frame an update of the last view_memory saw; their
  // cells wait in pending_cells_ until the update is kept.
  std::vector<bool> repeatedReturns(const LaserLikelihood& z, const Pose2& odom);
  void forgetViews() {
    seen_.clear();
    pending_cells_.clear();
    state_.recent.clear();
    state_.dropped.clear();
  }
  // The ambiguity floor (see above) on the belief after this update; `before` are the places the
  // update started from (propagated): those it dropped are carried as state_.dropped.
  int holdLookAlikes(const LaserModel& laser, const Pose2& odom, const Gmm& before);
  // `explained` of a mean log-likelihood per return under `laser`'s beam model.
  double explainedScale(const LaserModel& laser, double per_return);

  const SceneEvents& events_;
  const Se2MotionModel& motion_;
  BeliefTrackerOptions options_;
  // Everything a scan changes, so that a rejected update can restore all of it.
  struct State {
    Gmm belief;
    std::optional<Pose2> odom_at_update;
    bool global_pending = false;
    std::optional<Component> global_prior;  // of the pending global localization
    bool kidnapped = false;                 // recover at the next update, lost or not
    bool update_pending = false;            // requestUpdate: the next scan updates without motion
    double explained = 1.0, explained_slow = 1.0;
    int explained_count = 0;  // scans in the averages since the belief was set
    int since_recovery = 0;
    int updates = 0;              // since the tracker was made
    std::vector<int> recoveries;  // the updates of the recoveries within mount_alarm_window
    int not_lost = 0;             // updates in a row not lost
    bool mount_suspect = false;   // see mountSuspect()
    struct Anchor {
      Pose2 laser, odom;  // the laser's pose (the heaviest mode with the declared mount) and the odometry
      int floor = 0, update = 0;
    };
    std::optional<Anchor> anchor;        // the last well-explained update, for fitsAnotherMount
    std::vector<TurnObservation> turns;  // of the fits since the mount alarm was cleared (fitsAnotherMount)
    int suspect_recoveries = 0;          // recoveries since it was raised (the back-off)
    double unrepresented = 0.0;
    int since_search = 0;          // updates since the last global search
    bool confirm_pending = false;  // the belief came from a search and no place of it passed confirm_weight yet
    RecentScans recent{0};         // the returns of the last look_alike_window updates
    struct Dropped {
      Component place;  // carried by the odometry since it was dropped
      int age = 0;      // updates since
    };
    std::vector<Dropped> dropped;  // places the mixture dropped within the window
  };
  State state_;
  // The odometry frame's cells seen by the returns of recent updates: cell -> the update that saw it
  // last. Outside State: a rejected update only leaves its pending cells uncommitted.
  std::unordered_map<std::int64_t, int> seen_;
  std::vector<std::int64_t> pending_cells_;
  int views_ = 0;  // updates whose cells were committed
  std::unique_ptr<GlobalSearcher> searcher_;
  std::optional<double> right_explained_;        // expectedReturnLogLikelihood of the laser's beam model,
  const LaserModel* explained_laser_ = nullptr;  // of this laser
};

// E[log p(z_k | x)] of one return from a right pose under the beam model: the hit part's distance
// d ~ N(0, sigma_hit) with probability z_hit, a random reading otherwise.
double expectedReturnLogLikelihood(const BeamModel& model);

}  // namespace da_bsp
