#include "da_bsp_planner/core/inference/belief_tracker.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <stdexcept>

#include "da_bsp_planner/core/common/same_place.h"
#include "da_bsp_planner/core/common/validation.h"
#include "da_bsp_planner/core/inference/input_checks.h"

namespace da_bsp {

void BeliefTrackerOptions::validate() const {
  requirePositive("update_min_d", update_min_d);
  requirePositive("update_min_a", update_min_a);
  requirePositive("fit_distance", fit_distance);
  requirePositive("explained_smoothing", explained_smoothing);
  if (explained_smoothing > 1.0) throw std::invalid_argument("explained_smoothing must be at most 1");
  requirePositive("explained_slow_smoothing", explained_slow_smoothing);
  if (explained_slow_smoothing > 1.0) throw std::invalid_argument("explained_slow_smoothing must be at most 1");
  requirePositive("explained_drop", explained_drop);
  requireNonNegative("lost_explained", lost_explained);
  if (!(lost_explained < 1.0)) throw std::invalid_argument("lost_explained must be below 1");
  requireOpenUnit("recovery_share", recovery_share);
  if (!(confirm_weight >= 0.0 && confirm_weight < 1.0)) throw std::invalid_argument("confirm_weight must be in [0, 1)");
  requireAtLeast("recovery_cooldown", recovery_cooldown, 0);
  requireAtLeast("mount_alarm_recoveries", mount_alarm_recoveries, 0);
  requireAtLeast("mount_alarm_window", mount_alarm_window, 1);
  requireAtMost("mount_alarm_window", mount_alarm_window, 100000, "updates");
  requireNonNegative("view_cell", view_cell);
  // A cell index of a building 1e6 m across must fit 32 bits (repeatedReturns).
  if (view_cell != 0.0 && !(view_cell >= 1e-3 && view_cell <= 1e3))
    throw std::invalid_argument("view_cell must be 0 (off) or 0.001 to 1000 m, got " + std::to_string(view_cell));
  requireAtLeast("view_memory", view_memory, 1);
  if (!(max_unrepresented >= 0.0 && max_unrepresented <= 1.0)) throw std::invalid_argument("max_unrepresented must be in [0, 1]");
  requirePositive("unseen_speed", unseen_speed);
  requirePositive("unseen_yaw_rate", unseen_yaw_rate);
  requireAtLeast("look_alike_window", look_alike_window, 0);
  requireAtMost("look_alike_window", look_alike_window, 1000, "updates kept in memory");
  requireNonNegative("look_alike_margin", look_alike_margin);
  if (!(look_alike_floor >= 0.0 && look_alike_floor < 1.0)) throw std::invalid_argument("look_alike_floor must be in [0, 1)");
  update.validate();
  global.validate();
}

BeliefTrackerOptions simulatedTrackerOptions() {
  BeliefTrackerOptions o;
  o.view_cell = 0.0;
  o.confirm_weight = 0.0;
  o.look_alike_window = 0;
  return o;
}

double expectedReturnLogLikelihood(const BeamModel& model) {
  const BeamModelOptions& o = model.options();
  // E over d ~ N(0, sigma) by the midpoint rule on +-6 sigma.
  const int n = 600;
  const double h = 12.0 / n;
  double hit = 0.0;
  for (int k = 0; k < n; ++k) {
    const double u = -6.0 + (k + 0.5) * h;
    hit += h * std::exp(-0.5 * u * u) / std::sqrt(2.0 * M_PI) * model.logBeam(u * o.sigma_hit);
  }
  const double random = std::log(o.z_rand / o.laser_range_max);
  const double share_hit = o.z_hit / (o.z_hit + o.z_rand);  // among returns (z_max is no return)
  return share_hit * hit + (1.0 - share_hit) * random;
}

BeliefTracker::BeliefTracker(const SceneEvents& events, const Se2MotionModel& motion, BeliefTrackerOptions options)
    : events_(events), motion_(motion), options_(std::move(options)) {
  options_.validate();
  state_.recent = RecentScans(static_cast<std::size_t>(options_.look_alike_window));
}

void BeliefTracker::setBelief(Gmm belief) {
  checkGmm(belief, 3);
  normalize(belief);
  for (const Component& c : belief.components)
    if (c.floor < 0 || c.floor >= static_cast<int>(events_.world().floors.size()))
      throw std::invalid_argument("belief component on floor " + std::to_string(c.floor) + ", not a floor of the world");
  state_.belief = std::move(belief);
  state_.odom_at_update.reset();
  forgetViews();
  state_.explained_count = 0;
  state_.since_recovery = options_.recovery_cooldown;
  clearMountAlarm();
  state_.unrepresented = 0.0;
  // A belief the user sets supersedes a pending global localization or kidnap.
  state_.global_pending = state_.kidnapped = state_.confirm_pending = false;
  state_.global_prior.reset();
}

void BeliefTracker::clear() {
  forgetViews();
  state_.belief = Gmm();
  state_.unrepresented = 0.0;
  state_.odom_at_update.reset();
  state_.explained_count = 0;
  clearMountAlarm();
  state_.kidnapped = false;
}

bool BeliefTracker::restart(const Gmm& start) {
  if (!start.empty()) {
    setBelief(start);
    return true;
  }
  clear();
  requestGlobalLocalization();
  return false;
}

void BeliefTracker::clearMountAlarm() {
  state_.recoveries.clear();
  state_.turns.clear();
  state_.not_lost = 0;
  state_.mount_suspect = false;
  state_.suspect_recoveries = 0;
}

void BeliefTracker::countRecovery(const LaserModel& laser, const LaserScan& scan, const Pose2& odom,
                                  const GlobalHypotheses& found, TrackStep& step) {
  const int window = options_.mount_alarm_window;
  auto& r = state_.recoveries;
  r.erase(std::remove_if(r.begin(), r.end(), [&](int u) { return state_.updates - u >= window; }), r.end());
  r.push_back(state_.updates);
  if (state_.mount_suspect) {
    ++state_.suspect_recoveries;
    return;
  }
  // A robot off the map recovers as often (the second half of a CARMEN log in a map of its first):
  // only scans that explain clearly better read the other way round tell the mount.
  if (options_.mount_alarm_recoveries <= 0) return;
  std::string why;
  const bool other_mount = fitsAnotherMount(laser, scan, odom, &why);  // every recovery: its turn's fit
  if (static_cast<int>(r.size()) >= options_.mount_alarm_recoveries &&
      (other_mount || readWrongWayRound(laser, scan, found, &why))) {
    state_.mount_suspect = true;
    step.message += "; " + std::to_string(r.size()) + " recoveries in " + std::to_string(window) +
                    " updates found no place that holds, and " + why + ": the laser is likely upside down or its tf wrong";
  }
}

bool BeliefTracker::fitsAnotherMount(const LaserModel& laser, const LaserScan& scan, const Pose2& odom, std::string* why) {
  constexpr double kMinTurn = 0.2;    // [rad] below it the turn pins the mount down too loosely (mount_check.h)
  constexpr int kMaxAge = 30;         // [updates] odometry from further back has drifted too far
  constexpr double kFits = 0.6;       // the other mount explains the scan about as a right pose does
  constexpr double kAgree = 0.1;      // [m] of laser position, each turn from the mount they agree on
  constexpr double kMinError = 0.25;  // [m] a mount this close to the declared one is the declared one
  const std::optional<State::Anchor> a = state_.anchor;
  state_.anchor.reset();  // one turn, one fit
  if (!a || state_.updates - a->update > kMaxAge) return false;
  const Pose2 motion = between(a->odom, odom);
  if (std::abs(motion.yaw) < kMinTurn) return false;
  const auto z = laser.bind(scan);
  const Pose2& declared = laser.baseToLaser();
  const MountFit fit = fitMountAcrossTurn(declared, a->laser, a->floor, motion, [&](const Pose2& x, int floor) {
    Component c;
    c.mean = x.vector();
    c.floor = floor;
    return explainedAt(laser, z->beams(), c);
  });
  // Explained near some mount's prediction (a turn onto a part of the map that holds); how well the
  // declared mount does is not the test: the explained scale saturates a few centimetres from the
  // optimum, where a small turn moves a laser 0.6 m off by 0.14 m. The matched pose is.
  if (!(fit.explained >= kFits)) return false;
  // The laser's pose after the turn as the scan matcher puts it (the fit's grid only starts it).
  const Pose2 start = compose(fit.laser_after, inverse(declared));
  const Gaussian prior{start.vector(), Eigen::Vector3d(0.04, 0.04, 0.0025).asDiagonal()};
  const ScanMatch m = laser.matcher().match(z->beams(), *laser.world().floors[a->floor].field, prior, start);
  if (m.posterior.mean.size() != 3) return false;
  // The last kTurns turns since the tracker last went a window without being lost (clearMountAlarm):
  // a wrong mount keeps it lost, but the turns that show it may lie more than a window apart.
  constexpr std::size_t kTurns = 10;
  auto& turns = state_.turns;
  turns.push_back(TurnObservation{a->laser, compose(Pose2::fromVector(m.posterior.mean), declared), motion});
  if (turns.size() > kTurns) turns.erase(turns.begin());
  const std::optional<MountEstimate> e = estimateMount(turns, declared.yaw, options_.mount_alarm_recoveries - 1, kAgree);
  if (!e || std::hypot(e->mount.x - declared.x, e->mount.y - declared.y) < kMinError) return false;
  char text[200];
  std::snprintf(
      text, sizeof text,
      "the scans after %d turns fit a laser at (%.2f, %.2f) m in the base frame (within %.2f m), not the tf's (%.2f, %.2f)",
      e->turns, e->mount.x, e->mount.y, e->worst_residual, declared.x, declared.y);
  *why = text;
  return true;
}

bool BeliefTracker::lost() const {
  if (!hasBelief() || state_.explained_count == 0) return false;
  // The slow average needs a few scans before a drop from it means anything.
  constexpr int kWarmUp = 5;
  return state_.explained < options_.lost_explained ||
         (state_.explained_count >= kWarmUp && state_.explained < state_.explained_slow - options_.explained_drop);
}

void BeliefTracker::measureFit(const LaserModel& laser, const LaserLikelihood& z, TrackStep& step) {
  const BeamSet& beams = z.beams();
  if (beams.points.empty() || state_.belief.empty()) return;
  const Component& h = heaviest(state_.belief);
  const Floor& floor = laser.world().floors[h.floor];
  const Pose2 x = Pose2::fromVector(h.mean);
  std::size_t near = 0;
  for (const Eigen::Vector2d& p : beams.points) {
    const Pose2 end = compose(x, Pose2{p.x(), p.y(), 0.0});
    near += floor.field->bilinear(end.x, end.y) <= options_.fit_distance;
  }
  step.scan_fit = static_cast<double>(near) / beams.points.size();
  step.explained = explainedAt(laser, beams, h);
}

double BeliefTracker::explainedAt(const LaserModel& laser, const BeamSet& beams, const Component& c) {
  if (beams.points.empty()) return 0.0;
  const Floor& floor = laser.world().floors[c.floor];
  const BeamModel& bm = laser.beamModel();
  const double n = static_cast<double>(beams.points.size());
  // By what the map holds: a scan that reaches into what the map never saw is not explained by it.
  const double per_return = bm.logLikelihood(beams, Pose2::fromVector(c.mean), *floor.field, floor.raycaster.get(), false) /
                            (bm.tempering(beams.points.size()) * n);
  return explainedScale(laser, per_return);
}

bool BeliefTracker::readWrongWayRound(const LaserModel& laser, const LaserScan& scan, const GlobalHypotheses& found,
                                      std::string* why) {
  // The ranges reversed: the scan as a laser upside down (or turning the other way) took it. It must
  // explain its best place clearly better than the scan as read explains its own: a mirror-image
  // place explains a mirrored scan too, within a few tenths (willow).
  constexpr double kMargin = 0.2;  // on the explained scale (0 noise .. 1 a right pose)
  LaserScan reversed = scan;
  std::reverse(reversed.ranges.begin(), reversed.ranges.end());
  const GlobalHypotheses other = searchGlobally(laser, reversed);
  if (other.belief.empty()) return false;
  const double as_read = found.belief.empty() ? 0.0 : explainedAt(laser, laser.bind(scan)->beams(), heaviest(found.belief));
  const double as_reversed = explainedAt(laser, laser.bind(reversed)->beams(), heaviest(other.belief));
  if (why)
    *why = "read the other way round the scan explains its best place " + numberText(as_reversed) + " against " +
           numberText(as_read);
  return as_reversed > as_read + kMargin;
}

double BeliefTracker::explainedScale(const LaserModel& laser, double per_return) {
  const BeamModel& bm = laser.beamModel();
  const double random = std::log(bm.options().z_rand / bm.options().laser_range_max);
  if (!right_explained_ || explained_laser_ != &laser) {  // once per laser model, not per scan
    right_explained_ = expectedReturnLogLikelihood(bm);
    explained_laser_ = &laser;
  }
  return std::clamp((per_return - random) / (*right_explained_ - random), 0.0, 2.0);
}

int BeliefTracker::holdLookAlikes(const LaserModel& laser, const Pose2& odom, const Gmm& before) {
  const GlobalSearchOptions& g = options_.global;
  const auto same = [&g](const Component& a, const Component& b) {
    return a.floor == b.floor && samePlace(a.mean, b.mean, {g.min_separation, g.min_separation_yaw});
  };
  std::vector<Component>& held = state_.belief.components;
  // The places of the belief, heaviest first: a place is its heaviest component and those near it.
  std::vector<std::size_t> order(held.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&held](std::size_t a, std::size_t b) { return held[a].weight > held[b].weight; });
  struct Place {
    std::size_t at;
    double weight = 0.0;
    std::vector<std::size_t> members;
  };
  std::vector<Place> places;
  for (std::size_t k : order) {
    auto it = std::find_if(places.begin(), places.end(), [&](const Place& p) { return same(held[k], held[p.at]); });
    if (it == places.end()) it = places.insert(places.end(), Place{k, 0.0, {}});
    it->weight += held[k].weight;
    it->members.push_back(k);
  }
  // What this update dropped is carried for the window; what the belief holds again is not.
  auto& dropped = state_.dropped;
  for (const Component& c : before.components) {
    const auto near = [&](const Component& h) { return same(c, h); };
    if (std::none_of(held.begin(), held.end(), near) &&
        std::none_of(dropped.begin(), dropped.end(), [&](const State::Dropped& d) { return same(c, d.place); }))
      dropped.push_back({c, 0});
  }
  dropped.erase(std::remove_if(dropped.begin(), dropped.end(),
                               [&](const State::Dropped& d) {
                                 return std::any_of(held.begin(), held.end(),
                                                    [&](const Component& h) { return same(d.place, h); });
                               }),
                dropped.end());
  if (places.empty()) return 0;
  const BeamModel& bm = laser.beamModel();
  const auto score = [&](const Component& c) {
    const Floor& floor = laser.world().floors[c.floor];
    return explainedScale(laser, state_.recent.perReturn(bm, floor, Pose2::fromVector(c.mean), odom));
  };
  std::vector<double> place_score(places.size()), dropped_score(dropped.size());
  double best = -1.0;
  for (std::size_t p = 0; p < places.size(); ++p) best = std::max(best, place_score[p] = score(held[places[p].at]));
  for (std::size_t d = 0; d < dropped.size(); ++d) best = std::max(best, dropped_score[d] = score(dropped[d].place));
  const double least = options_.look_alike_floor * places.front().weight, bar = best - options_.look_alike_margin;
  int n = 0;
  for (std::size_t p = 1; p < places.size(); ++p) {
    if (place_score[p] < bar || places[p].weight >= least || !(places[p].weight > 0.0)) continue;
    for (std::size_t k : places[p].members) held[k].weight *= least / places[p].weight;
    ++n;
  }
  std::vector<State::Dropped> kept;
  for (std::size_t d = 0; d < dropped.size(); ++d) {
    if (dropped_score[d] >= bar) {
      Component c = dropped[d].place;
      c.weight = least;
      held.push_back(std::move(c));
      ++n;
    } else {
      kept.push_back(dropped[d]);
    }
  }
  dropped = std::move(kept);
  if (n > 0) normalize(state_.belief);
  return n;
}

GlobalHypotheses BeliefTracker::searchGlobally(const LaserModel& laser, const LaserScan& scan) {
  if (!searcher_ || &searcher_->source() != &laser) searcher_ = std::make_unique<GlobalSearcher>(laser, events_, options_.global);
  return searcher_->search(scan);
}

void BeliefTracker::requestGlobalLocalization(std::optional<Component> prior) {
  if (prior) {
    Gmm check;
    check.components = {*prior};
    checkGmm(check, 3);
  }
  state_.global_pending = true;
  state_.global_prior = std::move(prior);
}

bool BeliefTracker::setInitialPose(const Component& pose) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> xy(pose.cov.topLeftCorner<2, 2>());
  const bool wide = std::sqrt(std::max(xy.eigenvalues().maxCoeff(), 0.0)) > options_.global.min_separation ||
                    std::sqrt(std::max(pose.cov(2, 2), 0.0)) > options_.global.min_separation_yaw;
  if (!wide) {
    Gmm g;
    g.components = {pose};
    setBelief(std::move(g));
    return false;
  }
  requestGlobalLocalization(pose);  // checks the component first: a refused pose loses nothing
  clear();
  return true;
}

void BeliefTracker::missedMotion(double gap_before, double gap_now) {
  if (!(gap_now > gap_before) || !(gap_before >= 0.0) || !std::isfinite(gap_now)) return;
  const double t2 = gap_now * gap_now - gap_before * gap_before;
  const double xy = options_.unseen_speed * options_.unseen_speed * t2;
  const double yaw = options_.unseen_yaw_rate * options_.unseen_yaw_rate * t2;
  for (Component& c : state_.belief.components) c.cov += Eigen::Vector3d(xy, xy, yaw).asDiagonal();
  state_.update_pending = true;
}

void BeliefTracker::reportKidnap() {
  state_.odom_at_update.reset();
  forgetViews();
  state_.kidnapped = true;
}

namespace {

// The weight of the heaviest place: the heaviest component with those within the global search's
// separation of it (one place, as the search tells places apart).
double placeWeight(const Gmm& belief, const GlobalSearchOptions& g) {
  const Component& h = heaviest(belief);
  double w = 0.0;
  for (const Component& c : belief.components)
    if (c.floor == h.floor && samePlace(c.mean, h.mean, {g.min_separation, g.min_separation_yaw})) w += c.weight;
  return w;
}

// A belief the tracker may keep: components with finite means, covariances, weights.
bool usable(const Gmm& gmm) {
  if (gmm.empty()) return false;
  try {
    checkGmm(gmm, 3);
  } catch (const std::exception&) {
    return false;
  }
  for (const Component& c : gmm.components)
    if (std::abs(c.mean[0]) > kMaxCoordinate || std::abs(c.mean[1]) > kMaxCoordinate) return false;
  return true;
}

}  // namespace

TrackStep BeliefTracker::onScan(const LaserModel& laser, const LaserScan& scan, const Pose2& odom) {
  // Transactional: an update that throws or leaves a belief that is not finite and valid changes
  // nothing but the odometry reference (sensor data must never abort the node or poison the belief).
  const State before = state_;
  TrackStep result;
  pending_cells_.clear();
  try {
    result = step(laser, scan, odom);
    if (result.updated && !usable(state_.belief)) throw std::runtime_error("the update gave an invalid belief");
    if (result.updated) {  // the scan's cells are seen from now on
      ++views_;
      for (std::int64_t cell : pending_cells_) seen_[cell] = views_;
      if (seen_.size() > 20000) {  // forget what the memory no longer holds
        for (auto it = seen_.begin(); it != seen_.end();)
          it = views_ - it->second >= options_.view_memory ? seen_.erase(it) : std::next(it);
      }
    }
  } catch (const std::exception& e) {
    const bool anchored = before.odom_at_update.has_value();
    state_ = before;
    if (anchored) state_.odom_at_update = odom;
    result = TrackStep();
    result.rejected = true;
    result.message = std::string("update rejected, previous belief kept: ") + e.what();
  }
  result.mount_suspect = mountSuspect();
  return result;
}

void BeliefTracker::globalStep(const LaserModel& laser, const LaserScan& scan, const Pose2& odom, TrackStep& step) {
  state_.global_pending = false;
  clearMountAlarm();
  GlobalHypotheses found = searchGlobally(laser, scan);
  step.global_dropped_mass = found.dropped_mass;
  const bool unconstrained = !state_.global_prior;  // a user's wide initial pose bounds the search: no confirming beyond it
  if (state_.global_prior) {
    // Weighted by the prior's density; outside its 99.9% region (chi2, 3 dof) left out.
    const Component& p = *state_.global_prior;
    const Eigen::Matrix3d info = p.cov.inverse();
    Gmm inside;
    for (Component c : found.belief.components) {
      Eigen::Vector3d d = c.mean - p.mean;
      d[2] = wrapAngle(d[2]);
      const double m2 = d.dot(info * d);
      if (c.floor != p.floor || m2 > 16.27) continue;
      c.weight *= std::exp(-0.5 * m2);
      inside.components.push_back(std::move(c));
    }
    double mass = 0.0;
    for (const Component& c : inside.components) mass += c.weight;
    if (!(mass > 0.0)) {
      inside.components = {p};
      step.message = "no global hypothesis inside the initial pose's region: the initial pose is the belief";
    } else {
      step.message = std::to_string(inside.size()) + " global hypotheses inside the initial pose's region";
    }
    normalize(inside);
    found.belief = std::move(inside);
    state_.global_prior.reset();
  } else if (found.belief.empty()) {
    step.message = "global localization found nothing in this scan";
    return;
  } else {
    step.message = std::to_string(found.belief.size()) + " global hypotheses (" + std::to_string(found.within_ratio) +
                   " within the evidence ratio)";
  }
  state_.belief = found.belief;
  step.hypotheses = found.belief.size();
  state_.unrepresented = step.unrepresented = found.dropped_mass;
  state_.since_search = 0;
  state_.odom_at_update = odom;
  state_.explained_count = 0;
  state_.since_recovery = options_.recovery_cooldown;
  state_.kidnapped = false;
  state_.confirm_pending = unconstrained;
  step.updated = step.global = step.informative = true;
  const auto z = laser.bind(scan);
  seen_.clear();  // a new belief: what it was found from is its first view
  repeatedReturns(*z, odom);
  state_.recent.clear();
  state_.dropped.clear();
  if (options_.look_alike_window > 0) {
    state_.recent.add(z->beams(), odom);
    step.held_look_alikes = holdLookAlikes(laser, odom, Gmm());
  }
  measureFit(laser, *z, step);
}

TrackStep BeliefTracker::step(const LaserModel& laser, const LaserScan& scan, const Pose2& odom) {
  TrackStep step;
  const std::string why = checkScan(scan);
  if (!why.empty()) {
    step.message = why;
    return step;
  }
  if (state_.global_pending) {
    globalStep(laser, scan, odom, step);
    if (step.updated) return step;
  }
  if (state_.belief.empty()) return step;
  const Pose2 delta = state_.odom_at_update ? between(*state_.odom_at_update, odom) : Pose2{};
  if (!state_.update_pending && state_.odom_at_update && std::hypot(delta.x, delta.y) < options_.update_min_d &&
      std::abs(delta.yaw) < options_.update_min_a)
    return step;
  state_.update_pending = false;  // restored with the rest of the state if this update is rejected
  const Gmm propagated = propagate(delta);
  const auto z = laser.bind(scan);
  const std::vector<bool> repeated = repeatedReturns(*z, odom);
  if (!repeated.empty()) {
    z->setRepeated(repeated);
    step.repeated_share = static_cast<double>(std::count(repeated.begin(), repeated.end(), true)) / repeated.size();
  }
  const UpdateResult r = update(propagated, *z, events_, StateSpace::se2(), options_.update);
  state_.belief = r.posterior;  // the propagated prior when no hypothesis explained the scan
  // The places not held explain the scan as well as the best held hypothesis (see the header).
  const double u = state_.unrepresented;
  if (r.informative && u > 0.0 && u < 1.0 && std::isfinite(r.log_best)) {
    const double held = std::log1p(-u) + r.log_evidence, missing = std::log(u) + r.log_best;
    state_.unrepresented = 1.0 / (1.0 + std::exp(held - missing));
  }
  state_.odom_at_update = odom;
  step.updated = true;
  step.informative = r.informative;
  step.hypotheses = r.hypotheses;
  step.pruned_mass = r.pruned_mass;
  if (!r.informative) step.message = r.message;
  measureFit(laser, *z, step);
  averageExplained(r.informative ? step.explained : 0.0);  // a scan nothing explains explains nothing
  ++state_.since_recovery;
  ++state_.since_search;
  searchAfterUpdate(laser, scan, odom, step);
  // A well-explained update: where the laser is, for the mount check across the next turn.
  constexpr double kAnchorExplained = 0.7;
  if (r.informative && !step.recovered && !lost() && step.explained >= kAnchorExplained) {
    // The laser's pose as the scan puts it: the update's mean leans on the odometry's prediction,
    // which a wrong mount makes wrong after every turn.
    const Component& h = heaviest(state_.belief);
    const Gaussian wide{h.mean, Eigen::Vector3d(0.09, 0.09, 0.01).asDiagonal()};
    const ScanMatch m = laser.matcher().match(z->beams(), *laser.world().floors[h.floor].field, wide, Pose2::fromVector(h.mean));
    if (m.posterior.mean.size() == 3)
      state_.anchor =
          State::Anchor{compose(Pose2::fromVector(m.posterior.mean), laser.baseToLaser()), odom, h.floor, state_.updates};
  }
  if (options_.look_alike_window > 0 && r.informative) {
    state_.recent.add(z->beams(), odom);
    step.held_look_alikes = holdLookAlikes(laser, odom, propagated);
  }
  step.unrepresented = state_.unrepresented;
  return step;
}

Gmm BeliefTracker::propagate(const Pose2& delta) {
  Gmm propagated = state_.belief;
  for (Component& c : propagated.components) {
    const Gaussian g = motion_.propagate(c.gaussian(), delta.vector());
    c.mean = g.mean;
    c.cov = g.cov;
  }
  for (State::Dropped& d : state_.dropped) {  // carried as the belief is; forgotten after the window
    const Gaussian g = motion_.propagate(d.place.gaussian(), delta.vector());
    d.place.mean = g.mean;
    d.place.cov = g.cov;
    ++d.age;
  }
  state_.dropped.erase(std::remove_if(state_.dropped.begin(), state_.dropped.end(),
                                      [this](const State::Dropped& d) { return d.age > options_.look_alike_window; }),
                       state_.dropped.end());
  return propagated;
}

void BeliefTracker::averageExplained(double explained) {
  // Plain averages until the exponential ones' windows fill, so that the first scans set the level.
  ++state_.explained_count;
  const double fast = std::max(1.0 / state_.explained_count, options_.explained_smoothing);
  const double slow = std::max(1.0 / state_.explained_count, options_.explained_slow_smoothing);
  state_.explained = (1.0 - fast) * state_.explained + fast * explained;
  state_.explained_slow = (1.0 - slow) * state_.explained_slow + slow * explained;
}

void BeliefTracker::searchAfterUpdate(const LaserModel& laser, const LaserScan& scan, const Pose2& odom, TrackStep& step) {
  ++state_.updates;
  state_.not_lost = lost() ? 0 : state_.not_lost + 1;
  if (state_.not_lost >= options_.mount_alarm_window) clearMountAlarm();
  // Past the mount alarm each recovery doubles the wait: a laser read wrong is not fixed by searching
  // every few seconds, and a robot off the map still finds it again.
  const int cooldown = options_.recovery_cooldown << std::min(state_.suspect_recoveries, 5);
  if (options_.recover && (state_.kidnapped || (lost() && state_.since_recovery > cooldown))) {
    const bool kidnapped = state_.kidnapped;
    state_.kidnapped = false;
    const GlobalHypotheses found = searchGlobally(laser, scan);
    step.global_dropped_mass = found.dropped_mass;
    if (!found.belief.empty()) {
      joinGlobal(found, options_.recovery_share, state_.unrepresented * (1.0 - options_.recovery_share));
      // The places that joined were not weighed on the scans before: the next ones count in full.
      seen_.clear();
      step.recovered = true;
      state_.recent.clear();  // lost or kidnapped: the scans before may be of another place
      state_.dropped.clear();
      step.message = std::string(kidnapped ? "kidnapped" : "lost (explained " + std::to_string(state_.explained) + ")") + ": " +
                     std::to_string(found.belief.size()) + " global hypotheses joined the belief";
      if (!kidnapped) countRecovery(laser, scan, odom, found, step);
      state_.since_recovery = 0;
      state_.confirm_pending = true;
    }
  } else if (state_.confirm_pending && options_.confirm_weight > 0.0 &&
             (1.0 - state_.unrepresented) * placeWeight(state_.belief, options_.global) > options_.confirm_weight) {
    // See the header: before a searched belief says `localized`, a search of this scan.
    state_.confirm_pending = false;
    const GlobalHypotheses found = searchGlobally(laser, scan);
    step.global_dropped_mass = found.dropped_mass;
    if (!found.belief.empty()) {
      const double share = 1.0 - options_.confirm_weight;  // what the belief does not claim yet
      joinGlobal(found, share, state_.unrepresented * (1.0 - share));
      seen_.clear();
      step.confirmed = true;
      step.message = "confirming: " + std::to_string(found.belief.size()) + " global hypotheses of this scan joined the belief";
    }
  } else if (state_.unrepresented > options_.max_unrepresented && state_.since_search >= options_.recovery_cooldown) {
    // Places not held: search this scan again, its hypotheses get the unrepresented weight.
    const GlobalHypotheses found = searchGlobally(laser, scan);
    step.global_dropped_mass = found.dropped_mass;
    state_.since_search = 0;
    if (!found.belief.empty()) {
      const double before = state_.unrepresented;
      researchUnrepresented(found);
      step.researched = true;
      step.message = std::to_string(found.belief.size()) + " global hypotheses joined with the unrepresented weight " +
                     std::to_string(before) + " (now " + std::to_string(state_.unrepresented) + ")";
    }
  }
}

std::vector<bool> BeliefTracker::repeatedReturns(const LaserLikelihood& z, const Pose2& odom) {
  if (!(options_.view_cell > 0.0)) return {};
  const std::vector<Eigen::Vector2d>& points = z.beams().points;
  std::vector<bool> repeated(points.size(), false);
  const double c = std::cos(odom.yaw), s = std::sin(odom.yaw), inv = 1.0 / options_.view_cell;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double x = odom.x + c * points[k].x() - s * points[k].y();
    const double y = odom.y + s * points[k].x() + c * points[k].y();
    const double fx = std::floor(x * inv), fy = std::floor(y * inv);
    if (!(std::abs(fx) < 2e9 && std::abs(fy) < 2e9)) continue;  // odometry far beyond any building: not a cell
    const auto ix = static_cast<std::uint32_t>(static_cast<std::int32_t>(fx));
    const auto iy = static_cast<std::uint32_t>(static_cast<std::int32_t>(fy));
    const auto cell = static_cast<std::int64_t>((static_cast<std::uint64_t>(ix) << 32) | iy);
    const auto it = seen_.find(cell);
    repeated[k] = it != seen_.end() && views_ - it->second < options_.view_memory;
    pending_cells_.push_back(cell);
  }
  return repeated;
}

void BeliefTracker::joinGlobal(const GlobalHypotheses& found, double share, double carried) {
  // Total mass 1: the held components keep their part of 1 - share of what is held, the search's
  // hypotheses get `share` less the part their own cap dropped, which is not held; neither is `carried`.
  const double held = (1.0 - state_.unrepresented) * (1.0 - share);
  for (Component& c : state_.belief.components) c.weight *= held;
  for (Component c : found.belief.components) {
    c.weight *= share * (1.0 - found.dropped_mass);
    state_.belief.components.push_back(std::move(c));
  }
  capAndKeepUnrepresented(held + share * (1.0 - found.dropped_mass), carried + share * found.dropped_mass);
}

void BeliefTracker::researchUnrepresented(const GlobalHypotheses& found) {
  // The unrepresented weight goes to the places this search finds, by its evidence: to the held
  // component at a place it finds again (the update weighed the places not held as well as the best
  // held hypothesis, so the pool belongs to whichever places explain the scan), as a new component
  // elsewhere; the part its own cap dropped (found.dropped_mass of it) stays unrepresented.
  const GlobalSearchOptions& g = options_.global;
  const double u = state_.unrepresented, held = 1.0 - u;
  for (Component& c : state_.belief.components) c.weight *= held;
  const std::size_t n_held = state_.belief.components.size();
  for (const Component& c : found.belief.components) {
    const double share = u * (1.0 - found.dropped_mass) * c.weight;
    Component* same = nullptr;
    for (std::size_t k = 0; k < n_held; ++k) {
      Component& h = state_.belief.components[k];
      if (h.floor == c.floor && samePlace(h.mean, c.mean, {g.min_separation, g.min_separation_yaw}) &&
          (!same || h.weight > same->weight))
        same = &h;
    }
    if (same) {
      same->weight += share;
    } else {
      Component fresh = c;
      fresh.weight = share;
      state_.belief.components.push_back(std::move(fresh));
    }
  }
  capAndKeepUnrepresented(1.0 - u * found.dropped_mass, u * found.dropped_mass);
}

void BeliefTracker::capAndKeepUnrepresented(double held, double missing) {
  normalize(state_.belief);
  const double capped = capComponents(state_.belief, static_cast<std::size_t>(options_.update.max_components));
  missing += capped * held;
  held *= 1.0 - capped;
  state_.unrepresented = held + missing > 0.0 ? std::clamp(missing / (held + missing), 0.0, 1.0) : 0.0;
  normalize(state_.belief);
  state_.since_search = 0;
}

}  // namespace da_bsp
