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
#include <cstdint>
#include <limits>
#include <optional>

#include "collision/association.h"
#include "collision/scene.h"
#include "core/file_io.h"
#include "core/trajectory.h"
#include "core/validate.h"
#include "teb/command.h"
#include "teb/detour.h"
#include "teb/recovery.h"
#include "teb/round_solver.h"
#include "teb/round_solvers.h"
#include "teb/teb_problem.h"
#include "teb/violations.h"

namespace tebvs {

struct Planner::Impl {
  // Fixed by the constructor, or (none) each problem's config.solver.
  std::optional<SolverSettings> fixed_settings;
  std::shared_ptr<RoundSolver> split_solver;  // TEB-VS (admm/), may be null
  BandedLmRoundSolver banded;
  Band band;
  // The scene and what it was built from.
  std::shared_ptr<const CollisionScene> scene;
  std::vector<Obstacle> scene_obstacles;
  std::optional<MapSpec> scene_map;
  uint64_t scene_version = 0;
  bool scene_dynamic = true;
  bool scene_unknown_occupied = false;

  Status UpdateScene(const Problem& p);
  // Keeps `built` as the scene of `p`'s data.
  void KeepScene(const Problem& p, std::shared_ptr<const CollisionScene> built);
  // One plan from the current band (warm) or a fresh one, `t0` its start.
  Result Run(const Problem& p, bool warm,
             std::chrono::steady_clock::time_point t0);
};

Planner::Planner() : impl_(std::make_unique<Impl>()) {}
Planner::Planner(std::shared_ptr<RoundSolver> split_solver) : Planner() {
  impl_->split_solver = std::move(split_solver);
}
Planner::Planner(SolverSettings settings,
                 std::shared_ptr<RoundSolver> split_solver)
    : Planner(settings) {
  impl_->split_solver = std::move(split_solver);
}
Planner::Planner(SolverSettings settings) : Planner() {
  impl_->fixed_settings = settings;
}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

void Planner::Reset() { impl_->band = Band(); }
const Band& Planner::band() const { return impl_->band; }
std::shared_ptr<const CollisionScene> Planner::scene() const {
  return impl_->scene;
}

StatusOr<std::shared_ptr<const CollisionScene>> Planner::SceneFor(
    const Problem& problem) {
  if (Status s = impl_->UpdateScene(problem); !s.ok()) return s;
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

Status Planner::Impl::UpdateScene(const Problem& p) {
  const ObstacleOptions& oo = p.config.obstacles;
  const bool same_options = scene_dynamic == oo.include_dynamic_obstacles &&
                            scene_unknown_occupied == oo.unknown_is_occupied;
  // A version the caller stamped says "unchanged" without comparing every
  // obstacle and map cell; without one (0) the data are compared.
  const bool same_data = p.scene_version != 0
                             ? p.scene_version == scene_version
                             : scene_version == 0 &&
                                   scene_obstacles == p.obstacles &&
                                   scene_map == p.map;
  if (scene && same_options && same_data) return Status::Ok();
  scene.reset();
  if (p.obstacles.empty() && !p.map) return Status::Ok();
  StatusOr<std::shared_ptr<const CollisionScene>> built =
      CollisionScene::Build(p);
  if (!built.ok()) return built.status();
  KeepScene(p, std::move(built).value());
  return Status::Ok();
}

void Planner::Impl::KeepScene(const Problem& p,
                              std::shared_ptr<const CollisionScene> built) {
  const ObstacleOptions& oo = p.config.obstacles;
  scene = std::move(built);
  // With a version, the data need not be kept for comparison.
  scene_obstacles =
      p.scene_version != 0 ? std::vector<Obstacle>() : p.obstacles;
  scene_map = p.scene_version != 0 ? std::nullopt : p.map;
  scene_version = p.scene_version;
  scene_dynamic = oo.include_dynamic_obstacles;
  scene_unknown_occupied = oo.unknown_is_occupied;
}

void Planner::ShareScene(const Problem& problem,
                         std::shared_ptr<const CollisionScene> scene) {
  impl_->KeepScene(problem, std::move(scene));
}

namespace {

using Clock = std::chrono::steady_clock;

// ceres::Solve's options for classic rounds under `settings`.
ceres::Solver::Options CeresOptions(const SolverSettings& settings) {
  ceres::Solver::Options options;
  options.linear_solver_type = settings.dense_linear_solver
                                   ? ceres::DENSE_QR
                                   : ceres::SPARSE_NORMAL_CHOLESKY;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.num_threads = 1;
  options.initial_trust_region_radius = settings.initial_trust_region_radius;
  options.min_lm_diagonal = settings.min_lm_diagonal;
  return options;
}

// What a plan needs before its rounds: a valid problem, a solver for its
// method, and data only (a map named by its file is loaded beforehand).
Status CheckRequest(const Problem& p, const RoundSolver* split_solver) {
  if (Status s = ValidateProblem(p); !s.ok()) return s;
  if (p.method == Method::kTebVs && split_solver == nullptr) {
    return InvalidArgumentError(
        "/method: \"teb_vs\" needs a planner from tebvs::MakePlanner() "
        "(admm/)");
  }
  if (p.map && !p.map->yaml_path.empty()) {
    return InvalidArgumentError(
        "/map/yaml: the map file \"" + ClipForMessage(p.map->yaml_path) +
        "\" is not loaded: read it with LoadMapFiles() "
        "(collision/occupancy_map.h) before Plan(); a plan reads no files");
  }
  return Status::Ok();
}

// Whether the previous band can be warm-started: the goal moved less than
// force_reinit_new_goal_dist and turned less than
// force_reinit_new_goal_angular.
bool CanWarmStart(const Band& band, const Problem& p) {
  if (band.num_poses() < 2) return false;
  const TrajectoryOptions& tr = p.config.trajectory;
  const Pose2& old_goal = band.poses().back();
  return std::hypot(p.goal.pose.x() - old_goal.x(),
                    p.goal.pose.y() - old_goal.y()) <
             tr.force_reinit_new_goal_dist &&
         std::abs(NormalizeAngle(p.goal.pose.theta() - old_goal.theta())) <
             tr.force_reinit_new_goal_angular;
}

// A cold band: start ... goal through the initial path's inner points or the
// via-points; each leg a static obstacle blocks goes round it
// (trajectory.detour_search, teb/detour.h).
void InitializeBand(const Problem& p, const CollisionScene* scene,
                    const Footprint& footprint, Band* band) {
  std::vector<Vec2> path;
  if (p.initial_path.size() >= 2) {
    path = {p.start.pose.position()};
    path.insert(path.end(), p.initial_path.begin() + 1,
                p.initial_path.end() - 1);
    path.push_back(p.goal.pose.position());
  } else {
    path = ViaPointPath(p);  // start, the via-points (if any), goal
  }
  const TrajectoryOptions& tr = p.config.trajectory;
  if (scene != nullptr && tr.detour_search) {
    DetourOptions d;
    d.resolution = tr.detour_resolution;
    d.margin = tr.detour_margin;
    d.blocked = InscribedRadius(footprint);
    d.wanted = footprint.bounding_radius + p.config.obstacles.min_obstacle_dist;
    path = RouteAround(*scene, path, d);
  }
  band->InitAlongPath(p.start.pose, path, p.goal.pose,
                      BandInitOptions::From(p.config));
}

// The rounds of one plan: no_outer_iterations of {resize if needed, rebuild
// the problem only if the band, the via-point attachment or the association
// changed, solve with the round solver}, obstacle weights multiplied by
// weight_adapt_factor after each, inside the time budget.
class RoundLoop {
 public:
  struct Outcome {
    RoundTermination last = RoundTermination::kIterationLimit;
    bool failed = false;
    bool time_up = false;
  };

  RoundLoop(const Problem& p, bool warm, const SolverSettings& settings,
            RoundSolver* classic, RoundSolver* split,
            const CollisionScene* scene, const Footprint& footprint, Band* band,
            Clock::time_point t0, Result* result);
  Outcome Run();

 private:
  double Elapsed() const {
    return std::chrono::duration<double>(Clock::now() - t0_).count();
  }
  void Prepare(int round);
  RoundSummary Solve(int round);
  void AfterRound(int round);

  const Problem& p_;
  const SolverSettings& settings_;
  RoundSolver* const classic_;
  RoundSolver* const split_solver_;
  const bool split_;
  const CollisionScene* const scene_;
  const Footprint& footprint_;
  Band* const band_;
  const Clock::time_point t0_;
  Result* const result_;
  const double budget_;
  DtLowerBound dt_mode_;
  std::vector<std::vector<int>> association_;
  ObstacleTerms obstacle_terms_;
  bool moving_obstacles_ = false;
  // Declared before teb_, which gives them back when it goes.
  TebProblemBuffers teb_buffers_;
  std::unique_ptr<TebProblem> teb_;
  bool rebuilt_ = false;
  std::vector<int> via_;
  double weight_multiplier_ = 1.0;
  // admm.classic_start: a cold TEB-VS plan solves its first round with
  // penalties only and splits from that band. ADMM from the initial band let
  // examples/obstacles.json cross a segment obstacle, stalled car_like_turn
  // inside its turning radius and threw a pose into the field of BARN world
  // 195 (docs/design.md). With moving obstacles the classic phase lasts until
  // the band's time stamps settle (AfterRound), so that the split rounds start
  // from a band that already waits for or passes a crossing obstacle.
  bool classic_phase_ = false;
  bool split_round_ = false;
  int rounds_;
  // Moving obstacles are predicted at the time stamps of the band at the start
  // of a round; when the last round of a cold plan has moved the stamps by more
  // than dt_hysteresis (a band that learned to wait for a crossing obstacle),
  // the prediction is stale and up to dynamic_obstacle_extra_rounds more
  // rounds run with it refreshed. A warm plan leaves that to the next cycle:
  // in closed loop the extra rounds every cycle made TEB swerve in front of a
  // crossing obstacle (docs/design.md, "Moving obstacles").
  int extra_rounds_left_ = 0;
};

RoundLoop::RoundLoop(const Problem& p, bool warm,
                     const SolverSettings& settings, RoundSolver* classic,
                     RoundSolver* split, const CollisionScene* scene,
                     const Footprint& footprint, Band* band,
                     Clock::time_point t0, Result* result)
    : p_(p),
      settings_(settings),
      classic_(classic),
      split_solver_(split),
      split_(p.method == Method::kTebVs),
      scene_(scene),
      footprint_(footprint),
      band_(band),
      t0_(t0),
      result_(result),
      budget_(p.config.optimization.max_solve_time),
      rounds_(p.config.optimization.no_outer_iterations) {
  obstacle_terms_.scene = scene;
  obstacle_terms_.footprint = &footprint;
  obstacle_terms_.association = &association_;
  for (int k = 0; scene != nullptr && k < scene->size(); ++k) {
    moving_obstacles_ = moving_obstacles_ || scene->obstacle(k).dynamic;
  }
  if (split_) split_solver_->BeginPlan(p, warm);
  // TEB-VS always runs on the banded solver and the dt manifold (its x-step
  // re-solves the same residual blocks).
  dt_mode_ = settings.dt_bound_with_manifold || split_
                 ? DtLowerBound::kManifold
                 : DtLowerBound::kParameterBound;
  extra_rounds_left_ = moving_obstacles_ && !warm
                           ? p.config.obstacles.dynamic_obstacle_extra_rounds
                           : 0;
  classic_phase_ = split_ && !warm && p.config.admm.classic_start;
}

RoundLoop::Outcome RoundLoop::Run() {
  Outcome out;
  for (int round = 0; round < rounds_; ++round) {
    // The first round always runs, with at least one solver iteration: under a
    // budget below the cost of one iteration the robot still gets an optimized
    // command (docs/design.md, "Time budget").
    if (round > 0 && budget_ > 0 && Elapsed() >= budget_) {
      out.time_up = true;
      break;
    }
    Prepare(round);
    const RoundSummary summary = Solve(round);
    result_->stats.ceres_iterations += summary.trials;
    result_->stats.successful_steps += summary.successful_steps;
    if (!summary.message.empty()) result_->message = summary.message;
    out.last = summary.termination;
    ++result_->stats.outer_iterations;
    if (out.last == RoundTermination::kFailed || !BandFinite(*band_)) {
      out.failed = true;
      break;
    }
    if (out.last == RoundTermination::kTimeLimit ||
        (budget_ > 0 && Elapsed() >= budget_)) {
      out.time_up = true;
      break;
    }
    AfterRound(round);
  }
  if (teb_ && !out.failed) result_->stats.cost = teb_->BandCostPerTerm();
  return out;
}

// Resize, attach the via-points, associate the obstacles, and rebuild the
// problem when any of them changed it. A TEB-VS problem is bound to the split
// solver's state from the classic phase on: its split components evaluate
// their penalty form until the first split round, so the switch rebuilds
// nothing.
void RoundLoop::Prepare(int round) {
  const TrajectoryOptions& tr = p_.config.trajectory;
  if (tr.teb_autosize && band_->NeedsResize(tr.dt_ref, tr.dt_hysteresis,
                                            tr.min_samples, tr.max_samples)) {
    teb_.reset();  // it points into the band's storage
    band_->AutoResize(tr.dt_ref, tr.dt_hysteresis, tr.min_samples,
                      tr.max_samples);
  }
  std::vector<int> via =
      AttachViaPoints(*band_, p_.via_points, tr.via_points_ordered);
  if (via != via_) {
    via_ = std::move(via);
    teb_.reset();
  }
  if (scene_ != nullptr) {
    // Re-associate each round; moving obstacles move with the band's time
    // stamps.
    std::vector<std::vector<int>> assoc =
        AssociateObstacles(*scene_, footprint_, *band_, p_.config.obstacles);
    if (assoc != association_) {
      association_ = std::move(assoc);
      obstacle_terms_.stamps = band_->TimeStamps();
      teb_.reset();
    } else if (moving_obstacles_) {
      // The same blocks, moving obstacles predicted at the new stamps.
      obstacle_terms_.stamps = band_->TimeStamps();
      if (teb_) teb_->Repredict(obstacle_terms_.stamps);
    }
  }
  split_round_ = split_ && !classic_phase_;
  rebuilt_ = false;
  if (!teb_) {
    teb_ = std::make_unique<TebProblem>(
        band_, p_, via_, dt_mode_, scene_ ? &obstacle_terms_ : nullptr,
        split_ ? split_solver_->split_state() : nullptr, &teb_buffers_);
    ++result_->stats.problem_builds;
    rebuilt_ = true;
  }
  *teb_->obstacle_weight_scale() = weight_multiplier_;
  (void)round;
}

RoundSummary RoundLoop::Solve(int round) {
  Round r;
  r.problem = teb_.get();
  r.band = band_;
  r.index = round;
  r.rebuilt = rebuilt_;
  r.last = round + 1 == rounds_;
  r.lm.max_iterations = p_.config.optimization.no_inner_iterations;
  r.lm.initial_trust_region_radius = settings_.initial_trust_region_radius;
  r.lm.min_lm_diagonal = settings_.min_lm_diagonal;
  r.time_left = budget_ > 0 ? std::max(budget_ - Elapsed(), 1e-6) : 0.0;
  return (split_round_ ? split_solver_ : classic_)->SolveRound(r, result_);
}

// The switch from the classic phase to split rounds, and the extra rounds
// that refresh a stale prediction of moving obstacles.
void RoundLoop::AfterRound(int round) {
  const bool stamps_drifted =
      moving_obstacles_ &&
      StampDrift(band_->TimeStamps(), obstacle_terms_.stamps, association_,
                 *scene_) > p_.config.trajectory.dt_hysteresis;
  if (classic_phase_ && !(stamps_drifted && extra_rounds_left_ > 0)) {
    // The split rounds start from this band (at least one of them), on the
    // same problem.
    classic_phase_ = false;
    if (round + 1 == rounds_) ++rounds_;
  } else if (round + 1 == rounds_ && stamps_drifted && extra_rounds_left_ > 0 &&
             !split_round_) {
    // Not after a split round: its last round has spent the ADMM iterations,
    // so a further round would only resize the band and leave it unoptimized.
    ++rounds_;
    --extra_rounds_left_;
  }
  weight_multiplier_ *= p_.config.optimization.weight_adapt_factor;
}

// The plan's status from how its rounds ended.
void SetStatus(const RoundLoop::Outcome& out, const Band& band,
               Result* result) {
  if (out.failed || !BandFinite(band)) {
    result->status = PlanStatus::kFailed;
    if (result->message.empty()) result->message = "the band became non-finite";
  } else if (out.time_up) {
    result->status = PlanStatus::kTimeLimit;
    result->message = "max_solve_time reached";
  } else if (out.last == RoundTermination::kConverged) {
    result->status = PlanStatus::kConverged;
  } else {
    result->status = PlanStatus::kIterationLimit;
  }
}

// A goal beyond max_samples poses at dt_ref: the intervals are longer than
// the terms were tuned for, and the soft limits give way (a goal 1e5 m away:
// 16 m/s over max_vel_x).
void WarnIfBandTooCoarse(const Band& band, const TrajectoryOptions& tr,
                         Result* result) {
  if (band.num_poses() < tr.max_samples || band.num_intervals() == 0) return;
  const double mean_dt = band.Duration() / band.num_intervals();
  if (mean_dt <= 2.0 * (tr.dt_ref + tr.dt_hysteresis)) return;
  result->warnings.push_back(
      "the band has max_samples (" + std::to_string(tr.max_samples) +
      ") poses and its intervals average " + FormatNumber(mean_dt) +
      " s against dt_ref " + FormatNumber(tr.dt_ref) +
      " s: the goal is too far for this resolution, limits may be far "
      "exceeded (plan to a nearer local goal or raise max_samples)");
}

// Exact clearance over all poses and samples between them, and
// teb_local_planner's feasibility check over the first
// feasibility_check_no_poses poses, within `check_time` (0: unlimited).
// teb_local_planner's feasibility_check_lookahead_distance bounds that region
// further: it ends before the first pose farther from the start than that.
int FeasibilityCheckPoses(const Band& band, const TrajectoryOptions& tr) {
  int poses = tr.feasibility_check_no_poses;
  if (tr.feasibility_check_lookahead_distance <= 0) return poses;
  for (int i = 1; i < band.num_poses() && i < poses; ++i) {
    if (std::hypot(band.pose(i).x() - band.pose(0).x(),
                   band.pose(i).y() - band.pose(0).y()) >
        tr.feasibility_check_lookahead_distance)
      return i;
  }
  return poses;
}

void CheckClearance(const CollisionScene& scene, const Footprint& footprint,
                    const Band& band, const PlannerConfig& cfg,
                    double check_time, Result* result) {
  const BandClearance c = CheckBand(scene, footprint, band,
                                    FeasibilityCheckPoses(band, cfg.trajectory),
                                    0.05, 0.1, check_time);
  if (!c.complete)
    result->warnings.push_back(
        "the clearance beyond the first feasibility_check_no_poses poses "
        "was checked only in part (max_solve_time reached, or segments "
        "longer than 50 m sampled coarsely)");
  if (std::isfinite(c.min_clearance)) result->min_clearance = c.min_clearance;
  const double min_dist = cfg.obstacles.min_obstacle_dist;
  result->violations.clearance = std::max(0.0, min_dist - c.min_clearance);
  result->violations.clearance_at_poses =
      std::max(0.0, min_dist - c.min_clearance_at_poses);
  // A feasibility region that could not be sampled whole (segments over 5 km)
  // is not known to be free.
  result->feasible = !c.collides && c.region_complete;
  if (result->feasible || result->status == PlanStatus::kFailed) return;
  result->status = PlanStatus::kInfeasible;
  result->message =
      !c.region_complete
          ? "the first poses of the band are too far apart to check "
            "(segments over 5 km)"
          : (c.first_poses_collide
                 ? "the first poses of the band collide (feasibility check)"
                 : "the band collides with an obstacle");
}

}  // namespace

// The pipeline: check, scene, band, rounds, result.
StatusOr<Result> Planner::Plan(const Problem& p) {
  const Clock::time_point t0 = Clock::now();
  Impl& im = *impl_;
  if (Status s = CheckRequest(p, im.split_solver.get()); !s.ok()) return s;
  const bool warm = CanWarmStart(im.band, p);
  if (Status s = im.UpdateScene(p); !s.ok()) return s;
  Result result = im.Run(p, warm, t0);
  // A warm TEB-VS plan keeps rho fixed and carries the prices (closed loop):
  // an obstacle that appeared next to the band (a new scan, a cell) starts
  // with no price, and the band can stay inside min_obstacle_dist. Planned
  // again as a cold plan (a fresh band, the classic start, the rho ramp)
  // within what is left of max_solve_time, and the cold plan taken when it is
  // feasible or keeps farther off (docs/design.md, "Warm escalation"; off by
  // default: measured worse in closed loop).
  const double limit = p.config.admm.warm_fallback_clearance;
  const double budget = p.config.optimization.max_solve_time;
  const double spent = std::chrono::duration<double>(Clock::now() - t0).count();
  if (warm && p.method == Method::kTebVs && limit > 0 && im.scene &&
      result.violations.clearance_at_poses > limit &&
      (budget <= 0 || spent < 0.5 * budget)) {
    // Not for the part no band can mend: the start pose's own excess.
    const double start_excess = std::max(
        0.0, p.config.obstacles.min_obstacle_dist -
                 im.scene
                     ->Clearance(Footprint::From(p.config.robot.footprint),
                                 p.start.pose, 0.0)
                     .distance);
    if (result.violations.clearance_at_poses > start_excess + limit) {
      Result cold = im.Run(p, /*warm=*/false, t0);
      const std::string why =
          "the warm plan ended " +
          FormatNumber(result.violations.clearance_at_poses) +
          " m inside min_obstacle_dist: planned again from a fresh band";
      cold.stats.warm_fallback = true;
      cold.warnings.push_back(why);
      result.warnings.push_back(why + " (kept the warm plan)");
      // Both plans' time (Run measures from t0).
      result.stats.solve_time_ms = cold.stats.solve_time_ms;
      // The band is the fresh one's either way; its result is returned when
      // it is feasible where the warm one was not, or keeps farther off.
      if (cold.status == PlanStatus::kFailed) {
        result.stats.warm_fallback = true;
        Reset();  // the fresh band failed: the next plan starts afresh
      } else if ((cold.feasible && !result.feasible) ||
                 (cold.feasible == result.feasible &&
                  cold.violations.clearance_at_poses <
                      result.violations.clearance_at_poses)) {
        result = std::move(cold);
      } else {
        result.stats.warm_fallback = true;
      }
    }
  }
  if (result.status == PlanStatus::kFailed) Reset();  // start afresh next time
  MakeCommandSafe(&result);
  return result;
}

Result Planner::Impl::Run(const Problem& p, bool warm, Clock::time_point t0) {
  auto elapsed = [&] {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  Impl& im = *this;
  const PlannerConfig& cfg = p.config;
  const std::shared_ptr<const CollisionScene> scene = im.scene;
  const Footprint footprint = Footprint::From(cfg.robot.footprint);
  if (warm) {
    im.band.UpdateStart(p.start.pose, cfg.trajectory.min_samples,
                        cfg.robot.max_vel_x / cfg.robot.max_vel_theta);
    im.band.SetGoal(p.goal.pose);
  } else {
    InitializeBand(p, scene.get(), footprint, &im.band);
  }

  Result result;
  result.method = p.method;
  // Classic rounds (and TEB-VS's classic phase) on the banded solver unless
  // the settings ask for ceres::Solve; TEB-VS always runs on the banded one.
  const SolverSettings& settings =
      im.fixed_settings ? *im.fixed_settings : cfg.solver;
  const bool use_banded =
      p.method == Method::kTebVs ||
      (settings.banded_solver && settings.dt_bound_with_manifold);
  std::optional<CeresRoundSolver> ceres_solver;
  if (!use_banded) ceres_solver.emplace(CeresOptions(settings));
  RoundSolver* classic =
      use_banded ? static_cast<RoundSolver*>(&im.banded) : &*ceres_solver;
  RoundLoop loop(p, warm, settings, classic, im.split_solver.get(), scene.get(),
                 footprint, &im.band, t0, &result);
  const RoundLoop::Outcome outcome = loop.Run();
  SetStatus(outcome, im.band, &result);

  const Band& band = im.band;
  result.trajectory = MakeTrajectory(band, p);
  result.duration = band.Duration();
  result.violations = ComputeViolations(band, p);
  result.command = ExtractCommand(band, cfg);
  result.stats.poses = band.num_poses();
  WarnIfBandTooCoarse(band, cfg.trajectory, &result);
  if (scene && !scene->empty()) {
    // Inside max_solve_time: what is left of it, at least a tenth of it.
    const double budget = cfg.optimization.max_solve_time;
    const double check_time =
        budget > 0 ? std::max(0.1 * budget, budget - elapsed()) : 0.0;
    CheckClearance(*scene, footprint, band, cfg, check_time, &result);
  }
  if (PlanDiverged(result, cfg.recovery) &&
      result.status != PlanStatus::kFailed) {
    // teb_local_planner's hasDiverged: not a plan to follow.
    double cost = 0.0;
    for (const auto& [family, c] : result.stats.cost) cost += c;
    result.feasible = false;
    result.status = PlanStatus::kInfeasible;
    result.message =
        "the plan diverged: chi-squared " + FormatNumber(2.0 * cost) +
        " > divergence_detection_max_chi_squared " +
        FormatNumber(cfg.recovery.divergence_detection_max_chi_squared);
  }
  result.stats.solve_time_ms = 1e3 * elapsed();
  return result;
}

}  // namespace tebvs
