// The assembly: which terms go on which blocks, with which weights. Adding a
// term is one Add() line here plus its file in costs/.
#include "teb/teb_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ceres/cost_function.h"
#include "core/trajectory.h"
#include "costs/acceleration.h"
#include "costs/forward_drive.h"
#include "costs/kinematics.h"
#include "costs/obstacle.h"
#include "costs/omni_acceleration.h"
#include "costs/omni_velocity.h"
#include "costs/shortest_path.h"
#include "costs/time_optimal.h"
#include "costs/turning_radius.h"
#include "costs/velocity.h"
#include "costs/via_point.h"

namespace tebvs {

std::vector<int> AttachViaPoints(const Band& band,
                                 const std::vector<Vec2>& via_points,
                                 bool ordered) {
  std::vector<int> out(via_points.size(), -1);
  const int n = band.num_poses();
  if (n < 3) return out;
  int from = 1;
  for (size_t k = 0; k < via_points.size(); ++k) {
    if (from > n - 2) break;
    double best = std::numeric_limits<double>::infinity();
    for (int i = from; i <= n - 2; ++i) {
      const double d = std::hypot(band.pose(i).x() - via_points[k].x,
                                  band.pose(i).y() - via_points[k].y);
      if (d < best) {
        best = d;
        out[k] = i;
      }
    }
    if (ordered) from = out[k] + 1;
  }
  return out;
}

int TebProblem::OffsetOf(const double* block) const {
  if (block >= first_dt_ && block < first_dt_ + num_intervals_) {
    return 4 * static_cast<int>(block - first_dt_);
  }
  const int pose = static_cast<int>((block - first_pose_) / 3);
  return pose == 0 || pose == num_intervals_ ? -1 : 4 * pose - 3;
}

void TebProblem::Add(const char* term, ceres::CostFunction* cost,
                     std::vector<double*> blocks) {
  blocks_.emplace_back(term, problem_->AddResidualBlock(cost, nullptr, blocks));
  BandResidualBlock b;
  b.cost = cost;
  b.num_blocks = static_cast<int>(blocks.size());
  for (int k = 0; k < b.num_blocks; ++k) {
    b.values[k] = blocks[k];
    b.offset[k] = OffsetOf(blocks[k]);
    b.size[k] = cost->parameter_block_sizes()[k];
  }
  band_blocks_.push_back(b);
}

BandedLevenbergMarquardt TebProblem::MakeBandedSolver() const {
  const int unknowns = std::max(0, 4 * num_intervals_ - 3);
  std::vector<bool> is_dt(unknowns, false);
  for (int k = 0; k < num_intervals_; ++k) is_dt[4 * k] = true;
  return BandedLevenbergMarquardt(band_blocks_, unknowns, std::move(is_dt),
                                  dt_manifold_.get());
}

TebProblem::TebProblem(Band* band, const Problem& p,
                       const std::vector<int>& via_attachment,
                       DtLowerBound dt_lower_bound,
                       const ObstacleTerms* obstacles) {
  ceres::Problem::Options po;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_ = std::make_unique<ceres::Problem>(po);
  const RobotOptions& r = p.config.robot;
  const OptimizationOptions& o = p.config.optimization;
  const double dt_min = p.config.trajectory.dt_min;
  const double eps = o.penalty_epsilon;
  const bool omni = r.kinematics == Kinematics::kOmni;
  const int n = band->num_intervals();

  std::vector<Pose2>& poses = band->poses();
  std::vector<double>& dts = band->dts();
  static_assert(sizeof(Pose2) == 3 * sizeof(double),
                "poses must be contiguous triples");
  first_pose_ = poses[0].data();
  first_dt_ = dts.data();
  num_intervals_ = n;
  auto pose = [&](int i) { return poses[i].data(); };
  auto dt = [&](int i) { return &dts[i]; };

  // Parameter blocks first, so that bounds and manifolds can be set.
  for (int i = 0; i <= n; ++i) problem_->AddParameterBlock(pose(i), 3);
  if (dt_lower_bound == DtLowerBound::kManifold) {
    dt_manifold_ = std::make_unique<DtLowerBoundManifold>(dt_min);
  }
  for (int i = 0; i < n; ++i) {
    // Start strictly inside: the manifold needs dt > dt_min.
    dts[i] = std::max(dts[i], dt_min * (1.0 + 1e-9) + 1e-12);
    problem_->AddParameterBlock(dt(i), 1);
    if (dt_manifold_) {
      problem_->SetManifold(dt(i), dt_manifold_.get());
    } else {
      problem_->SetParameterLowerBound(dt(i), 0, dt_min);
    }
  }
  problem_->SetParameterBlockConstant(pose(0));
  problem_->SetParameterBlockConstant(pose(n));

  // Velocity.
  const bool vel_on = o.weight_max_vel_x > 0 || o.weight_max_vel_theta > 0 ||
                      (omni && o.weight_max_vel_y > 0);
  for (int i = 0; vel_on && i < n; ++i) {
    if (omni) {
      const OmniVelocityConstraint c{r.max_vel_x, r.max_vel_x_backwards,
                                     r.max_vel_y, r.max_vel_theta,
                                     EffectiveMaxVelTrans(r)};
      const double wx = o.weight_max_vel_x, wy = o.weight_max_vel_y,
                   wt = o.weight_max_vel_theta;
      // teb_local_planner applies no epsilon to the lateral limit (vy is often
      // near zero).
      Add("velocity",
          CreateOmniVelocityPenalty(
              c, MakeSpec<7>({wx, wx, wy, wy, wt, wt, wx},
                             {eps, eps, 0, 0, eps, eps, eps})),
          {pose(i), pose(i + 1), dt(i)});
    } else {
      const VelocityConstraint c{r.max_vel_x, r.max_vel_x_backwards,
                                 r.max_vel_theta};
      const double wx = o.weight_max_vel_x, wt = o.weight_max_vel_theta;
      Add("velocity",
          CreateVelocityPenalty(
              c, MakeSpec<4>({wx, wx, wt, wt}, {eps, eps, eps, eps})),
          {pose(i), pose(i + 1), dt(i)});
    }
  }

  // Acceleration: start, between segments, goal.
  const bool acc_on = o.weight_acc_lim_x > 0 || o.weight_acc_lim_theta > 0 ||
                      (omni && o.weight_acc_lim_y > 0);
  if (acc_on && n >= 1) {
    const double wx = o.weight_acc_lim_x, wy = o.weight_acc_lim_y,
                 wt = o.weight_acc_lim_theta;
    if (omni) {
      const OmniAccelerationLimits lim{r.acc_lim_x, r.acc_lim_y,
                                       r.acc_lim_theta};
      const auto spec =
          MakeSpec<6>({wx, wx, wy, wy, wt, wt}, {eps, eps, eps, eps, eps, eps});
      Add("acceleration",
          CreateOmniAccelerationStartPenalty(
              {lim, p.start.v, p.start.vy, p.start.omega}, spec),
          {pose(0), pose(1), dt(0)});
      for (int i = 0; i + 1 < n; ++i) {
        Add("acceleration", CreateOmniAccelerationPenalty({lim}, spec),
            {pose(i), pose(i + 1), pose(i + 2), dt(i), dt(i + 1)});
      }
      Add("acceleration",
          CreateOmniAccelerationGoalPenalty({lim, p.goal.v}, spec),
          {pose(n - 1), pose(n), dt(n - 1)});
    } else {
      const auto spec = MakeSpec<4>({wx, wx, wt, wt}, {eps, eps, eps, eps});
      Add("acceleration",
          CreateAccelerationStartPenalty(
              {r.acc_lim_x, r.acc_lim_theta, p.start.v, p.start.omega}, spec),
          {pose(0), pose(1), dt(0)});
      for (int i = 0; i + 1 < n; ++i) {
        Add("acceleration",
            CreateAccelerationPenalty({r.acc_lim_x, r.acc_lim_theta}, spec),
            {pose(i), pose(i + 1), pose(i + 2), dt(i), dt(i + 1)});
      }
      Add("acceleration",
          CreateAccelerationGoalPenalty(
              {r.acc_lim_x, r.acc_lim_theta, p.goal.v}, spec),
          {pose(n - 1), pose(n), dt(n - 1)});
    }
  }

  // Kinematics: non-holonomic equality (diff-drive, car-like), forward drive
  // (diff-drive; teb_local_planner's car-like edge has none: a car may
  // reverse), turning radius (car-like).
  if (!omni) {
    for (int i = 0; o.weight_kinematics_nh > 0 && i < n; ++i) {
      Add("kinematics",
          CreateKinematicsPenalty(MakeSpec<1>({o.weight_kinematics_nh}, {0.0})),
          {pose(i), pose(i + 1)});
    }
  }
  if (r.kinematics == Kinematics::kDiffDrive) {
    for (int i = 0; o.weight_kinematics_forward_drive > 0 && i < n; ++i) {
      Add("forward_drive",
          CreateForwardDrivePenalty(
              MakeSpec<1>({o.weight_kinematics_forward_drive}, {0.0})),
          {pose(i), pose(i + 1)});
    }
  }
  if (r.kinematics == Kinematics::kCarLike) {
    for (int i = 0; o.weight_kinematics_turning_radius > 0 && i < n; ++i) {
      Add("turning_radius",
          CreateTurningRadiusPenalty(
              {r.min_turning_radius},
              MakeSpec<1>({o.weight_kinematics_turning_radius}, {0.0})),
          {pose(i), pose(i + 1)});
    }
  }

  // Objectives.
  for (int i = 0; o.weight_optimaltime > 0 && i < n; ++i) {
    Add("time_optimal", TimeOptimalCost::Create(o.weight_optimaltime), {dt(i)});
  }
  for (int i = 0; o.weight_shortest_path > 0 && i < n; ++i) {
    Add("shortest_path", ShortestPathCost::Create(o.weight_shortest_path),
        {pose(i), pose(i + 1)});
  }
  // Obstacles: clearance with inflation, static or moving (predicted at the
  // pose's time stamp). Only the clearance component grows with
  // weight_adapt_factor, as in teb_local_planner.
  if (obstacles != nullptr && obstacles->scene != nullptr) {
    const ObstacleOptions& oo = p.config.obstacles;
    for (int i = 1; i < n; ++i) {
      for (int k : (*obstacles->association)[i]) {
        const bool moving = obstacles->scene->obstacle(k).dynamic;
        const double w0 =
            moving ? o.weight_dynamic_obstacle : o.weight_obstacle;
        const double w1 =
            moving ? o.weight_dynamic_obstacle_inflation : o.weight_inflation;
        if (w0 <= 0 && w1 <= 0) continue;
        ObstacleConstraint c{
            *obstacles->footprint,
            obstacles->scene->ShapeAt(k, obstacles->stamps[i]),
            oo.min_obstacle_dist,
            moving ? oo.dynamic_obstacle_inflation_dist : oo.inflation_dist};
        PenaltySpec<2> spec =
            MakeSpec<2>({w0, w1}, {eps, 0.0}, &obstacle_weight_scale_);
        spec.unscaled = {false, true};
        Add(moving ? "dynamic_obstacle" : "obstacle",
            CreateObstaclePenalty(c, spec), {pose(i)});
      }
    }
  }
  for (size_t k = 0; o.weight_viapoint > 0 && k < p.via_points.size(); ++k) {
    if (k < via_attachment.size() && via_attachment[k] > 0) {
      Add("via_points",
          ViaPointCost::Create(p.via_points[k], o.weight_viapoint),
          {pose(via_attachment[k])});
    }
  }
}

std::map<std::string, double> TebProblem::CostPerTerm() {
  std::map<std::string, double> out;
  for (const auto& [term, id] : blocks_) {
    double cost = 0.0;
    if (problem_->EvaluateResidualBlock(id, /*apply_loss_function=*/true, &cost,
                                        nullptr, nullptr)) {
      out[term] += cost;
    }
  }
  return out;
}

double TebProblem::TotalCost() {
  double cost = 0.0;
  problem_->Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr,
                     nullptr);
  return cost;
}

}  // namespace tebvs
