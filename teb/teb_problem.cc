// The assembly: which terms go on which blocks, with which weights. Adding a
// term is one Add() line here plus its file in costs/.
#include "teb/teb_problem.h"

#include <algorithm>
#include <array>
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
constexpr const char* kFamilyNames[kNumFamilies] = {
    "velocity",  "angular_velocity",  "acceleration",   "angular_acceleration",
    "clearance", "dynamic_clearance", "turning_radius", "forward_drive",
    "kinematics"};
}  // namespace

const char* FamilyName(Family f) { return kFamilyNames[static_cast<int>(f)]; }

std::array<bool, kNumFamilies> SplitFamilies(const AdmmOptions& admm) {
  std::array<bool, kNumFamilies> out{};
  if (!admm.split.empty()) {
    for (const std::string& name : admm.split) {
      for (int f = 0; f < kNumFamilies; ++f)
        out[f] = out[f] || name == kFamilyNames[f];
    }
  } else if (admm.preset == "paper") {
    out[kV] = out[kW] = true;
  } else {
    // Default: every limit and the kinematics equality; forward drive stays a
    // penalty (split, it is a sign constraint on every segment that the
    // examples never need hard, and it stalled car_like_turn). Measured in the
    // README (Status).
    out.fill(true);
    out[kFD] = false;
  }
  return out;
}

template <int N>
PenaltySpec<N> TebProblem::Bind(PenaltySpec<N> spec, const char* term,
                                bool equality, const std::array<int, N>& family,
                                int anchor_pose, int obstacle) {
  if (split_families_ == nullptr) return spec;
  bool any = false;
  for (int i = 0; i < N; ++i) {
    spec.split[i] = family[i] >= 0 && (*split_families_)[family[i]];
    any = any || spec.split[i];
  }
  if (!any) return spec;
  split_storage_.push_back(std::make_unique<double[]>(2 * N));  // zeros
  double* slack = split_storage_.back().get();
  double* multiplier = slack + N;
  spec.slack = joint_slack_ && !equality ? nullptr : slack;
  spec.multiplier = multiplier;
  spec.value_mode = &value_mode_;
  spec.rho = equality ? &gamma_ : &rho_;
  const int block = static_cast<int>(band_blocks_.size());
  split_blocks_.push_back(block);
  for (int i = 0; i < N; ++i) {
    if (!spec.split[i]) continue;
    split_.push_back({static_cast<Family>(family[i]), equality, term,
                      anchor_pose, i, obstacle, block, slack + i,
                      multiplier + i});
  }
  return spec;
}

void TebProblem::EvaluateSplit(std::vector<double>* g, double* objective) {
  g->assign(split_.size(), 0.0);
  value_mode_ = true;  // split components return g; the others their residuals
  std::vector<double> r;
  std::vector<char> is_split;
  double f = 0.0;
  size_t next = 0;  // split_ is ordered by block
  for (int b = 0; b < static_cast<int>(band_blocks_.size()); ++b) {
    const BandResidualBlock& blk = band_blocks_[b];
    const int m = blk.cost->num_residuals();
    r.resize(m);
    is_split.assign(m, 0);
    blk.cost->Evaluate(blk.values.data(), r.data(), nullptr);
    for (; next < split_.size() && split_[next].block == b; ++next) {
      const SplitComponent& c = split_[next];
      (*g)[next] = r[c.component];  // value mode: the residual is g
      is_split[c.component] = 1;
    }
    for (int i = 0; i < m; ++i) {
      if (!is_split[i]) f += 0.5 * r[i] * r[i];
    }
  }
  value_mode_ = false;
  *objective = f;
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
                       const ObstacleTerms* obstacles,
                       const std::array<bool, kNumFamilies>* split) {
  split_families_ = split;
  if (split != nullptr) {
    rho_ = p.config.admm.rho;
    gamma_ = p.config.admm.gamma;
    joint_slack_ = p.config.admm.joint_slack;
  }
  auto Splits = [&](int family) {
    return split != nullptr && (*split)[family];
  };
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
                      (omni && o.weight_max_vel_y > 0) || Splits(kV) ||
                      Splits(kW);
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
              c, Bind<7>(MakeSpec<7>({wx, wx, wy, wy, wt, wt, wx},
                                     {eps, eps, 0, 0, eps, eps, eps}),
                         "velocity", false, {kV, kV, kV, kV, kW, kW, kV}, i)),
          {pose(i), pose(i + 1), dt(i)});
    } else {
      const VelocityConstraint c{r.max_vel_x, r.max_vel_x_backwards,
                                 r.max_vel_theta};
      const double wx = o.weight_max_vel_x, wt = o.weight_max_vel_theta;
      Add("velocity",
          CreateVelocityPenalty(
              c, Bind<4>(MakeSpec<4>({wx, wx, wt, wt}, {eps, eps, eps, eps}),
                         "velocity", false, {kV, kV, kW, kW}, i)),
          {pose(i), pose(i + 1), dt(i)});
    }
  }

  // Acceleration: start, between segments, goal.
  const bool acc_on = o.weight_acc_lim_x > 0 || o.weight_acc_lim_theta > 0 ||
                      (omni && o.weight_acc_lim_y > 0) || Splits(kA) ||
                      Splits(kAA);
  if (acc_on && n >= 1) {
    const double wx = o.weight_acc_lim_x, wy = o.weight_acc_lim_y,
                 wt = o.weight_acc_lim_theta;
    if (omni) {
      const OmniAccelerationLimits lim{r.acc_lim_x, r.acc_lim_y,
                                       r.acc_lim_theta};
      const auto spec =
          MakeSpec<6>({wx, wx, wy, wy, wt, wt}, {eps, eps, eps, eps, eps, eps});
      const std::array<int, 6> fam = {kA, kA, kA, kA, kAA, kAA};
      Add("acceleration",
          CreateOmniAccelerationStartPenalty(
              {lim, p.start.v, p.start.vy, p.start.omega},
              Bind<6>(spec, "acceleration_start", false, fam, 0)),
          {pose(0), pose(1), dt(0)});
      for (int i = 0; i + 1 < n; ++i) {
        Add("acceleration",
            CreateOmniAccelerationPenalty(
                {lim}, Bind<6>(spec, "acceleration", false, fam, i)),
            {pose(i), pose(i + 1), pose(i + 2), dt(i), dt(i + 1)});
      }
      Add("acceleration",
          CreateOmniAccelerationGoalPenalty(
              {lim, p.goal.v},
              Bind<6>(spec, "acceleration_goal", false, fam, n - 1)),
          {pose(n - 1), pose(n), dt(n - 1)});
    } else {
      const auto spec = MakeSpec<4>({wx, wx, wt, wt}, {eps, eps, eps, eps});
      const std::array<int, 4> fam = {kA, kA, kAA, kAA};
      Add("acceleration",
          CreateAccelerationStartPenalty(
              {r.acc_lim_x, r.acc_lim_theta, p.start.v, p.start.omega},
              Bind<4>(spec, "acceleration_start", false, fam, 0)),
          {pose(0), pose(1), dt(0)});
      for (int i = 0; i + 1 < n; ++i) {
        Add("acceleration",
            CreateAccelerationPenalty(
                {r.acc_lim_x, r.acc_lim_theta},
                Bind<4>(spec, "acceleration", false, fam, i)),
            {pose(i), pose(i + 1), pose(i + 2), dt(i), dt(i + 1)});
      }
      Add("acceleration",
          CreateAccelerationGoalPenalty(
              {r.acc_lim_x, r.acc_lim_theta, p.goal.v},
              Bind<4>(spec, "acceleration_goal", false, fam, n - 1)),
          {pose(n - 1), pose(n), dt(n - 1)});
    }
  }

  // Kinematics: non-holonomic equality (diff-drive, car-like), forward drive
  // (diff-drive; teb_local_planner's car-like edge has none: a car may
  // reverse), turning radius (car-like).
  if (!omni) {
    for (int i = 0; (o.weight_kinematics_nh > 0 || Splits(kK)) && i < n; ++i) {
      Add("kinematics",
          CreateKinematicsPenalty(
              Bind<1>(MakeSpec<1>({o.weight_kinematics_nh}, {0.0}),
                      "kinematics", true, {kK}, i)),
          {pose(i), pose(i + 1)});
    }
  }
  if (r.kinematics == Kinematics::kDiffDrive) {
    for (int i = 0;
         (o.weight_kinematics_forward_drive > 0 || Splits(kFD)) && i < n; ++i) {
      Add("forward_drive",
          CreateForwardDrivePenalty(
              Bind<1>(MakeSpec<1>({o.weight_kinematics_forward_drive}, {0.0}),
                      "forward_drive", false, {kFD}, i)),
          {pose(i), pose(i + 1)});
    }
  }
  if (r.kinematics == Kinematics::kCarLike) {
    for (int i = 0;
         (o.weight_kinematics_turning_radius > 0 || Splits(kTR)) && i < n;
         ++i) {
      Add("turning_radius",
          CreateTurningRadiusPenalty(
              {r.min_turning_radius},
              Bind<1>(MakeSpec<1>({o.weight_kinematics_turning_radius}, {0.0}),
                      "turning_radius", false, {kTR}, i)),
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
        if (w0 <= 0 && w1 <= 0 && !Splits(moving ? kDC : kC)) continue;
        ObstacleConstraint c{
            *obstacles->footprint,
            obstacles->scene->ShapeAt(k, obstacles->stamps[i]),
            oo.min_obstacle_dist,
            moving ? oo.dynamic_obstacle_inflation_dist : oo.inflation_dist};
        PenaltySpec<2> spec =
            MakeSpec<2>({w0, w1}, {eps, 0.0}, &obstacle_weight_scale_);
        spec.unscaled = {false, true};
        const char* term = moving ? "dynamic_obstacle" : "obstacle";
        Add(term,
            CreateObstaclePenalty(
                c, Bind<2>(spec, term, false, {moving ? kDC : kC, -1}, i, k)),
            {pose(i)});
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
