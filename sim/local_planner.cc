#include "sim/local_planner.h"

#include <utility>

#include "admm/admm.h"
#include "collision/scene.h"
#include "homotopy/class_planner.h"
#include "sim/dwa.h"
#include "teb/planner.h"
#include "teb/recovery.h"

namespace tebvs {
namespace {

// Classic TEB or TEB-VS through teb/planner.h, one band or with
// homotopy.enable_homotopy_class_planning one per homotopy class
// (homotopy/class_planner.h). The bands (and TEB-VS's multipliers) persist
// between cycles; a failed or infeasible plan stops the robot and resets
// them, as teb_local_planner does. The cycle's problem comes from the
// PlanSupervisor (teb/recovery.h): local goal clear of obstacles, via-points,
// shrinking horizon, fresh band, back-off, oscillation recovery.
class TebLocalPlanner final : public LocalPlanner {
 public:
  TebLocalPlanner(const Problem& world, Method method)
      : problem_(world),
        world_obstacles_(world.obstacles),
        prefer_rotdir_(world.config.optimization.prefer_rotdir) {
    problem_.method = method;
  }
  const char* name() const override { return MethodName(problem_.method); }
  void Reset() override {
    planner_.Reset();
    supervisor_.Reset();
  }
  const Problem* last_problem() const override { return &problem_; }
  const std::vector<CandidateBand>& last_candidates() const override {
    return candidates_;
  }

  StatusOr<PlannerOutput> Compute(const PlannerInput& in) override {
    candidates_.clear();
    problem_.start = in.state;
    problem_.goal = in.goal;
    problem_.initial_path = in.path.size() >= 2 ? in.path : std::vector<Vec2>{};
    if (in.obstacles) {  // perceived: they replace the world's
      problem_.obstacles = *in.obstacles;
      problem_.map.reset();
    }
    // Moving obstacles where they are now; the band predicts them from here.
    for (size_t i = 0; !in.obstacles && i < world_obstacles_.size(); ++i) {
      const Obstacle& o = world_obstacles_[i];
      if (!o.dynamic) continue;
      Obstacle& moved = problem_.obstacles[i];
      const Vec2 d{o.velocity.x * in.time, o.velocity.y * in.time};
      moved.position = {o.position.x + d.x, o.position.y + d.y};
      moved.start = {o.start.x + d.x, o.start.y + d.y};
      moved.end = {o.end.x + d.x, o.end.y + d.y};
      for (size_t k = 0; k < o.vertices.size(); ++k)
        moved.vertices[k] = {o.vertices[k].x + d.x, o.vertices[k].y + d.y};
    }
    StatusOr<std::shared_ptr<const CollisionScene>> scene =
        planner_.SceneFor(problem_);
    if (!scene.ok()) return scene.status();
    PlanWindow window;
    window.state = in.state;
    window.goal = in.goal;
    window.final_goal = in.final_goal;
    window.path = in.path;
    window.time = in.time;
    const PlanSupervisor::Prepared prepared =
        supervisor_.Prepare(window, scene->get(), &problem_);
    PlannerOutput out;
    out.recovery = prepared.actions;
    if (prepared.command) {  // backing off: no plan
      out.command = *prepared.command;
      out.status = PlanStatus::kInfeasible;
      out.message = "backing off (recovery)";
      if (prepared.fresh_band) planner_.Reset();
      supervisor_.Record(true, out.command, in.time, problem_.config);
      return out;
    }
    if (prepared.fresh_band) planner_.Reset();
    // The oscillation recovery's preferred turning direction through
    // teb_local_planner's weight_prefer_rotdir term; otherwise the world's.
    problem_.config.optimization.prefer_rotdir =
        prepared.preferred_rotation > 0   ? RotDir::kLeft
        : prepared.preferred_rotation < 0 ? RotDir::kRight
                                          : prefer_rotdir_;
    StatusOr<Result> r = planner_.Plan(problem_, in.time);
    if (!r.ok()) return r.status();
    out.status = r->status;
    out.iterations = r->stats.ceres_iterations;
    out.clearance_excess_at_poses = r->violations.clearance_at_poses;
    candidates_ = std::move(r->candidates);
    out.plan = std::move(r->trajectory);
    if (r->status == PlanStatus::kFailed || !r->feasible) {
      out.ok = false;
      out.message = r->message.empty() ? PlanStatusName(r->status) : r->message;
      planner_.Reset();
      supervisor_.Record(false, out.command, in.time, problem_.config);
      return out;
    }
    out.command = r->command;
    supervisor_.Record(true, out.command, in.time, problem_.config);
    return out;
  }

 private:
  ClassPlanner planner_;
  PlanSupervisor supervisor_;
  Problem problem_;  // the world with this cycle's start and goal
  std::vector<Obstacle> world_obstacles_;
  RotDir prefer_rotdir_;  // the world's, when no recovery prefers a side
  std::vector<CandidateBand> candidates_;  // of the last plan
};

}  // namespace

StatusOr<std::unique_ptr<LocalPlanner>> MakeLocalPlanner(
    const std::string& name, const Problem& world) {
  // Each cycle plans to a local goal along the global path; the problem's
  // via-points would belong to no cycle in particular. Refused, not dropped.
  if (!world.via_points.empty())
    return InvalidArgumentError(
        "/problem/via_points: not used in closed loop (each cycle plans to a "
        "local goal along global_path): put the points on global_path");
  if (const std::optional<Method> method = MethodFromName(name)) {
    return std::unique_ptr<LocalPlanner>(
        std::make_unique<TebLocalPlanner>(world, *method));
  }
  if (name == "dwa") {
    StatusOr<std::shared_ptr<const CollisionScene>> scene =
        CollisionScene::BuildIfAny(world);
    if (!scene.ok()) return scene.status();
    return std::unique_ptr<LocalPlanner>(
        std::make_unique<DwaPlanner>(world.config, std::move(scene).value()));
  }
  return InvalidArgumentError("unknown planner '" + name +
                              "' (expected dwa, teb or teb_vs)");
}

}  // namespace tebvs
