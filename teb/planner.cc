// The classic TEB loop: no_outer_iterations rounds of {resize if needed,
// rebuild the Ceres problem only if the band changed, no_inner_iterations
// Levenberg-Marquardt iterations}, with obstacle weights multiplied by
// weight_adapt_factor after each round as teb_local_planner does, inside an
// optional time budget.
//
// Linear solver: SPARSE_NORMAL_CHOLESKY. The Jacobian of a band is banded (each
// residual touches at most three consecutive poses); on 20-200 poses sparse
// Cholesky beats the dense solvers, which grow cubically (measured in
// bench/teb_bench.cc, README "Benchmarks").
#include "teb/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "ceres/solver.h"
#include "collision/association.h"
#include "collision/scene.h"
#include "core/trajectory.h"
#include "core/validate.h"
#include "teb/command.h"
#include "teb/detour.h"
#include "teb/round_solver.h"
#include "teb/teb_problem.h"

namespace tebvs {

struct Planner::Impl {
  SolverSettings settings;
  std::shared_ptr<RoundSolver> split_solver;  // TEB-VS (admm/), may be null
  Band band;
  // The scene and what it was built from.
  std::shared_ptr<const CollisionScene> scene;
  std::vector<Obstacle> scene_obstacles;
  std::optional<MapSpec> scene_map;
  bool scene_dynamic = true;
  bool scene_unknown_occupied = false;
};

Planner::Planner() : Planner(SolverSettings()) {}
Planner::Planner(SolverSettings settings,
                 std::shared_ptr<RoundSolver> split_solver)
    : Planner(settings) {
  impl_->split_solver = std::move(split_solver);
}
Planner::Planner(SolverSettings settings) : impl_(std::make_unique<Impl>()) {
  impl_->settings = settings;
}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

void Planner::Reset() { impl_->band = Band(); }
const Band& Planner::band() const { return impl_->band; }
std::shared_ptr<const CollisionScene> Planner::scene() const {
  return impl_->scene;
}

namespace {

bool Finite(const Pose2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) &&
         std::isfinite(p.theta());
}

bool BandFinite(const Band& band) {
  for (const Pose2& p : band.poses()) {
    if (!Finite(p)) return false;
  }
  for (double dt : band.dts()) {
    if (!std::isfinite(dt) || dt <= 0) return false;
  }
  return true;
}

// Largest difference between the band's time stamps and those the moving
// obstacles were predicted at, over the poses a moving obstacle is associated
// with (infinite when the band was resized since).
double StampDrift(const std::vector<double>& now,
                  const std::vector<double>& predicted,
                  const std::vector<std::vector<int>>& association,
                  const CollisionScene& scene) {
  if (now.size() != predicted.size() || now.size() != association.size())
    return std::numeric_limits<double>::infinity();
  double drift = 0;
  for (size_t k = 0; k < now.size(); ++k) {
    for (int i : association[k]) {
      if (!scene.obstacle(i).dynamic) continue;
      drift = std::max(drift, std::abs(now[k] - predicted[k]));
      break;
    }
  }
  return drift;
}

// Without an initial path, a band with via-points starts along start ->
// via-points -> goal: pulling a straight band sideways against the stiff
// kinematics term takes hundreds of iterations (examples/via_points.json: 0.78
// m short of the via-point after 4 x 5). Unordered via-points are visited in
// the order of their projection on start -> goal.
std::vector<Vec2> ViaPointPath(const Problem& p) {
  std::vector<Vec2> vias = p.via_points;
  if (!p.config.trajectory.via_points_ordered) {
    const double dx = p.goal.pose.x() - p.start.pose.x();
    const double dy = p.goal.pose.y() - p.start.pose.y();
    auto along = [&](const Vec2& v) {
      return (v.x - p.start.pose.x()) * dx + (v.y - p.start.pose.y()) * dy;
    };
    std::stable_sort(
        vias.begin(), vias.end(),
        [&](const Vec2& a, const Vec2& b) { return along(a) < along(b); });
  }
  std::vector<Vec2> path = {p.start.pose.position()};
  path.insert(path.end(), vias.begin(), vias.end());
  path.push_back(p.goal.pose.position());
  return path;
}

}  // namespace

StatusOr<Result> Planner::Plan(const Problem& p) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  Status status = ValidateProblem(p);
  if (!status.ok()) return status;
  const bool split = p.method == Method::kTebVs;
  RoundSolver* const split_solver = impl_->split_solver.get();
  if (split && split_solver == nullptr) {
    return InvalidArgumentError(
        "/method: \"teb_vs\" needs a planner from tebvs::MakePlanner() "
        "(admm/)");
  }
  const PlannerConfig& cfg = p.config;
  const TrajectoryOptions& tr = cfg.trajectory;
  Band& band = impl_->band;

  // Warm start or (re)initialize.
  bool warm = false;
  if (band.num_poses() >= 2) {
    const Pose2& old_goal = band.poses().back();
    warm = std::hypot(p.goal.pose.x() - old_goal.x(),
                      p.goal.pose.y() - old_goal.y()) <
               tr.force_reinit_new_goal_dist &&
           std::abs(NormalizeAngle(p.goal.pose.theta() - old_goal.theta())) <
               tr.force_reinit_new_goal_angular;
  }
  Result result;
  result.method = p.method;
  // The collision scene (broad phase, map cells) and the footprint.
  Impl& im = *impl_;
  const bool same_scene =
      im.scene && im.scene_obstacles == p.obstacles && im.scene_map == p.map &&
      im.scene_dynamic == cfg.obstacles.include_dynamic_obstacles &&
      im.scene_unknown_occupied == cfg.obstacles.unknown_is_occupied;
  if (!same_scene) {
    im.scene.reset();
    if (!p.obstacles.empty() || p.map) {
      StatusOr<std::shared_ptr<const CollisionScene>> built =
          CollisionScene::Build(p);
      if (!built.ok()) return built.status();
      im.scene = std::move(built).value();
      im.scene_obstacles = p.obstacles;
      im.scene_map = p.map;
      im.scene_dynamic = cfg.obstacles.include_dynamic_obstacles;
      im.scene_unknown_occupied = cfg.obstacles.unknown_is_occupied;
    }
  }
  const std::shared_ptr<const CollisionScene> scene = im.scene;
  const Footprint footprint = Footprint::From(cfg.robot.footprint);
  if (warm) {
    band.UpdateStart(p.start.pose, tr.min_samples,
                     cfg.robot.max_vel_x / cfg.robot.max_vel_theta);
    band.SetGoal(p.goal.pose);
  } else {
    // Start ... goal through the initial path's inner points or the
    // via-points; each leg a static obstacle blocks goes round it
    // (trajectory.detour_search, teb/detour.h).
    std::vector<Vec2> path;
    if (p.initial_path.size() >= 2) {
      path = {p.start.pose.position()};
      path.insert(path.end(), p.initial_path.begin() + 1,
                  p.initial_path.end() - 1);
      path.push_back(p.goal.pose.position());
    } else {
      path = ViaPointPath(p);  // start, the via-points (if any), goal
    }
    if (scene && tr.detour_search) {
      DetourOptions d;
      d.resolution = tr.detour_resolution;
      d.margin = tr.detour_margin;
      d.blocked = InscribedRadius(footprint);
      d.wanted = footprint.bounding_radius + cfg.obstacles.min_obstacle_dist;
      path = RouteAround(*scene, path, d);
    }
    band.InitAlongPath(p.start.pose, path, p.goal.pose,
                       BandInitOptions::From(cfg));
  }
  std::vector<std::vector<int>> association;
  ObstacleTerms obstacle_terms;
  obstacle_terms.scene = scene.get();
  obstacle_terms.footprint = &footprint;
  obstacle_terms.association = &association;
  bool moving_obstacles = false;
  for (int k = 0; scene && k < scene->size(); ++k) {
    moving_obstacles = moving_obstacles || scene->obstacle(k).dynamic;
  }

  ceres::Solver::Options options;
  options.linear_solver_type = impl_->settings.dense_linear_solver
                                   ? ceres::DENSE_QR
                                   : ceres::SPARSE_NORMAL_CHOLESKY;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.num_threads = 1;
  options.max_num_iterations = cfg.optimization.no_inner_iterations;
  options.initial_trust_region_radius =
      impl_->settings.initial_trust_region_radius;
  options.min_lm_diagonal = impl_->settings.min_lm_diagonal;
  // TEB-VS always runs on the banded solver (its x-step re-solves the same
  // residual blocks).
  const bool use_banded = split || (impl_->settings.banded_solver &&
                                    impl_->settings.dt_bound_with_manifold);
  std::array<bool, kNumFamilies> families{};
  if (split) {
    families = split_solver->SplitFamiliesFor(p);
    split_solver->BeginPlan(p, warm);
  }
  const DtLowerBound dt_mode = impl_->settings.dt_bound_with_manifold || split
                                   ? DtLowerBound::kManifold
                                   : DtLowerBound::kParameterBound;

  const double budget = cfg.optimization.max_solve_time;
  std::unique_ptr<TebProblem> teb;
  std::vector<int> via;
  double weight_multiplier = 1.0;
  bool time_up = false;
  bool failed = false;
  ceres::TerminationType last = ceres::NO_CONVERGENCE;
  // admm.classic_start: a cold TEB-VS plan solves its first round with
  // penalties only and splits from that band. ADMM from the initial band let
  // examples/obstacles.json cross a segment obstacle, stalled car_like_turn
  // inside its turning radius and threw a pose into the field of BARN world
  // 195 (docs/design.md).
  // With moving obstacles the classic phase lasts until the band's time
  // stamps settle (below), so that the split rounds start from a band that
  // already waits for or passes a crossing obstacle.
  bool classic_phase = false;
  // Moving obstacles are predicted at the time stamps of the band at the start
  // of a round; when the last round of a cold plan has moved the stamps by more
  // than dt_hysteresis (a band that learned to wait for a crossing obstacle),
  // the prediction is stale and up to dynamic_obstacle_extra_rounds more
  // rounds run with it refreshed. A warm plan leaves that to the next cycle:
  // in closed loop the extra rounds every cycle made TEB swerve in front of a
  // crossing obstacle (docs/design.md, "Moving obstacles").
  int rounds = cfg.optimization.no_outer_iterations;
  int extra_rounds_left = moving_obstacles && !warm
                              ? cfg.obstacles.dynamic_obstacle_extra_rounds
                              : 0;
  for (int round = 0; round < rounds; ++round) {
    // The first round always runs, with at least one solver iteration: under a
    // budget below the cost of one iteration the robot still gets an optimized
    // command (docs/design.md, "Time budget").
    if (round > 0 && budget > 0 && elapsed() >= budget) {
      time_up = true;
      break;
    }
    if (tr.teb_autosize && band.NeedsResize(tr.dt_ref, tr.dt_hysteresis,
                                            tr.min_samples, tr.max_samples)) {
      teb.reset();  // it points into the band's storage
      band.AutoResize(tr.dt_ref, tr.dt_hysteresis, tr.min_samples,
                      tr.max_samples);
    }
    std::vector<int> new_via =
        AttachViaPoints(band, p.via_points, tr.via_points_ordered);
    if (new_via != via) {
      via = std::move(new_via);
      teb.reset();
    }
    if (scene) {
      // Re-associate each round; moving obstacles move with the band's time
      // stamps.
      std::vector<std::vector<int>> assoc =
          AssociateObstacles(*scene, footprint, band, cfg.obstacles);
      if (assoc != association || moving_obstacles) {
        association = std::move(assoc);
        obstacle_terms.stamps = band.TimeStamps();
        teb.reset();
      }
    }
    if (round == 0) classic_phase = split && !warm && cfg.admm.classic_start;
    const bool split_round = split && !classic_phase;
    bool rebuilt = false;
    if (!teb) {
      teb = std::make_unique<TebProblem>(&band, p, via, dt_mode,
                                         scene ? &obstacle_terms : nullptr,
                                         split_round ? &families : nullptr);
      ++result.stats.problem_builds;
      rebuilt = true;
    }
    *teb->obstacle_weight_scale() = weight_multiplier;
    if (budget > 0)
      options.max_solver_time_in_seconds = std::max(budget - elapsed(), 1e-6);
    if (split_round) {
      BandedLmOptions lm;
      lm.max_iterations = cfg.optimization.no_inner_iterations;
      lm.initial_trust_region_radius =
          impl_->settings.initial_trust_region_radius;
      lm.min_lm_diagonal = impl_->settings.min_lm_diagonal;
      const RoundOutcome out = split_solver->SolveRound(
          teb.get(), band, rebuilt, round + 1 == rounds, lm,
          budget > 0 ? options.max_solver_time_in_seconds : 0.0, &result);
      result.stats.ceres_iterations += out.lm_iterations;
      last = out.failed
                 ? ceres::FAILURE
                 : (out.converged ? ceres::CONVERGENCE : ceres::NO_CONVERGENCE);
      if (out.failed) result.message = "the band could not be evaluated";
      if (out.time_limit) time_up = true;
    } else if (use_banded) {
      BandedLmOptions lm;
      lm.max_iterations = cfg.optimization.no_inner_iterations;
      lm.initial_trust_region_radius =
          impl_->settings.initial_trust_region_radius;
      lm.min_lm_diagonal = impl_->settings.min_lm_diagonal;
      lm.max_time_seconds =
          budget > 0 ? options.max_solver_time_in_seconds : 0.0;
      const BandedLmSummary summary = teb->MakeBandedSolver().Solve(lm);
      result.stats.ceres_iterations += summary.iterations;
      last =
          summary.termination == BandedLmSummary::Termination::kConvergence
              ? ceres::CONVERGENCE
              : (summary.termination == BandedLmSummary::Termination::kFailure
                     ? ceres::FAILURE
                     : ceres::NO_CONVERGENCE);
      if (last == ceres::FAILURE)
        result.message = "the band could not be evaluated";
    } else {
      ceres::Solver::Summary summary;
      ceres::Solve(options, &teb->problem(), &summary);
      result.stats.ceres_iterations +=
          summary.num_successful_steps + summary.num_unsuccessful_steps;
      last = summary.termination_type;
      if (last == ceres::FAILURE) result.message = "Ceres: " + summary.message;
    }
    ++result.stats.outer_iterations;
    if (last == ceres::FAILURE || !BandFinite(band)) {
      failed = true;
      break;
    }
    if (budget > 0 && elapsed() >= budget) {
      time_up = true;
      break;
    }
    const bool stamps_drifted =
        moving_obstacles && StampDrift(band.TimeStamps(), obstacle_terms.stamps,
                                       association, *scene) > tr.dt_hysteresis;
    if (classic_phase && !(stamps_drifted && extra_rounds_left > 0)) {
      // The split rounds start from this band (at least one of them).
      classic_phase = false;
      teb.reset();
      if (round + 1 == rounds) ++rounds;
    } else if (round + 1 == rounds && stamps_drifted && extra_rounds_left > 0 &&
               !split_round) {
      // Not after a split round: its last round has spent the ADMM iterations,
      // so a further round would only resize the band and leave it
      // unoptimized.
      ++rounds;
      --extra_rounds_left;
    }
    weight_multiplier *= cfg.optimization.weight_adapt_factor;
  }

  if (failed || !BandFinite(band)) {
    result.status = PlanStatus::kFailed;
    if (result.message.empty()) result.message = "the band became non-finite";
  } else if (time_up) {
    result.status = PlanStatus::kTimeLimit;
    result.message = "max_solve_time reached";
  } else if (last == ceres::CONVERGENCE) {
    result.status = PlanStatus::kConverged;
  } else {
    result.status = PlanStatus::kIterationLimit;
  }
  if (teb && !failed) result.stats.cost = teb->CostPerTerm();
  teb.reset();

  result.trajectory = MakeTrajectory(band, p);
  result.duration = band.Duration();
  result.violations = ComputeViolations(band, p);
  result.command = ExtractCommand(band, cfg);
  result.stats.poses = band.num_poses();
  if (band.num_poses() >= tr.max_samples && band.num_intervals() > 0) {
    // A goal beyond max_samples poses at dt_ref: the intervals are longer than
    // the terms were tuned for, and the soft limits give way (a goal 1e5 m
    // away: 16 m/s over max_vel_x).
    const double mean_dt = band.Duration() / band.num_intervals();
    if (mean_dt > 2.0 * (tr.dt_ref + tr.dt_hysteresis)) {
      result.warnings.push_back(
          "the band has max_samples (" + std::to_string(tr.max_samples) +
          ") poses and its intervals average " + FormatNumber(mean_dt) +
          " s against dt_ref " + FormatNumber(tr.dt_ref) +
          " s: the goal is too far for this resolution, limits may be far "
          "exceeded (plan to a nearer local goal or raise max_samples)");
    }
  }
  if (scene && !scene->empty()) {
    // Exact clearance over all poses and samples between them;
    // teb_local_planner's feasibility check over the first
    // feasibility_check_no_poses poses.
    // Inside max_solve_time: what is left of it, at least a tenth of it.
    const double check_time =
        budget > 0 ? std::max(0.1 * budget, budget - elapsed()) : 0.0;
    const BandClearance c =
        CheckBand(*scene, footprint, band, tr.feasibility_check_no_poses, 0.05,
                  0.1, check_time);
    if (!c.complete)
      result.warnings.push_back(
          "the clearance beyond the first feasibility_check_no_poses poses "
          "was checked only in part (max_solve_time reached, or segments "
          "longer than 50 m sampled coarsely)");
    if (std::isfinite(c.min_clearance)) result.min_clearance = c.min_clearance;
    result.violations.clearance =
        std::max(0.0, cfg.obstacles.min_obstacle_dist - c.min_clearance);
    result.violations.clearance_at_poses = std::max(
        0.0, cfg.obstacles.min_obstacle_dist - c.min_clearance_at_poses);
    // A feasibility region that could not be sampled whole (segments over
    // 5 km) is not known to be free.
    result.feasible = !c.collides && c.region_complete;
    if (!result.feasible && result.status != PlanStatus::kFailed) {
      result.status = PlanStatus::kInfeasible;
      result.message =
          !c.region_complete
              ? "the first poses of the band are too far apart to check "
                "(segments over 5 km)"
              : (c.first_poses_collide
                     ? "the first poses of the band collide (feasibility "
                       "check)"
                     : "the band collides with an obstacle");
    }
  }
  result.stats.solve_time_ms = 1e3 * elapsed();
  if (result.status == PlanStatus::kFailed) Reset();  // start afresh next time
  MakeCommandSafe(&result);
  return result;
}

}  // namespace tebvs
