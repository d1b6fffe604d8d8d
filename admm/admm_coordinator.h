// The ADMM coordinator class (internal: it includes Ceres through
// teb/round_solver.h). The algorithm is described in admm/admm.h.
#ifndef TEBVS_ADMM_ADMM_COORDINATOR_H_
#define TEBVS_ADMM_ADMM_COORDINATOR_H_

#include <array>
#include <vector>

#include "admm/admm.h"
#include "teb/round_solver.h"

namespace tebvs {

class AdmmCoordinator : public RoundSolver {
 public:
  std::array<bool, kNumFamilies> SplitFamiliesFor(
      const Problem& problem) const override;
  void BeginPlan(const Problem& problem, bool warm) override;
  RoundSummary SolveRound(const Round& round, Result* result) override;

 private:
  struct Saved {
    const char* term;
    int component;
    int obstacle;
    Pose2 anchor;
    double slack, multiplier;
  };
  void Attach(TebProblem* problem, const Band& band);
  void Save(const TebProblem& problem, const Band& band);

  AdmmOptions options_;
  double heading_scale_ = 1.0;  // m/rad when matching anchor poses
  double rho0_ = AdmmOptions().rho, rho_ = AdmmOptions().rho,
         gamma_ = AdmmOptions().gamma;
  double radius_ = 0.0;  // trust region carried from x-step to x-step; 0: none
  int iterations_ = 0;   // this plan
  // A warm plan of a static scene without warm_rho_growth: rho fixed,
  // multipliers carried unscaled (AdmmOptions::warm_rho_growth).
  bool fixed_rho_ = false;
  double last_primal_ = 0.0;  // previous iteration's primal residual
  std::vector<Saved> saved_;
};

}  // namespace tebvs

#endif  // TEBVS_ADMM_ADMM_COORDINATOR_H_
