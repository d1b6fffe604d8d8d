// The planner interface: one object per robot, Plan() once per control cycle.
// The first call initializes a band; later calls warm-start from the previous
// band (passed poses dropped, start moved) unless the goal moved farther than
// force_reinit_new_goal_dist or turned more than force_reinit_new_goal_angular.
// A Planner holds no global state: two planners in two threads share nothing.
#ifndef TEBVS_TEB_PLANNER_H_
#define TEBVS_TEB_PLANNER_H_

#include <memory>

#include "tebvs/core/band.h"
#include "tebvs/core/problem.h"
#include "tebvs/core/result.h"
#include "tebvs/core/status.h"

namespace tebvs {

class CollisionScene;
class RoundSolver;

class Planner {
 public:
  // Solves with each problem's config.solver (the "solver" section of a
  // problem file, --banded_solver=... flags).
  Planner();
  // Solves with `settings` whatever the problem's config.solver says.
  explicit Planner(SolverSettings settings);
  // With a solver for method teb_vs (admm/: tebvs::MakePlanner() installs the
  // ADMM coordinator). A planner without one rejects teb_vs.
  explicit Planner(std::shared_ptr<RoundSolver> split_solver);
  Planner(SolverSettings settings, std::shared_ptr<RoundSolver> split_solver);
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  // Plans for `problem` (method teb). Returns an error Status for invalid
  // input; otherwise a Result whose status says how good it is.
  StatusOr<Result> Plan(const Problem& problem);

  // Forgets the previous band: the next Plan() initializes afresh.
  void Reset();
  // The band of the last Plan() (empty before the first).
  const Band& band() const;
  // The collision scene of the last Plan() (null without obstacles). It is
  // kept, not rebuilt, while the problem's obstacles, map,
  // include_dynamic_obstacles and unknown_is_occupied stay the same: a map is
  // read once, not every control cycle.
  std::shared_ptr<const CollisionScene> scene() const;
  // The collision scene of `problem`'s obstacles and map as the next Plan()
  // of it will use it (built now and kept, under the rule of scene()), for a
  // caller that checks its goal before planning (PlanSupervisor,
  // teb/recovery.h). Null without obstacles; an error for an invalid map.
  StatusOr<std::shared_ptr<const CollisionScene>> SceneFor(
      const Problem& problem);
  // Takes `scene`, built by CollisionScene::BuildIfAny(`problem`) (null
  // without obstacles), as the scene of `problem`'s obstacles and map: Plan()
  // of a problem with the same data uses it as if it had built it (the class
  // planner's bands share one scene instead of building one each).
  void ShareScene(const Problem& problem,
                  std::shared_ptr<const CollisionScene> scene);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tebvs

#endif  // TEBVS_TEB_PLANNER_H_
