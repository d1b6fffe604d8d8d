// The ADMM coordinator class (internal: it includes Ceres through
// teb/round_solver.h). The algorithm is described in admm/admm.h.
#ifndef TEBVS_ADMM_ADMM_COORDINATOR_H_
#define TEBVS_ADMM_ADMM_COORDINATOR_H_

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "admm/admm.h"
#include "admm/anchor_match.h"
#include "teb/round_solver.h"

namespace tebvs {

// The first-order residuals at the new iterate (Boyd et al. 2011, 3.3; OSQP's
// scaled tolerances): dual rho |J_g^T (v_k - v_{k-1})|, its scale
// max(|grad F|, |J_g^T eta|, |J_c^T zeta|), and the stationarity
// |grad F + J_g^T eta + J_c^T zeta| (all max norms over the unknowns).
struct DualResiduals {
  double dual = 0, dual_scale = 0, stationarity = 0;
};

DualResiduals MeasureDual(const std::vector<SplitComponent>& comps,
                          const SplitJacobian& jac,
                          const std::vector<double>& slack_change, double rho);

// Whether moving obstacle `o` comes towards `start`: its reference point (a
// circle's or point's position, a segment's midpoint, a polygon's vertex
// mean), moving on with its velocity, comes within `distance` plus its size
// (a circle's radius, the farthest endpoint or vertex from the reference
// point) of the start at some time within `horizon` seconds from now, while
// closing. The near-goal rules (forget_prices_near_goal,
// soft_kinematics_near_goal) do not act while one does, with
// kApproachDistance and kApproachHorizon: 1.5 m, 10 s (homotopy_closing's
// circle, 2 m off and closing at 0.35 m/s, passes 0.6 m from the robot 5.7 s
// later; one 40 m away at 2 cm/s is not engaged).
inline constexpr double kApproachDistance = 1.5;  // m
inline constexpr double kApproachHorizon = 10.0;  // s
bool ApproachesStart(const Obstacle& o, const Pose2& start, double distance,
                     double horizon);

// The best iterate of a round (least limit excess beyond the primal
// tolerance, then least objective) with its split state, returned when the
// time budget cuts the round short. A round that ran its iterations returns
// its last iterate: returning the best there (even only when its excess was
// lower) made the paper experiment's commands jerkier, |dv| 0.0081 m/s instead
// of 0.0064 (docs/design.md, "In closed loop").
class BestIterate {
 public:
  // Keeps the current iterate if it is the best so far.
  void Offer(double excess, double objective, int iteration, const Band& band,
             const std::vector<SplitComponent>& comps) {
    if (valid_ && !Better(excess, objective)) return;
    valid_ = true;
    excess_ = excess;
    objective_ = objective;
    iteration_ = iteration;
    poses_ = band.poses();
    dts_ = band.dts();
    state_.resize(2 * comps.size());
    for (size_t k = 0; k < comps.size(); ++k) {
      state_[2 * k] = *comps[k].slack;
      state_[2 * k + 1] = *comps[k].multiplier;
    }
  }
  // Puts the best iterate back into `band` and `comps` unless the last one
  // offered (`iteration`) is it. True if it did.
  bool Restore(int iteration, Band* band,
               const std::vector<SplitComponent>& comps) const {
    if (!valid_ || iteration_ == iteration) return false;
    std::copy(poses_.begin(), poses_.end(), band->poses().begin());
    std::copy(dts_.begin(), dts_.end(), band->dts().begin());
    for (size_t k = 0; k < comps.size(); ++k) {
      *comps[k].slack = state_[2 * k];
      *comps[k].multiplier = state_[2 * k + 1];
    }
    return true;
  }
  double tolerance = 0.0;  // excesses up to this count as none
  int iteration() const { return iteration_; }

 private:
  double Beyond(double excess) const {
    return std::max(0.0, excess - tolerance);
  }
  bool Better(double excess, double objective) const {
    const double a = Beyond(excess), b = Beyond(excess_);
    return a < b || (a == b && objective < objective_);
  }
  bool valid_ = false;
  double excess_ = 0, objective_ = 0;
  int iteration_ = -1;
  std::vector<Pose2> poses_;
  std::vector<double> dts_, state_;
};

class AdmmCoordinator : public RoundSolver {
 public:
  // Families whose constraints take the split form for `problem`.
  std::array<bool, kNumFamilies> SplitFamiliesFor(const Problem& problem) const;
  SplitState* split_state() override { return &state_; }
  void BeginPlan(const Problem& problem, bool warm) override;
  RoundSummary SolveRound(const Round& round, Result* result) override;

  // A saved place's entry in Attach's grid (admm.cc).
  struct PlaceEntry {
    int64_t cx, cy;  // the place's cell
    int place;       // into saved_places_
  };

 private:
  struct Saved {
    const char* term;
    int component;
    int obstacle;  // scene index, or kStaticObstacle (matched by `place`)
    int place;     // a static obstacle's reference point: saved_places_
    Pose2 anchor;
    double slack, multiplier;
  };
  void Attach(TebProblem* problem, const Band& band);
  // ADMM iteration `it` (0-based) of the round.
  bool Iterate(const Round& round, int it, double spent, Result* result,
               RoundSummary* out, BestIterate* best);
  // Iterate's x-step: false when the band could not be evaluated.
  bool XStep(const Round& round, double spent, Result* result,
             RoundSummary* out, int* lm_iterations);
  // Iterate's g(x) of the split components into g_, after the x-step;
  // returns the objective.
  double SplitAtX(const Round& round);
  void Save(TebProblem* problem, const Band& band);
  bool FromMovingObstacle(const CollisionScene* scene, int k) const;

  AdmmOptions options_;
  double heading_scale_ = 1.0;  // m/rad when matching anchor poses
  // The split state the plan's problems bind to: slacks, multipliers, rho
  // and gamma (rho grows within a plan; rho0_ is the plan's initial value).
  SplitState state_;
  int64_t attached_generation_ = -1;  // state_.generation() Attach last saw
  // The x-step's solver on the current problem (built once per problem, so
  // its buffers serve every x-step): for state_.generation() solver_for_.
  std::optional<BandedLevenbergMarquardt> solver_;
  int64_t solver_for_ = -1;
  double rho0_ = AdmmOptions().rho;
  double radius_ = 0.0;  // trust region carried from x-step to x-step; 0: none
  // The penalties of the linearization solver_ may keep from the last
  // iteration's dual test (Record), valid for the next x-step if unchanged.
  double kept_rho_ = 0.0, kept_gamma_ = 0.0;
  int iterations_ = 0;  // this plan
  // A warm plan of a static scene (or one whose moving obstacles stayed clear
  // and unpriced) without warm_rho_growth: rho fixed, multipliers carried
  // unscaled (AdmmOptions::warm_rho_growth).
  bool fixed_rho_ = false;
  // This plan escalated; the rho the last escalated plan of the band ended at
  // (0: none), where the next escalation starts (warm_escalation_rho_carry).
  bool escalated_ = false;
  double escalated_rho_ = 0.0;
  // Whether Save found a moving obstacle's component with a multiplier, or
  // one within near_margin_ (the inflation distances) of active: the next
  // warm plan then ramps rho (BeginPlan).
  bool moving_engaged_ = false;
  double near_margin_ = 0.0;
  std::vector<bool> source_moving_;  // per Problem::obstacles: it moves
  bool any_moving_ = false;          // one of them does
  double last_primal_ = 0.0;         // previous iteration's primal residual
  double last_excess_ = 0.0;     // previous iteration's largest limit excess
  double last_objective_ = 0.0;  // this round's previous objective (NaN: none)
  bool cold_ = true;             // this plan started from a fresh band
  double clearance_excess_ = 0.0;  // the last iteration's, max(g, 0) [m]
  std::vector<Saved> saved_;
  std::vector<Vec2> saved_places_;  // static obstacles' reference points
  // Scratch of Save and Attach, kept for their buffers: each scene
  // obstacle's place (Save); the saved components' index, the saved places
  // in key order, each scene obstacle's range in near_places_ (place distance,
  // place), the component each new one takes its state from (Attach).
  std::vector<int> place_of_;
  AnchorMatcher matcher_;
  std::vector<PlaceEntry> place_cells_;
  std::vector<std::pair<int, int>> near_range_;
  std::vector<std::pair<double, int>> near_places_;
  std::vector<const Saved*> matched_;
  std::vector<double> g_;  // scratch of Iterate: g(x) of the split components
  SplitJacobian jac_;
};

}  // namespace tebvs

#endif  // TEBVS_ADMM_ADMM_COORDINATOR_H_
