// The term table: one Visit function per term, in assembly order.
#include "teb/terms.h"

#include <algorithm>
#include <iterator>
#include <utility>

#include "collision/association.h"
#include "core/trajectory.h"
#include "costs/acceleration.h"
#include "costs/forward_drive.h"
#include "costs/kinematics.h"
#include "costs/obstacle.h"
#include "costs/omni_acceleration.h"
#include "costs/omni_velocity.h"
#include "costs/prefer_rotdir.h"
#include "costs/segment_obstacle.h"
#include "costs/shortest_path.h"
#include "costs/time_optimal.h"
#include "costs/turning_radius.h"
#include "costs/velocity.h"
#include "costs/velocity_obstacle_ratio.h"
#include "costs/via_point.h"
#include "teb/teb_problem.h"
#include "teb/violations.h"

namespace tebvs {

TermBuilder::TermBuilder(TebProblem* teb, Band* band, const Problem& problem,
                         const ObstacleTerms* obstacles,
                         const std::array<bool, kNumFamilies>* split,
                         const std::vector<int>* via_attachment)
    : teb_(teb),
      band_(band),
      problem_(problem),
      obstacles_(obstacles),
      split_(split),
      via_(via_attachment) {}

// The band is only read: Constraint() evaluates the functors on its values.
TermBuilder::TermBuilder(const Band& band, const Problem& problem,
                         Violations* out)
    : band_(const_cast<Band*>(&band)), problem_(problem), out_(out) {}

bool TermBuilder::On(bool weighted,
                     std::initializer_list<Family> families) const {
  if (!assembling()) return true;
  if (weighted) return true;
  for (Family f : families) {
    if (Splits(f)) return true;
  }
  return false;
}

double* TermBuilder::obstacle_weight_scale() {
  return teb_->obstacle_weight_scale();
}

HeadingTrig* TermBuilder::Trig(int i) {
  return teb_ != nullptr ? teb_->heading_trig(i) : nullptr;
}

const ConvexShape* TermBuilder::Prediction(int i, int k, double t) {
  return teb_->AddPrediction(i, k, obstacles_->scene->ShapeAt(k, t));
}

void TermBuilder::AddBlock(const char* term, ceres::CostFunction* cost,
                           std::initializer_list<double*> blocks) {
  teb_->Add(term, cost, blocks);
}

template <int N>
PenaltySpec<N> TermBuilder::BindSplit(const PenaltySpec<N>& spec,
                                      const char* term, bool equality,
                                      const std::array<int, N>& family,
                                      int anchor, int obstacle) {
  PenaltySpec<N> out = spec;
  out.arena = teb_->cost_arena();
  if (split_ == nullptr) return out;
  bool any = false;
  for (int i = 0; i < N; ++i) {
    out.split[i] = family[i] >= 0 && (*split_)[family[i]];
    any = any || out.split[i];
  }
  if (!any) return out;
  const SplitBinding bind = teb_->BindSplit(N, out.split.data(), term, equality,
                                            family.data(), anchor, obstacle);
  out.slack = bind.slack;
  out.multiplier = bind.multiplier;
  out.rho = bind.rho;
  out.active = bind.active;
  out.no_margin = bind.no_margin;
  return out;
}

namespace {

constexpr int kV = static_cast<int>(Family::kVelocity);
constexpr int kW = static_cast<int>(Family::kAngularVelocity);
constexpr int kA = static_cast<int>(Family::kAcceleration);
constexpr int kAA = static_cast<int>(Family::kAngularAcceleration);
constexpr int kC = static_cast<int>(Family::kClearance);
constexpr int kDC = static_cast<int>(Family::kDynamicClearance);
constexpr int kTR = static_cast<int>(Family::kTurningRadius);
constexpr int kFD = static_cast<int>(Family::kForwardDrive);
constexpr int kK = static_cast<int>(Family::kKinematics);

bool Omni(const TermBuilder& b) {
  return b.robot().kinematics == Kinematics::kOmni;
}

// Velocity limits of every segment (teb_local_planner: EdgeVelocity,
// EdgeVelocityHolonomic). teb_local_planner applies no epsilon to the lateral
// limit (vy is often near zero).
void VisitVelocity(TermBuilder& b) {
  const RobotOptions& r = b.robot();
  const OptimizationOptions& o = b.weights();
  const bool omni = Omni(b);
  if (!b.On(o.weight_max_vel_x > 0 || o.weight_max_vel_theta > 0 ||
                (omni && o.weight_max_vel_y > 0),
            {Family::kVelocity, Family::kAngularVelocity}))
    return;
  const double eps = b.eps();
  const double wx = o.weight_max_vel_x, wy = o.weight_max_vel_y,
               wt = o.weight_max_vel_theta;
  for (int i = 0; i < b.num_intervals(); ++i) {
    if (omni) {
      const OmniVelocityConstraint c{r.max_vel_x, r.max_vel_x_backwards,
                                     r.max_vel_y, r.max_vel_theta,
                                     EffectiveMaxVelTrans(r)};
      b.Constraint(
          "velocity", c,
          [&](const PenaltySpec<7>& s) {
            return CreateOmniVelocityPenalty(c, s);
          },
          MakeSpec<7>({wx, wx, wy, wy, wt, wt, wx},
                      {eps, eps, 0, 0, eps, eps, eps}),
          {kV, kV, kV, kV, kW, kW, kV}, i, -1, b.pose(i), b.pose(i + 1),
          b.dt(i));
    } else {
      const VelocityConstraint c{
          r.max_vel_x, r.max_vel_x_backwards, r.max_vel_theta,
          b.problem().config.trajectory.exact_arc_length, b.Trig(i)};
      b.Constraint(
          "velocity", c,
          [&](const PenaltySpec<4>& s) { return CreateVelocityPenalty(c, s); },
          MakeSpec<4>({wx, wx, wt, wt}, {eps, eps, eps, eps}), {kV, kV, kW, kW},
          i, -1, b.pose(i), b.pose(i + 1), b.dt(i));
    }
  }
}

// Acceleration of an omni robot: from the measured start velocity, between
// segments, to the goal velocity.
void VisitOmniAcceleration(TermBuilder& b, const PenaltySpec<6>& spec) {
  const RobotOptions& r = b.robot();
  const Problem& p = b.problem();
  const int n = b.num_intervals();
  const OmniAccelerationLimits lim{r.acc_lim_x, r.acc_lim_y, r.acc_lim_theta};
  const std::array<int, 6> fam = {kA, kA, kA, kA, kAA, kAA};
  const OmniAccelerationStartConstraint start{lim, p.start.v, p.start.vy,
                                              p.start.omega};
  b.Constraint(
      {"acceleration", "acceleration_start"}, start,
      [&](const PenaltySpec<6>& s) {
        return CreateOmniAccelerationStartPenalty(start, s);
      },
      spec, fam, 0, -1, b.pose(0), b.pose(1), b.dt(0));
  const OmniAccelerationConstraint mid{lim};
  for (int i = 0; i + 1 < n; ++i) {
    b.Constraint(
        "acceleration", mid,
        [&](const PenaltySpec<6>& s) {
          return CreateOmniAccelerationPenalty(mid, s);
        },
        spec, fam, i, -1, b.pose(i), b.pose(i + 1), b.pose(i + 2), b.dt(i),
        b.dt(i + 1));
  }
  // teb_local_planner's free_goal_vel: no EdgeAccelerationGoal.
  if (p.config.trajectory.free_goal_vel) return;
  const OmniAccelerationGoalConstraint goal{lim, p.goal.v};
  b.Constraint(
      {"acceleration", "acceleration_goal"}, goal,
      [&](const PenaltySpec<6>& s) {
        return CreateOmniAccelerationGoalPenalty(goal, s);
      },
      spec, fam, n - 1, -1, b.pose(n - 1), b.pose(n), b.dt(n - 1));
}

// Acceleration of a diff-drive or car-like robot (teb_local_planner:
// EdgeAcceleration, EdgeAccelerationStart, EdgeAccelerationGoal).
void VisitDiffAcceleration(TermBuilder& b, const PenaltySpec<4>& spec) {
  const RobotOptions& r = b.robot();
  const Problem& p = b.problem();
  const int n = b.num_intervals();
  const std::array<int, 4> fam = {kA, kA, kAA, kAA};
  const bool arc = p.config.trajectory.exact_arc_length;
  const AccelerationStartConstraint start{
      r.acc_lim_x, r.acc_lim_theta, p.start.v, p.start.omega, arc, b.Trig(0)};
  b.Constraint(
      {"acceleration", "acceleration_start"}, start,
      [&](const PenaltySpec<4>& s) {
        return CreateAccelerationStartPenalty(start, s);
      },
      spec, fam, 0, -1, b.pose(0), b.pose(1), b.dt(0));
  for (int i = 0; i + 1 < n; ++i) {
    const AccelerationConstraint mid{r.acc_lim_x, r.acc_lim_theta, arc,
                                     b.Trig(i), b.Trig(i + 1)};
    b.Constraint(
        "acceleration", mid,
        [&](const PenaltySpec<4>& s) {
          return CreateAccelerationPenalty(mid, s);
        },
        spec, fam, i, -1, b.pose(i), b.pose(i + 1), b.pose(i + 2), b.dt(i),
        b.dt(i + 1));
  }
  // teb_local_planner's free_goal_vel: no EdgeAccelerationGoal.
  if (p.config.trajectory.free_goal_vel) return;
  const AccelerationGoalConstraint goal{r.acc_lim_x, r.acc_lim_theta, p.goal.v,
                                        arc, b.Trig(n - 1)};
  b.Constraint(
      {"acceleration", "acceleration_goal"}, goal,
      [&](const PenaltySpec<4>& s) {
        return CreateAccelerationGoalPenalty(goal, s);
      },
      spec, fam, n - 1, -1, b.pose(n - 1), b.pose(n), b.dt(n - 1));
}

void VisitAcceleration(TermBuilder& b) {
  const OptimizationOptions& o = b.weights();
  const bool omni = Omni(b);
  if (b.num_intervals() < 1 ||
      !b.On(o.weight_acc_lim_x > 0 || o.weight_acc_lim_theta > 0 ||
                (omni && o.weight_acc_lim_y > 0),
            {Family::kAcceleration, Family::kAngularAcceleration}))
    return;
  const double eps = b.eps();
  const double wx = o.weight_acc_lim_x, wy = o.weight_acc_lim_y,
               wt = o.weight_acc_lim_theta;
  if (omni) {
    VisitOmniAcceleration(b, MakeSpec<6>({wx, wx, wy, wy, wt, wt},
                                         {eps, eps, eps, eps, eps, eps}));
  } else {
    VisitDiffAcceleration(b,
                          MakeSpec<4>({wx, wx, wt, wt}, {eps, eps, eps, eps}));
  }
}

// The non-holonomic equality (diff-drive, car-like).
void VisitKinematics(TermBuilder& b) {
  const OptimizationOptions& o = b.weights();
  if (Omni(b) || !b.On(o.weight_kinematics_nh > 0, {Family::kKinematics}))
    return;
  for (int i = 0; i < b.num_intervals(); ++i) {
    const KinematicsConstraint c{b.Trig(i), b.Trig(i + 1)};
    b.Constraint(
        "kinematics", c,
        [&](const PenaltySpec<1>& s) { return CreateKinematicsPenalty(c, s); },
        MakeSpec<1>({o.weight_kinematics_nh}, {0.0}), {kK}, i, -1, b.pose(i),
        b.pose(i + 1));
  }
}

// Forward drive (diff-drive; teb_local_planner's car-like edge has none: a
// car may reverse).
void VisitForwardDrive(TermBuilder& b) {
  const OptimizationOptions& o = b.weights();
  if (b.robot().kinematics != Kinematics::kDiffDrive ||
      !b.On(o.weight_kinematics_forward_drive > 0, {Family::kForwardDrive}))
    return;
  for (int i = 0; i < b.num_intervals(); ++i) {
    const ForwardDriveConstraint c{b.Trig(i)};
    b.Constraint(
        "forward_drive", c,
        [&](const PenaltySpec<1>& s) {
          return CreateForwardDrivePenalty(c, s);
        },
        MakeSpec<1>({o.weight_kinematics_forward_drive}, {0.0}), {kFD}, i, -1,
        b.pose(i), b.pose(i + 1));
  }
}

// Turning radius (car-like).
void VisitTurningRadius(TermBuilder& b) {
  const OptimizationOptions& o = b.weights();
  if (b.robot().kinematics != Kinematics::kCarLike ||
      !b.On(o.weight_kinematics_turning_radius > 0, {Family::kTurningRadius}))
    return;
  // TEB-VS's split form in units of a reference segment (dt_ref at
  // max_vel_x; costs/turning_radius.h).
  const double reference =
      b.problem().config.trajectory.dt_ref * b.robot().max_vel_x;
  const TurningRadiusConstraint c{b.robot().min_turning_radius,
                                  reference > 0.0 ? reference : 1.0};
  // Margin 0, as teb_local_planner's.
  for (int i = 0; i < b.num_intervals(); ++i) {
    b.Constraint(
        "turning_radius", c,
        [&](const PenaltySpec<1>& s) {
          return CreateTurningRadiusPenalty(c, s);
        },
        MakeSpec<1>({o.weight_kinematics_turning_radius}, {0.0}), {kTR}, i, -1,
        b.pose(i), b.pose(i + 1));
  }
}

void VisitTimeOptimal(TermBuilder& b) {
  const double w = b.weights().weight_optimaltime;
  for (int i = 0; w > 0 && i < b.num_intervals(); ++i) {
    b.Objective("time_optimal", [&] { return TimeOptimalCost::Create(w); },
                {b.dt(i)});
  }
}

void VisitShortestPath(TermBuilder& b) {
  const double w = b.weights().weight_shortest_path;
  for (int i = 0; w > 0 && i < b.num_intervals(); ++i) {
    b.Objective("shortest_path", [&] { return ShortestPathCost::Create(w); },
                {b.pose(i), b.pose(i + 1)});
  }
}

// Obstacles: clearance with inflation, static or moving (predicted at the
// pose's time stamp). Only the clearance component grows with
// weight_adapt_factor, as in teb_local_planner. Assembly only: the reported
// clearance comes from the exact check of the whole band (CheckBand), which
// also samples between poses.
void VisitObstacles(TermBuilder& b) {
  const ObstacleTerms* obs = b.obstacles();
  if (!b.assembling() || obs == nullptr || obs->scene == nullptr) return;
  const OptimizationOptions& o = b.weights();
  const ObstacleOptions& oo = b.problem().config.obstacles;
  for (int i = 1; i < b.num_intervals(); ++i) {
    for (int k : (*obs->association)[i]) {
      const bool moving = obs->scene->obstacle(k).dynamic;
      const double w0 = moving ? o.weight_dynamic_obstacle : o.weight_obstacle;
      const double w1 =
          moving ? o.weight_dynamic_obstacle_inflation : o.weight_inflation;
      const Family family =
          moving ? Family::kDynamicClearance : Family::kClearance;
      if (!b.On(w0 > 0 || w1 > 0, {family})) continue;
      // A static obstacle's shape is the scene's (ShapeAt returns it for a
      // static obstacle), a moving one's its prediction at the pose's stamp.
      const ObstacleConstraint c{
          obs->footprint,
          moving ? b.Prediction(i, k, obs->stamps[i])
                 : &obs->scene->obstacle(k).shape,
          oo.min_obstacle_dist,
          moving ? oo.dynamic_obstacle_inflation_dist : oo.inflation_dist,
          // teb_local_planner's moving-obstacle edge has no exponent.
          moving ? 1.0 : o.obstacle_cost_exponent};
      PenaltySpec<2> spec =
          MakeSpec<2>({w0, w1}, {b.eps(), 0.0}, b.obstacle_weight_scale());
      spec.unscaled = {false, true};
      const char* term = moving ? "dynamic_obstacle" : "obstacle";
      b.Constraint(
          term, c,
          [&](const PenaltySpec<2>& s) { return CreateObstaclePenalty(c, s); },
          spec, {moving ? kDC : kC, -1}, i, k, b.pose(i));
    }
  }
}

// Clearance between poses (obstacle_options.segment_clearance): one block per
// segment i -> i + 1 and static point or circle associated with either end
// whose nearest place on the segment is within the association's inclusion
// distance of the footprint there (as the band moves in the round, that place
// may move between the poses). The static clearance's weight, epsilon and
// weight_adapt_factor. Assembly only.
void VisitSegmentObstacles(TermBuilder& b) {
  const ObstacleTerms* obs = b.obstacles();
  const ObstacleOptions& oo = b.problem().config.obstacles;
  if (!b.assembling() || !oo.segment_clearance || obs == nullptr ||
      obs->scene == nullptr)
    return;
  const OptimizationOptions& o = b.weights();
  if (!b.On(o.weight_obstacle > 0, {Family::kClearance})) return;
  const double near =
      oo.min_obstacle_dist *
      std::max(1.0, oo.obstacle_association_force_inclusion_factor);
  const std::vector<std::vector<int>>& at = *obs->association;
  std::vector<int> both;
  for (int i = 0; i < b.num_intervals(); ++i) {
    both.clear();
    std::set_union(at[i].begin(), at[i].end(), at[i + 1].begin(),
                   at[i + 1].end(), std::back_inserter(both));
    for (int k : both) {
      const SceneObstacle& ob = obs->scene->obstacle(k);
      if (ob.dynamic || ob.shape.vertices.size() != 1) continue;
      const SegmentObstacleConstraint c{obs->footprint, &ob.shape,
                                        oo.min_obstacle_dist};
      double g;
      c(b.pose(i), b.pose(i + 1), &g);
      if (!(oo.min_obstacle_dist - g < near)) continue;
      b.Constraint(
          "segment_obstacle", c,
          [&](const PenaltySpec<1>& sp) {
            return CreateSegmentObstaclePenalty(c, sp);
          },
          MakeSpec<1>({o.weight_obstacle}, {b.eps()},
                      b.obstacle_weight_scale()),
          {kC}, i, k, b.pose(i), b.pose(i + 1));
    }
  }
}

void VisitViaPoints(TermBuilder& b) {
  const double w = b.weights().weight_viapoint;
  const std::vector<Vec2>& vias = b.problem().via_points;
  if (!b.assembling()) return;
  const std::vector<int>& at = b.via_attachment();
  for (size_t k = 0; w > 0 && k < vias.size(); ++k) {
    if (k < at.size() && at[k] > 0) {
      b.Objective("via_points",
                  [&] { return ViaPointCost::Create(vias[k], w); },
                  {b.pose(at[k])});
    }
  }
}

// The preferred turning direction on the first three segments
// (teb_local_planner's AddEdgesPreferRotDir), while one is preferred. A
// penalty for both methods (no family).
void VisitPreferRotDir(TermBuilder& b) {
  const OptimizationOptions& o = b.weights();
  if (!b.assembling() || o.prefer_rotdir == RotDir::kNone ||
      o.weight_prefer_rotdir <= 0)
    return;
  const PreferRotDirConstraint c{o.prefer_rotdir == RotDir::kLeft ? 1.0 : -1.0};
  for (int i = 0; i < b.num_intervals() && i < 3; ++i) {
    b.Constraint(
        "prefer_rotdir", c,
        [&](const PenaltySpec<1>& s) {
          return CreatePreferRotDirPenalty(c, s);
        },
        MakeSpec<1>({o.weight_prefer_rotdir}, {0.0}), {-1}, i, -1, b.pose(i),
        b.pose(i + 1));
  }
}

// The velocity limits near static obstacles (teb_local_planner's
// AddEdgesVelocityObstacleRatio): one block per segment i and static obstacle
// associated with its first pose i, the start pose included (associated here:
// it is fixed, so its association does not change within a plan). A penalty
// for both methods (no family). Assembly only.
void VisitVelocityObstacleRatio(TermBuilder& b) {
  const ObstacleTerms* obs = b.obstacles();
  const OptimizationOptions& o = b.weights();
  if (!b.assembling() || o.weight_velocity_obstacle_ratio <= 0 ||
      obs == nullptr || obs->scene == nullptr)
    return;
  const RobotOptions& r = b.robot();
  const ObstacleOptions& oo = b.problem().config.obstacles;
  const double w = o.weight_velocity_obstacle_ratio;
  const std::vector<int> at_start =
      AssociatePose(*obs->scene, *obs->footprint, b.problem().start.pose,
                    obs->stamps.empty() ? 0.0 : obs->stamps[0], oo);
  for (int i = 0; i < b.num_intervals(); ++i) {
    for (int k : i == 0 ? at_start : (*obs->association)[i]) {
      if (obs->scene->obstacle(k).dynamic) continue;  // static ones only
      const VelocityObstacleRatioConstraint c{
          *obs->footprint,
          obs->scene->ShapeAt(k, 0.0),
          r.max_vel_x,
          r.max_vel_theta,
          oo.obstacle_proximity_ratio_max_vel,
          oo.obstacle_proximity_lower_bound,
          oo.obstacle_proximity_upper_bound,
          b.problem().config.trajectory.exact_arc_length};
      b.Constraint(
          "velocity_obstacle_ratio", c,
          [&](const PenaltySpec<4>& s) {
            return CreateVelocityObstacleRatioPenalty(c, s);
          },
          MakeSpec<4>({w, w, w, w}, {0.0, 0.0, 0.0, 0.0}), {-1, -1, -1, -1}, i,
          k, b.pose(i), b.pose(i + 1), b.dt(i));
    }
  }
}

}  // namespace

const std::vector<TermRow>& TermTable() {
  static const std::vector<TermRow> table = {
      {"velocity", VisitVelocity},
      {"acceleration", VisitAcceleration},
      {"kinematics", VisitKinematics},
      {"forward_drive", VisitForwardDrive},
      {"turning_radius", VisitTurningRadius},
      {"time_optimal", VisitTimeOptimal},
      {"shortest_path", VisitShortestPath},
      {"obstacle", VisitObstacles},
      {"segment_obstacle", VisitSegmentObstacles},
      {"via_points", VisitViaPoints},
      {"prefer_rotdir", VisitPreferRotDir},
      {"velocity_obstacle_ratio", VisitVelocityObstacleRatio},
  };
  return table;
}

void VisitTerms(TermBuilder& b) {
  for (const TermRow& row : TermTable()) row.visit(b);
}

Violations ComputeViolations(const Band& band, const Problem& problem) {
  Violations out;
  TermBuilder b(band, problem, &out);
  VisitTerms(b);
  return out;
}

}  // namespace tebvs
