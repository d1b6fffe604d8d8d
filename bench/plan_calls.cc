// What each call of one planner does on the same problem (a measuring
// instrument for issue 17: why a warm plan costs what it costs). Plans
// PROBLEM.json --calls=K times with one planner (the first call cold, the rest
// warm, as `tebvs bench --warm=K` times the K-th) and prints per call: time,
// rounds, problem builds, LM steps, ADMM iterations, whether the warm
// escalation ran, poses and the worst excesses.
//
//   build/bench/plan_calls PROBLEM.json [--calls=10] [--method=teb_vs]
//                          [--warm_escalation_clearance=X]
//                          [--warm_rho_decay=X]
//                          [--warm_escalation_rho_carry=X] [--history=1]
// --history=1 also prints each call's ADMM iterations (rho, primal residual).
// The last line: how many warm calls escalated, ADMM iterations per warm call.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "admm/admm.h"
#include "bench/bench_args.h"
#include "core/json_io.h"
#include "teb/planner.h"

using tebvs_bench::Arg;

int main(int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') {
    std::fprintf(stderr,
                 "usage: plan_calls PROBLEM.json [--calls=K] "
                 "[--method=teb|teb_vs] "
                 "[--warm_escalation_clearance=X] [--warm_rho_decay=X] "
                 "[--warm_escalation_rho_carry=X] [--history=1]\n");
    return 2;
  }
  tebvs::StatusOr<tebvs::Problem> p = tebvs::LoadProblemFile(argv[1]);
  if (!p.ok()) {
    std::fprintf(stderr, "plan_calls: %s\n", p.status().message().c_str());
    return 2;
  }
  const std::string method = Arg(argc, argv, "method", "teb_vs");
  p->method = method == "teb" ? tebvs::Method::kTeb : tebvs::Method::kTebVs;
  const std::string esc = Arg(argc, argv, "warm_escalation_clearance", "");
  if (!esc.empty())
    p->config.admm.warm_escalation_clearance = std::atof(esc.c_str());
  const std::string decay = Arg(argc, argv, "warm_rho_decay", "");
  if (!decay.empty()) p->config.admm.warm_rho_decay = std::atof(decay.c_str());
  const std::string jump = Arg(argc, argv, "warm_escalation_rho_carry", "");
  if (!jump.empty())
    p->config.admm.warm_escalation_rho_carry = std::atof(jump.c_str());
  const bool history = Arg(argc, argv, "history", "0") == "1";
  const int calls = std::atoi(Arg(argc, argv, "calls", "10").c_str());
  tebvs::Planner planner = tebvs::MakePlanner();
  std::printf(
      "| call | ms | rounds | builds | LM steps | ADMM it | escalated | "
      "poses | acc | vel | clearance | at poses | last primal | last rho | "
      "status |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | "
      "--- | --- | --- | --- |\n");
  int warm_escalated = 0, warm_iterations = 0;
  for (int c = 1; c <= calls; ++c) {
    tebvs::StatusOr<tebvs::Result> r = planner.Plan(*p);
    if (!r.ok()) {
      std::fprintf(stderr, "plan_calls: %s\n", r.status().message().c_str());
      return 2;
    }
    const tebvs::PlanStats& s = r->stats;
    std::printf(
        "| %d | %.3f | %d | %d | %d | %d | %d | %d | %.3f | %.3f | "
        "%.4f | %.4f | %.2e | %.3g | %s |\n",
        c, s.solve_time_ms, s.outer_iterations, s.problem_builds,
        s.ceres_iterations, s.admm_iterations, s.admm_escalated ? 1 : 0,
        s.poses, r->violations.acceleration, r->violations.velocity,
        r->violations.clearance, r->violations.clearance_at_poses,
        r->admm_history.empty() ? 0.0 : r->admm_history.back().primal_residual,
        r->admm_history.empty() ? 0.0 : r->admm_history.back().rho,
        tebvs::PlanStatusName(r->status));
    if (c > 1) {
      warm_escalated += s.admm_escalated ? 1 : 0;
      warm_iterations += s.admm_iterations;
    }
    if (history) {
      for (const tebvs::AdmmIteration& a : r->admm_history)
        std::printf("|   | iteration %d | rho %.3g | primal %.2e |\n",
                    a.iteration, a.rho, a.primal_residual);
    }
  }
  if (calls > 1) {
    std::printf(
        "\nwarm calls: %d, escalated: %d, ADMM iterations per warm "
        "call: %.1f\n",
        calls - 1, warm_escalated,
        static_cast<double>(warm_iterations) / (calls - 1));
  }
  return 0;
}
