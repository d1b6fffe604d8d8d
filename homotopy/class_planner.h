// Planning in distinctive topologies, after teb_local_planner's
// HomotopyClassPlanner (Rösmann et al., "Integrated online trajectory
// planning and optimization in distinctive topologies", RAS 88, 2017): one
// band per homotopy class, each a full Planner (teb/planner.h: warm-started
// from its own previous band, TEB-VS multipliers included), explored from the
// obstacles or a roadmap (homotopy/exploration.h), optimized on a pool of
// threads, the best driven with hysteresis (homotopy/selection.h).
// With homotopy.enable_homotopy_class_planning false it is one Planner.
// A ClassPlanner holds no global state; it is used from one thread at a time
// (it starts its own threads inside Plan()).
#ifndef TEBVS_HOMOTOPY_CLASS_PLANNER_H_
#define TEBVS_HOMOTOPY_CLASS_PLANNER_H_

#include <functional>
#include <memory>

#include "tebvs/core/problem.h"
#include "tebvs/core/result.h"
#include "tebvs/core/status.h"
#include "tebvs/teb/planner.h"

namespace tebvs {

class ClassPlanner {
 public:
  // Bands solved by tebvs::MakePlanner() (classic TEB and TEB-VS).
  ClassPlanner();
  // Bands made by `make_planner` (called once per new band, from Plan()).
  explicit ClassPlanner(std::function<Planner()> make_planner);
  ~ClassPlanner();
  ClassPlanner(ClassPlanner&&) noexcept;
  ClassPlanner& operator=(ClassPlanner&&) noexcept;

  // Plans `problem`. `time` is the caller's clock [s]
  // (switching_blocking_period). Returns an error Status for invalid input;
  // otherwise the chosen band's Result, with Result::candidates listing every
  // band of this plan when classes are enabled. Under
  // optimization.max_solve_time the whole plan keeps to the budget: bands are
  // started in order (the last chosen first) while time is left, the first
  // always; never no result.
  StatusOr<Result> Plan(const Problem& problem, double time = 0.0);

  // Forgets every band and the selection state.
  void Reset();
  // The collision scene of `problem` (null without obstacles), kept for the
  // next Plan() while the obstacles and map stay the same (for a caller's
  // checks before planning, e.g. PlanSupervisor::Prepare).
  StatusOr<std::shared_ptr<const CollisionScene>> SceneFor(
      const Problem& problem);
  // Bands kept for the next plan.
  int num_bands() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tebvs

#endif  // TEBVS_HOMOTOPY_CLASS_PLANNER_H_
