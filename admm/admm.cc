// The ADMM coordinator of TEB-VS.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>
#include <vector>

#include "admm/admm_coordinator.h"

namespace tebvs {
namespace {

// The mean of a shape's vertices (at least one): a polygon's reference point.
Vec2 VertexMean(const std::vector<Vec2>& vertices) {
  double x = 0, y = 0;
  for (const Vec2& v : vertices) x += v.x, y += v.y;
  const double n = static_cast<double>(vertices.size());
  return {x / n, y / n};
}

}  // namespace

bool ApproachesStart(const Obstacle& o, const Pose2& start, double distance,
                     double horizon) {
  // The reference point and the size around it (a circle's radius, the
  // farthest endpoint or vertex), without copying the shape: this runs per
  // moving obstacle in every plan.
  Vec2 ref = o.position;  // point, circle
  double size = o.type == Obstacle::Type::kCircle ? o.radius : 0.0;
  auto farthest = [&](const Vec2& v) {
    size = std::max(size, std::hypot(v.x - ref.x, v.y - ref.y));
  };
  if (o.type == Obstacle::Type::kSegment) {
    ref = {0.5 * (o.start.x + o.end.x), 0.5 * (o.start.y + o.end.y)};
    farthest(o.start);
    farthest(o.end);
  } else if (o.type == Obstacle::Type::kPolygon && !o.vertices.empty()) {
    ref = VertexMean(o.vertices);
    for (const Vec2& v : o.vertices) farthest(v);
  }
  // Closest approach of ref + velocity t to the start over t in [0, horizon].
  const double rx = ref.x - start.x(), ry = ref.y - start.y();
  const double vx = o.velocity.x, vy = o.velocity.y;
  const double vv = vx * vx + vy * vy;
  const double towards = -(rx * vx + ry * vy);  // > 0: coming closer
  if (!(vv > 0.0) || !(towards > 0.0)) return false;
  const double t = std::min(towards / vv, horizon);
  return std::hypot(rx + vx * t, ry + vy * t) <= distance + size;
}

InequalityUpdate UpdateInequality(double g, double slack, double multiplier,
                                  double rho) {
  InequalityUpdate u;
  u.slack = std::max(0.0, -g - multiplier / rho);
  // eta + rho (g + v) with v as above, written as max(0, eta + rho g): the same
  // value, and exactly non-negative (the sum form rounds to -1e-16).
  u.multiplier = std::max(0.0, multiplier + rho * g);
  u.primal = std::abs(g + u.slack);
  u.dual = rho * std::abs(u.slack - slack);
  return u;
}

std::array<bool, kNumFamilies> AdmmCoordinator::SplitFamiliesFor(
    const Problem& p) const {
  std::array<bool, kNumFamilies> f = SplitFamilies(p.config.admm);
  // Families the robot does not have stay unsplit (their terms are not built
  // anyway).
  if (p.config.robot.kinematics != Kinematics::kCarLike) {
    f[static_cast<int>(Family::kTurningRadius)] = false;
  }
  return f;
}

void AdmmCoordinator::BeginPlan(const Problem& p, bool warm) {
  options_ = p.config.admm;
  heading_scale_ = p.config.robot.max_vel_x / p.config.robot.max_vel_theta;
  iterations_ = 0;
  radius_ = 0.0;
  last_primal_ = std::numeric_limits<double>::infinity();
  last_excess_ = std::numeric_limits<double>::infinity();
  cold_ = !warm;
  clearance_excess_ = 0.0;
  bool moving = false;
  bool approaching = false;
  source_moving_.assign(p.obstacles.size(), false);
  for (size_t i = 0; i < p.obstacles.size(); ++i) {
    const Obstacle& o = p.obstacles[i];
    // Moving whether the planner predicts it or not (without
    // include_dynamic_obstacles it is static within a plan, yet it moves from
    // one plan to the next all the same).
    source_moving_[i] = o.dynamic && (o.velocity.x != 0 || o.velocity.y != 0);
    moving = moving || source_moving_[i];
    approaching =
        approaching ||
        (source_moving_[i] &&
         ApproachesStart(o, p.start.pose, kApproachDistance, kApproachHorizon));
  }
  const bool carried = warm && rho0_ == options_.rho && !saved_.empty();
  // Moving obstacles move their constraints with every prediction, so carried
  // prices of theirs are stale and such a plan ramps rho. A moving obstacle
  // that the last plan did not price (its components' multipliers are 0) and
  // that ended farther than the inflation distances beyond min_obstacle_dist
  // from every pose has nothing stale to carry: the plan keeps rho fixed as in
  // a static scene, and if the obstacle comes close, the warm escalation
  // ramps rho. (Ramping every plan of a scene with a moving obstacle anywhere
  // made TEB-VS shuffle at the goal of examples/crossing_scenario.json long
  // after the obstacle had passed: docs/design.md.)
  any_moving_ = moving;
  const bool stale = moving && moving_engaged_;
  near_margin_ = std::max(p.config.obstacles.dynamic_obstacle_inflation_dist,
                          p.config.obstacles.inflation_dist);
  fixed_rho_ = carried && !stale && !options_.warm_rho_growth;
  // The start's distance to the goal in braking distances max_vel_x^2 / (2
  // acc_lim_x) (infinite without an acceleration limit), and whether no
  // moving obstacle is engaged or comes towards the robot: where both
  // near-goal rules below may act.
  const RobotOptions& robot = p.config.robot;
  const double brake = robot.acc_lim_x > 0 ? robot.max_vel_x * robot.max_vel_x /
                                                 (2.0 * robot.acc_lim_x)
                                           : 0.0;
  const double goal_dist = std::hypot(p.goal.pose.x() - p.start.pose.x(),
                                      p.goal.pose.y() - p.start.pose.y());
  const double goal_brakes =
      brake > 0 ? goal_dist / brake : std::numeric_limits<double>::infinity();
  const bool settled = !stale && !approaching;
  // soft_kinematics_near_goal: near the goal a hard kinematics equality turns
  // a few centimetres of lateral offset (the localization's noise) into an
  // S-curve within the last half metre, which the robot overshoots under its
  // acceleration limits and lag and corrects for seconds; classic TEB's
  // penalty lets the band slide instead. A warm plan there keeps the
  // kinematics a penalty (docs/design.md, "Soft kinematics near the goal").
  // Not for a goal passed at speed (free_goal_vel, a goal velocity): no
  // stop to make there. Not without a kinematics weight: the penalty would be
  // no term at all.
  const bool stop_at_goal =
      !p.config.trajectory.free_goal_vel && p.goal.v == 0.0;
  const bool soft_kinematics = warm && settled && stop_at_goal &&
                               p.config.optimization.weight_kinematics_nh > 0 &&
                               goal_brakes < options_.soft_kinematics_near_goal;
  // The rho the last escalated plan of this band ended at
  // (warm_escalation_rho_carry); a fresh band forgets it.
  if (!carried) {
    escalated_rho_ = 0.0;
  } else if (escalated_) {
    escalated_rho_ = state_.rho;
  }
  escalated_ = false;
  // The rho this plan starts at (and keeps, if it is fixed).
  double start_rho = options_.rho;
  if (!warm || rho0_ != options_.rho) {
    saved_.clear();
    saved_places_.clear();
  } else if (fixed_rho_ && options_.warm_rho_decay > 0) {
    // warm_rho_decay: the prices eta pass unscaled, with the rho that
    // produced them decayed by warm_rho_decay (never below the initial rho).
    // After a ramped or escalated plan the next fixed-rho plan keeps the
    // price (J^T eta, what balances the cost's gradient at the limits) and
    // most of the stiffness; in a static scene rho falls back to its initial
    // value within a few cycles (a fixed-rho plan does not grow it, so it
    // cannot ratchet).
    start_rho = std::clamp(options_.warm_rho_decay * state_.rho, options_.rho,
                           options_.rho * options_.max_rho_factor);
  } else {
    // Every warm plan starts at the initial penalties and carries the *scaled*
    // multipliers eta / rho: the residual shift eta / rho the next x-step sees
    // is the one the last plan ended with. Carrying the grown rho ratcheted it
    // to max_rho_factor within a few cycles, and carrying eta unscaled into
    // the initial rho multiplied that shift by up to 1000 (after a ramped
    // cold plan, a fixed-rho warm plan then jumped: 4 infeasible plans and a
    // 2.4 MB larger band in test/sim/long_run_test.cc). After a fixed-rho plan
    // rho_ is the initial rho and the multipliers pass unchanged.
    for (Saved& sv : saved_) sv.multiplier *= options_.rho / state_.rho;
    // Within the braking distance of the goal the last plan's prices of the
    // motion limits belong to a deceleration whose active limits move along
    // the few poses left every cycle: the plan starts without them (rho and
    // the slacks as above). Obstacle prices stay: they follow their obstacle
    // (a local goal cut short in front of one is near too). Not while a
    // moving obstacle is engaged (`stale`): the plan ramps rho, and the
    // motion prices it carries let the band wait or dodge (in
    // homotopy_closing's seed 1 forgetting them there left the robot standing
    // in the moving circle's way). Nor while a moving obstacle comes towards
    // the robot (`approaching`): the scene is about to change, and the goal
    // may be a local one cut short by a recovery (homotopy_closing's seed 1
    // brakes for such a goal at 1.1 m with the circle 2 m off and closing,
    // and later stands in its lane). docs/design.md, "Prices near the goal".
    if (options_.forget_prices_near_goal && settled && goal_brakes < 1.0) {
      for (Saved& sv : saved_)
        if (sv.obstacle == -1) sv.multiplier = 0.0;
    }
  }
  rho0_ = options_.rho;
  // The solver points into the last plan's problem: the first x-step resets
  // it (a reset solver is the one a new one would be, in the old buffers).
  solver_for_ = -1;
  // Penalties back at their initial values, no components until the planner
  // builds the plan's problem on this state; split residuals evaluate their
  // penalty form until the first split round (the classic phase).
  std::array<bool, kNumFamilies> families = SplitFamiliesFor(p);
  if (soft_kinematics) families[static_cast<int>(Family::kKinematics)] = false;
  state_.Configure(families, options_);
  if (start_rho != state_.rho) {
    state_.gamma *= start_rho / state_.rho;
    state_.rho = start_rho;
  }
  state_.active = false;
  attached_generation_ = -1;
}

namespace {

// A static obstacle's carried price follows the obstacle, not its index: a
// perceived obstacle list (costmap cells, extracted shapes) is rebuilt and
// reordered every cycle. Reference points farther apart than this are
// different obstacles.
constexpr double kObstacleMatch = 0.1;  // m
constexpr int kStaticObstacle = -2;

// The reference point of scene obstacle k (the mean of its vertices), and
// whether it is static (moving ones match by index: they move between plans).
bool StaticReference(const CollisionScene* scene, int k, Vec2* where) {
  if (scene == nullptr || k < 0 || k >= scene->size()) return false;
  const SceneObstacle& o = scene->obstacle(k);
  if (o.dynamic || o.shape.vertices.empty()) return false;
  *where = VertexMean(o.shape.vertices);
  return true;
}

// The saved components are filed by (term, component, obstacle, place, 0.5 m
// cell of their anchor) in a hash table (AnchorMatcher), so that matching a
// band of n components against the previous one is O(n), not O(n^2) (a
// 470-pose band with 1000 obstacles spent tens of milliseconds in the
// pairwise search, past its time budget), with no allocation once the
// buffers have grown. A static obstacle's components are filed under its
// reference point (`place`): a component looks only among those of the saved
// places within kObstacleMatch of its own obstacle's, nearest first (filed
// together, every static obstacle near the band was a candidate of every
// component: 2800 distance evaluations per plan in the paper experiment).
// Cells a little wider than kObstacleMatch, so that two places within it are
// surely in neighbouring cells (at exactly kObstacleMatch, -7e-18 and 0.1
// fell two cells apart).
int64_t PlaceCell(double v) {
  return static_cast<int64_t>(std::floor(v / (kObstacleMatch * (1 + 1e-9))));
}
// (Function objects, not functions: std::sort inlines them.)
struct ByPlaceCell {
  bool operator()(const AdmmCoordinator::PlaceEntry& a,
                  const AdmmCoordinator::PlaceEntry& b) const {
    return std::tie(a.cx, a.cy, a.place) < std::tie(b.cx, b.cy, b.place);
  }
};

}  // namespace

void AdmmCoordinator::Attach(TebProblem* problem, const Band& band) {
  // The saved components filed by key and anchor cell (the places' grid in
  // key order).
  matcher_.Clear();
  for (const Saved& s : saved_)
    matcher_.Add(s.term, s.component, s.obstacle, s.place, s.anchor);
  matcher_.Finish();
  place_cells_.clear();
  for (size_t p = 0; p < saved_places_.size(); ++p) {
    place_cells_.push_back({PlaceCell(saved_places_[p].x),
                            PlaceCell(saved_places_[p].y),
                            static_cast<int>(p)});
  }
  std::sort(place_cells_.begin(), place_cells_.end(), ByPlaceCell());
  // Each scene obstacle's saved places within kObstacleMatch, nearest first,
  // computed once: (place distance, place id) in near_places_[begin, end).
  const CollisionScene* scene = problem->scene();
  const int num_obstacles = scene != nullptr ? scene->size() : 0;
  // (-1, -1): not yet; (-2, -2): not static (matched by index).
  near_range_.assign(num_obstacles, {-1, -1});
  near_places_.clear();
  auto places_near = [&](int k) -> std::pair<int, int> {
    if (near_range_[k].first != -1) return near_range_[k];
    Vec2 where;
    const int begin = static_cast<int>(near_places_.size());
    if (!StaticReference(scene, k, &where)) {
      near_range_[k] = {-2, -2};
    } else {
      const int64_t px = PlaceCell(where.x), py = PlaceCell(where.y);
      for (int64_t x = px - 1; x <= px + 1; ++x) {
        const PlaceEntry probe{x, py - 1, -1};
        auto it = std::lower_bound(place_cells_.begin(), place_cells_.end(),
                                   probe, ByPlaceCell());
        for (; it != place_cells_.end() && it->cx == x && it->cy <= py + 1;
             ++it) {
          const Vec2& s = saved_places_[it->place];
          if (AnchorMatcher::SurelyBeyond(s.x - where.x, s.y - where.y,
                                          kObstacleMatch))
            continue;
          const double place = std::hypot(s.x - where.x, s.y - where.y);
          if (place > kObstacleMatch) continue;
          near_places_.push_back({place, it->place});
        }
      }
      std::sort(near_places_.begin() + begin, near_places_.end());
      near_range_[k] = {begin, static_cast<int>(near_places_.size())};
    }
    return near_range_[k];
  };
  const auto& comps = problem->split_components();
  matched_.assign(comps.size(), nullptr);
  bool needs_g = options_.refresh_slacks;
  for (size_t k = 0; k < comps.size(); ++k) {
    const SplitComponent& c = comps[k];
    // Static obstacles: by place, the nearest place first (cells and map
    // boxes 0.05 m apart are both near), then the nearest anchor; moving
    // ones and the other terms' components by index (place -1).
    std::pair<int, int> range{0, 0};
    bool by_place = false;
    if (c.obstacle >= 0 && c.obstacle < num_obstacles) {
      const std::pair<int, int> near = places_near(c.obstacle);
      by_place = near.first != -2;
      if (by_place) range = near;
    }
    const int key = by_place ? kStaticObstacle : c.obstacle;
    const int best = matcher_.Match(
        c.term, c.component, key, by_place, near_places_.data() + range.first,
        range.second - range.first, band.pose(c.anchor_pose), heading_scale_);
    matched_[k] = best >= 0 ? &saved_[best] : nullptr;
    if (best < 0 && !c.equality) needs_g = true;
  }
  // g on this band, only where a slack is made from it: a new inequality's
  // feasible slack, or every slack with refresh_slacks.
  if (needs_g) {
    double objective = 0;
    problem->EvaluateSplit(&g_, &objective);
  }
  for (size_t k = 0; k < comps.size(); ++k) {
    const SplitComponent& c = comps[k];
    const Saved* best = matched_[k];
    // The carried price (none for a new component), and a v-step on this
    // band: the slack the carried one would be after the band moved.
    *c.multiplier = best != nullptr ? best->multiplier : 0.0;
    *c.slack = c.equality || !options_.refresh_slacks
                   ? (best != nullptr ? best->slack : 0.0)
                   : std::max(0.0, -g_[k] - *c.multiplier / state_.rho);
    if (best == nullptr && !c.equality) *c.slack = std::max(0.0, -g_[k]);
  }
}

// Whether scene obstacle k comes from a moving obstacle of the problem
// (predicted or, without include_dynamic_obstacles, static in the scene).
bool AdmmCoordinator::FromMovingObstacle(const CollisionScene* scene,
                                         int k) const {
  if (scene == nullptr || k < 0 || k >= scene->size()) return false;
  const int source = scene->obstacle(k).source;
  return source >= 0 && source < static_cast<int>(source_moving_.size()) &&
         source_moving_[source];
}

void AdmmCoordinator::Save(TebProblem* problem, const Band& band) {
  saved_.clear();
  saved_places_.clear();
  moving_engaged_ = false;
  const CollisionScene* scene = problem->scene();
  const auto& comps = problem->split_components();
  // g of the band being saved (the round may have ended without an
  // iteration, or restored an earlier iterate): evaluated only when the
  // problem has a moving obstacle, so static scenes pay nothing.
  if (any_moving_) {
    double objective = 0;
    problem->EvaluateSplit(&g_, &objective);
  }
  // Each static obstacle's place, computed once (-2: not yet, -1: none).
  place_of_.assign(scene != nullptr ? scene->size() : 0, -2);
  for (size_t k = 0; k < comps.size(); ++k) {
    const SplitComponent& c = comps[k];
    int place = -1;
    if (c.obstacle >= 0 && c.obstacle < static_cast<int>(place_of_.size())) {
      int& p = place_of_[c.obstacle];
      if (p == -2) {
        Vec2 where;
        p = -1;
        if (StaticReference(scene, c.obstacle, &where)) {
          p = static_cast<int>(saved_places_.size());
          saved_places_.push_back(where);
        }
      }
      place = p;
    }
    if (FromMovingObstacle(scene, c.obstacle)) {
      // Priced (a multiplier that shifts the next x-step by more than
      // round-off) or near (g, min_obstacle_dist minus the clearance, within
      // near_margin_ of active).
      moving_engaged_ = moving_engaged_ ||
                        std::abs(*c.multiplier) > 1e-9 * state_.rho ||
                        g_.size() != comps.size() || g_[k] > -near_margin_;
    }
    saved_.push_back({c.term, c.component,
                      place >= 0 ? kStaticObstacle : c.obstacle, place,
                      band.pose(c.anchor_pose), *c.slack, *c.multiplier});
  }
}

namespace {

// Whether a round runs ADMM iteration `it` (0-based within the round) after
// `iterations` of the plan. Rounds that resize the band get one iteration; the
// last one iterates to convergence. (Spreading the iterations over the rounds
// instead, so that autoResize runs between them, did not keep the band of
// examples/obstacles.json off its obstacles either: docs/design.md, Known
// failures.) The last round also continues past max_iterations, up to
// max_extra_iterations more, while the primal residual is above its
// tolerance (a cold plan with extra_iterations_on_excess: while a limit is
// exceeded by more than it, `last_excess`; the primal residual also counts a
// satisfied limit whose too high price still drains, |g + v| = |g| with v =
// 0).
bool MoreIterations(const AdmmOptions& options, bool last_round, bool fixed_rho,
                    int it, int iterations, double last_primal,
                    double last_excess, bool cold) {
  const int max_iterations = fixed_rho && options.warm_max_iterations > 0
                                 ? options.warm_max_iterations
                                 : options.max_iterations;
  if (!last_round) return it < 1 && iterations < max_iterations;
  // The extra iterations serve the rho ramp; a fixed-rho warm plan stops
  // at max_iterations (more of them did not bring its primal residual under
  // the tolerance and doubled its time: docs/design.md, "In closed loop").
  const double behind =
      options.extra_iterations_on_excess && cold ? last_excess : last_primal;
  return iterations < max_iterations ||
         (!fixed_rho && behind > options.primal_tolerance &&
          iterations < options.max_iterations + options.max_extra_iterations);
}

// The banded LM options of one x-step, `spent` seconds into a round that may
// take `time_left` (0: unlimited), continuing from trust region `radius`.
BandedLmOptions XStepOptions(const BandedLmOptions& lm,
                             const AdmmOptions& options, bool fixed_rho,
                             double radius, double time_left, double spent) {
  BandedLmOptions x_step = lm;
  const int inner = fixed_rho && options.warm_x_step_iterations > 0
                        ? options.warm_x_step_iterations
                        : options.x_step_iterations;
  if (inner > 0) x_step.max_iterations = inner;
  // Continue with the trust region the previous x-step ended with: restarting
  // from the initial radius spends every short x-step on damped steps.
  if (radius > 0) x_step.initial_trust_region_radius = radius;
  if (time_left > 0)
    x_step.max_time_seconds = std::max(time_left - spent, 1e-6);
  return x_step;
}

// Appends an x-step's LM steps, marked with the round and the ADMM iteration,
// to the plan's history.
void AppendSteps(int round, int admm_iteration,
                 std::vector<SolverIteration>* steps,
                 std::vector<SolverIteration>* history) {
  for (SolverIteration& step : *steps) {
    step.round = round;
    step.admm_iteration = admm_iteration;
    history->push_back(step);
  }
}

// The augmented Lagrangian and the residuals after a multiplier update:
// primal max(|g + v|, |c|) with its scale max(|g|, |v|, |c|), the slacks'
// change (0 for equalities) for the dual residual.
struct DualUpdate {
  double lagrangian, primal, primal_scale;
  double excess;            // the largest limit excess max(g, 0), |c|
  double clearance_excess;  // the same over the clearance families [m]
  double slack_dual;        // rho max |v_k - v_{k-1}|
  std::vector<double> slack_change;
};

// The v- and multiplier steps for constraint values `g` at the new x (whose
// objective is `objective`), in place in the components.
DualUpdate UpdateMultipliers(const std::vector<SplitComponent>& comps,
                             const std::vector<double>& g, double objective,
                             double gamma, double rho, double alpha) {
  DualUpdate d{objective,
               0.0,
               0.0,
               0.0,
               0.0,
               0.0,
               std::vector<double>(comps.size(), 0.0)};
  for (size_t k = 0; k < comps.size(); ++k) {
    const SplitComponent& c = comps[k];
    // L at the new iterate (x, v, eta, zeta after their updates), the
    // quantity of the paper's Lemma 1.
    if (c.equality) {
      *c.multiplier += gamma * g[k];
      d.lagrangian += *c.multiplier * g[k] + 0.5 * gamma * g[k] * g[k];
      d.primal = std::max(d.primal, std::abs(g[k]));
      d.primal_scale = std::max(d.primal_scale, std::abs(g[k]));
      d.excess = std::max(d.excess, std::abs(g[k]));
    } else {
      // Over-relaxation (Boyd et al. 2011, 3.4.3): the v- and multiplier
      // steps see alpha g - (1 - alpha) v_old in place of g (Boyd's alpha A x
      // - (1 - alpha) (B z - c) with A x = g, B z = v, c = 0; = g at a fixed
      // point, where g = -v).
      const double gk = alpha * g[k] - (1.0 - alpha) * *c.slack;
      InequalityUpdate u = UpdateInequality(gk, *c.slack, *c.multiplier, rho);
      u.primal = std::abs(g[k] + u.slack);
      const double r = g[k] + u.slack;
      d.lagrangian += u.multiplier * r + 0.5 * rho * r * r;
      d.slack_change[k] = u.slack - *c.slack;
      *c.slack = u.slack;
      *c.multiplier = u.multiplier;
      d.primal = std::max(d.primal, u.primal);
      d.excess = std::max(d.excess, g[k]);
      if (c.family == Family::kClearance ||
          c.family == Family::kDynamicClearance)
        d.clearance_excess = std::max(d.clearance_excess, g[k]);
      d.slack_dual = std::max(d.slack_dual, u.dual);
      d.primal_scale = std::max({d.primal_scale, std::abs(g[k]), u.slack});
    }
  }
  return d;
}

// What the penalty rule reads after an iteration.
struct PenaltyInputs {
  int iteration;  // of the plan, 1-based
  double primal, primal_scale, primal_tolerance, last_primal;
  double dual, dual_scale;
};

// The penalty update after an iteration with residuals `d` and `dr`: true if
// rho (and gamma with it) changed.
//  - adaptive_rho (OSQP's rule on the normalised residuals): every
//    rho_update_interval iterations rho *= sqrt((primal / primal scale) /
//    (dual / dual scale)) when that factor is beyond [1 / 5, 5], within
//    [rho0 / max_rho_factor, rho0 * max_rho_factor];
//  - rho_growth (the method of multipliers' rule): rho doubles while the
//    primal residual is above its tolerance and did not fall to a quarter.
bool UpdatePenalty(const AdmmOptions& options, bool fixed_rho,
                   const PenaltyInputs& in, double rho0, double* rho,
                   double* gamma) {
  if (fixed_rho) return false;
  double next = *rho;
  if (options.adaptive_rho) {
    if (in.iteration % std::max(1, options.rho_update_interval) != 0 ||
        in.dual_scale <= 0 || in.primal_scale <= 0)
      return false;
    const double p = in.primal / in.primal_scale;
    const double d = std::max(in.dual / in.dual_scale, 1e-12);
    const double factor = std::sqrt(p / d);
    if (factor < 5.0 && factor > 0.2) return false;
    next = std::clamp(*rho * factor, rho0 / options.max_rho_factor,
                      rho0 * options.max_rho_factor);
  } else if (options.rho_growth && in.primal > in.primal_tolerance &&
             in.primal > 0.25 * in.last_primal) {
    next = std::min(*rho * 2.0, rho0 * options.max_rho_factor);
  }
  if (next == *rho) return false;
  *gamma *= next / *rho;
  *rho = next;
  return true;
}

// Where an iteration stands: the plan's count, rho, whether rho is fixed.
struct IterationContext {
  const AdmmOptions& options;
  int iteration;
  double rho;
  bool fixed_rho;
};

// The history row of an iteration after its multiplier update `d`: primal
// residual and tolerance; the dual residual, its tolerance and the
// stationarity where the Jacobian was evaluated (-1 elsewhere), with the dual
// scale into `dual_scale`.
//
// The Jacobian comes from `solver`'s linearization at x, which the solver
// keeps for the next x-step: that x-step's first linearization evaluates the
// same blocks at the same x, slacks, multipliers and penalties (the caller
// drops it if rho or gamma change first); without a solver (no x-step
// follows), from EvaluateSplit.
AdmmIteration Record(const IterationContext& at, TebProblem* problem,
                     BandedLevenbergMarquardt* solver, const DualUpdate& d,
                     double objective, int x_step_iterations,
                     SplitJacobian* jac, double* dual_scale) {
  const AdmmOptions& options = at.options;
  AdmmIteration rec{at.iteration, d.lagrangian, objective,        d.primal,
                    d.slack_dual, at.rho,       x_step_iterations};
  rec.primal_tolerance = options.primal_tolerance +
                         options.primal_relative_tolerance * d.primal_scale;
  // The Jacobian costs about an x-step: evaluated only when the stopping test
  // can pass or the penalty rule reads the dual residual.
  const bool penalty_reads = options.adaptive_rho && !at.fixed_rho &&
                             at.iteration % options.rho_update_interval == 0;
  if (d.primal > rec.primal_tolerance && !penalty_reads) return rec;
  std::vector<double> g;
  double f = 0;
  // MeasureDual's sums gathered during the evaluation (the rows unstored).
  jac->fold = true;
  jac->fold_dv.resize(d.slack_change.size());
  for (size_t k = 0; k < d.slack_change.size(); ++k)
    jac->fold_dv[k] = at.rho * d.slack_change[k];
  if (solver != nullptr) {
    problem->EvaluateSplitKeeping(solver, &g, &f, jac);
  } else {
    problem->EvaluateSplit(&g, &f, jac);
  }
  const DualResiduals dr =
      MeasureDual(problem->split_components(), *jac, d.slack_change, at.rho);
  rec.jt_dual_residual = dr.dual;
  rec.dual_tolerance =
      options.dual_tolerance + options.dual_relative_tolerance * dr.dual_scale;
  rec.stationarity = dr.stationarity;
  *dual_scale = dr.dual_scale;
  return rec;
}

// The stopping test (admm/admm.h).
bool Converged(const AdmmOptions& options, const AdmmIteration& rec) {
  return rec.primal_residual <= rec.primal_tolerance &&
         rec.jt_dual_residual >= 0 &&
         rec.jt_dual_residual <= rec.dual_tolerance &&
         (!options.check_stationarity ||
          rec.stationarity <= rec.dual_tolerance);
}

}  // namespace

// One round: ADMM iterations (x-step by banded LM, then the v- and multiplier
// steps and the penalty update) until the round's iteration budget, its time
// or convergence.
RoundSummary AdmmCoordinator::SolveRound(const Round& round, Result* result) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  TebProblem* const problem = round.problem;
  RoundSummary out;
  out.termination = RoundTermination::kIterationLimit;
  // A linearization kept at the end of the last round is stale: the planner
  // changes the obstacle weights (and may re-predict) between rounds.
  if (solver_) solver_->DropLinearization();
  last_objective_ = std::numeric_limits<double>::quiet_NaN();
  // The split form from here on; a problem new to the state (built this
  // round, or in the classic phase) gets the carried state.
  state_.active = true;
  if (round.rebuilt || state_.generation() != attached_generation_) {
    Attach(problem, *round.band);
    attached_generation_ = state_.generation();
  }
  BestIterate best;
  best.tolerance = options_.primal_tolerance;
  // A fixed-rho warm plan that left its split clearance well inside
  // min_obstacle_dist (new obstacles, whose price starts at zero) goes on as
  // a cold plan does: rho growth and the extra iterations. Checked once its
  // iterations are spent, and with warm_escalation_iteration already once
  // that many have run (in the last round; the earlier rounds run one each).
  const auto wants_escalation = [&] {
    return round.last && fixed_rho_ && options_.warm_escalation_clearance > 0 &&
           clearance_excess_ > options_.warm_escalation_clearance;
  };
  for (int it = 0;; ++it) {
    const bool more =
        MoreIterations(options_, round.last, fixed_rho_, it, iterations_,
                       last_primal_, last_excess_, cold_);
    const bool early = more && options_.warm_escalation_iteration > 0 &&
                       iterations_ >= options_.warm_escalation_iteration;
    if (!more || (early && wants_escalation())) {
      if (!wants_escalation()) break;
      fixed_rho_ = false;
      if (!MoreIterations(options_, round.last, fixed_rho_, it, iterations_,
                          last_primal_, last_excess_, cold_)) {
        fixed_rho_ = true;  // no iteration left to escalate with
        break;
      }
      result->stats.admm_escalated = true;
      escalated_ = true;
      // Straight to (a fraction of) the rho the last escalation needed
      // instead of ~9 doublings from rho: 34.4 -> 27.1 ADMM iterations per
      // warm call of reference_B, BARN unchanged (docs/design.md). Only once
      // an iteration will run at it: the carried prices are scaled by it.
      const double jump =
          options_.warm_escalation_rho_carry *
          std::min(escalated_rho_, rho0_ * options_.max_rho_factor);
      if (jump > state_.rho) {
        state_.gamma *= jump / state_.rho;
        state_.rho = jump;
      }
    }
    const double spent =
        std::chrono::duration<double>(Clock::now() - t0).count();
    // The plan's first ADMM iteration always runs (minimum progress, as the
    // planner's first round and the solver's first iteration).
    if (round.time_left > 0 && spent >= round.time_left && iterations_ > 0) {
      out.termination = RoundTermination::kTimeLimit;
      break;
    }
    if (!Iterate(round, it, spent, result, &out, &best)) break;
  }
  if (out.termination == RoundTermination::kTimeLimit &&
      best.Restore(iterations_, round.band, problem->split_components())) {
    result->stats.admm_returned_iteration = best.iteration();
    // Moving obstacles back at the restored band's stamps (the final cost
    // and the next round read them).
    if (options_.repredict_moving_obstacles)
      problem->Repredict(round.band->TimeStamps());
  }
  Save(problem, *round.band);
  return out;
}

bool AdmmCoordinator::XStep(const Round& round, double spent, Result* result,
                            RoundSummary* out, int* lm_iterations) {
  TebProblem* const problem = round.problem;
  if (!solver_) {
    solver_.emplace(problem->MakeBandedSolver());
    solver_for_ = state_.generation();
  } else if (solver_for_ != state_.generation()) {
    problem->ResetBandedSolver(&*solver_);  // its buffers kept
    solver_for_ = state_.generation();
  }
  // The dual test's linearization (Record) serves this x-step unless the
  // penalties changed since (the penalty rule, a warm escalation's jump).
  if (state_.rho != kept_rho_ || state_.gamma != kept_gamma_)
    solver_->DropLinearization();
  BandedLmSummary s = solver_->Solve(XStepOptions(
      round.lm, options_, fixed_rho_, radius_, round.time_left, spent));
  out->trials += s.iterations;
  out->successful_steps += s.successful_steps;
  AppendSteps(round.index, iterations_ + 1, &s.history,
              &result->solver_history);
  radius_ = std::max(s.final_trust_region_radius,
                     round.lm.initial_trust_region_radius);
  *lm_iterations = s.iterations;
  if (s.termination == BandedLmSummary::Termination::kFailure) {
    out->termination = RoundTermination::kFailed;
    out->message = "the band could not be evaluated";
    return false;
  }
  return true;
}

double AdmmCoordinator::SplitAtX(const Round& round) {
  TebProblem* const problem = round.problem;
  // Moving obstacles follow the band's stamps from iteration to iteration,
  // so that the split clearance holds where the obstacle is when the robot
  // gets there (the round's prediction goes stale as the band re-times): g
  // of the v- and multiplier steps (and of the stopping test) is the clearance
  // at the new x's stamps, and the next x-step starts from there.
  if (options_.repredict_moving_obstacles) {
    problem->Repredict(round.band->TimeStamps());
  }
  double objective = 0;
  // g at the new x: from the residuals the x-step left, unless the moving
  // obstacles were just predicted anew (the same values: the blocks are not
  // evaluated twice; EvaluateSplit.ResidualsOfTheXStepGiveTheSameG).
  const std::vector<double>* at_x = solver_->residuals_at_x();
  if (at_x == nullptr || (options_.repredict_moving_obstacles && any_moving_) ||
      !problem->SplitFromResiduals(*at_x, &g_, &objective)) {
    problem->EvaluateSplit(&g_, &objective);
  }
  return objective;
}

// One ADMM iteration, `spent` seconds into the round: false when the round
// ends here (`out->termination` says why).
bool AdmmCoordinator::Iterate(const Round& round, int it, double spent,
                              Result* result, RoundSummary* out,
                              BestIterate* best) {
  TebProblem* const problem = round.problem;
  int lm_iterations = 0;
  if (!XStep(round, spent, result, out, &lm_iterations)) return false;
  const double objective = SplitAtX(round);
  const auto& comps = problem->split_components();
  const DualUpdate d = UpdateMultipliers(comps, g_, objective, state_.gamma,
                                         state_.rho, options_.over_relaxation);
  clearance_excess_ = d.clearance_excess;
  ++iterations_;
  // admm.cold_primal_stop: a cold plan's last round ends once the primal
  // test passes and the objective has all but stopped moving (not at the
  // round's first iteration, which has no previous objective of this band).
  const double moved = std::abs(objective - last_objective_);
  last_objective_ = objective;
  const bool primal_stop =
      cold_ && round.last && options_.cold_primal_stop > 0 &&
      d.primal <= options_.primal_tolerance +
                      options_.primal_relative_tolerance * d.primal_scale &&
      moved <= options_.cold_primal_stop * std::abs(objective);
  // Whether another x-step follows (unless the dual test passes, a budget
  // ends the round or a warm escalation begins): only then is the dual
  // test's linearization kept for it; otherwise it would be work for
  // nothing (the J^T J of a last linearization).
  const bool x_step_follows =
      !primal_stop && MoreIterations(options_, round.last, fixed_rho_, it + 1,
                                     iterations_, d.primal, d.excess, cold_);
  double dual_scale = 0;
  const AdmmIteration rec =
      Record({options_, iterations_, state_.rho, fixed_rho_}, problem,
             x_step_follows ? &*solver_ : nullptr, d, objective, lm_iterations,
             &jac_, &dual_scale);
  kept_rho_ = state_.rho;
  kept_gamma_ = state_.gamma;
  result->admm_history.push_back(rec);
  result->stats.admm_iterations = iterations_;
  // The best iterate is restored only when a budget runs out.
  if (round.time_left > 0)
    best->Offer(d.excess, objective, iterations_, *round.band, comps);
  if (Converged(options_, rec)) {
    out->termination = RoundTermination::kConverged;
    return false;
  }
  if (primal_stop) return false;  // iteration_limit, as max_iterations end
  const PenaltyInputs pin{iterations_,    d.primal,
                          d.primal_scale, rec.primal_tolerance,
                          last_primal_,   rec.jt_dual_residual,
                          dual_scale};
  UpdatePenalty(options_, fixed_rho_, pin, rho0_, &state_.rho, &state_.gamma);
  last_primal_ = d.primal;
  last_excess_ = d.excess;
  return true;
}

DualResiduals MeasureDual(const std::vector<SplitComponent>& comps,
                          const SplitJacobian& jac,
                          const std::vector<double>& slack_change, double rho) {
  const size_t n = jac.objective_gradient.size();
  // Folded, the evaluation has summed the rows already
  // (SplitJacobian::fold), in this loop's order.
  std::vector<double> jt_dv, jt_eta, jt_zeta;
  if (!jac.fold) {
    jt_dv.assign(n, 0.0);
    jt_eta.assign(n, 0.0);
    jt_zeta.assign(n, 0.0);
    for (size_t k = 0; k < comps.size(); ++k) {
      std::vector<double>& to = comps[k].equality ? jt_zeta : jt_eta;
      const double m = *comps[k].multiplier, dv = rho * slack_change[k];
      for (int e = jac.row_start[k]; e < jac.row_start[k + 1]; ++e) {
        const auto& [u, value] = jac.entries[e];
        to[u] += m * value;
        jt_dv[u] += dv * value;
      }
    }
  }
  const std::vector<double>& dv = jac.fold ? jac.jt_dv : jt_dv;
  const std::vector<double>& eta = jac.fold ? jac.jt_eta : jt_eta;
  const std::vector<double>& zeta = jac.fold ? jac.jt_zeta : jt_zeta;
  DualResiduals out;
  for (size_t u = 0; u < n; ++u) {
    const double f = jac.objective_gradient[u];
    out.dual = std::max(out.dual, std::abs(dv[u]));
    out.dual_scale = std::max(
        {out.dual_scale, std::abs(f), std::abs(eta[u]), std::abs(zeta[u])});
    out.stationarity =
        std::max(out.stationarity, std::abs(f + eta[u] + zeta[u]));
  }
  return out;
}

Planner MakePlanner() { return Planner(std::make_shared<AdmmCoordinator>()); }

Planner MakePlanner(SolverSettings settings) {
  return Planner(settings, std::make_shared<AdmmCoordinator>());
}

}  // namespace tebvs
