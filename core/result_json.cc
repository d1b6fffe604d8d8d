// The result writer (see core/result_json.h).
#include "core/result_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace tebvs {
namespace {

// The command, with whether it may be sent; an unsafe one also carries the
// band's own command.
void CommandJson(const Result& r, nlohmann::ordered_json* j) {
  (*j)["command"] = {{"v", r.command.v},
                     {"vy", r.command.vy},
                     {"omega", r.command.omega},
                     {"steering_angle", r.command.steering_angle},
                     {"safe", r.command.safe}};
  if (!r.command.safe) {
    (*j)["command"]["reason"] = r.command.reason;
    (*j)["band_command"] = {{"v", r.band_command.v},
                            {"vy", r.band_command.vy},
                            {"omega", r.band_command.omega},
                            {"steering_angle", r.band_command.steering_angle}};
  }
}

// One object per LM step (core/result.h, SolverIteration).
nlohmann::ordered_json SolverHistoryJson(const Result& r) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const SolverIteration& s : r.solver_history) {
    nlohmann::ordered_json row = {{"round", s.round},
                                  {"iteration", s.iteration}};
    if (s.admm_iteration > 0) row["admm_iteration"] = s.admm_iteration;
    row["cost"] = s.cost;
    row["cost_change"] = s.cost_change;
    row["step_norm"] = s.step_norm;
    row["trust_region_radius"] = s.trust_region_radius;
    row["step_is_successful"] = s.step_is_successful;
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace

std::string ResultToJson(const Result& r, int indent) {
  using ojson = nlohmann::ordered_json;
  ojson j;
  j["status"] = PlanStatusName(r.status);
  if (!r.message.empty()) j["message"] = r.message;
  j["method"] = MethodName(r.method);
  j["feasible"] = r.feasible;
  ojson traj = ojson::array();
  for (const TrajectoryPoint& p : r.trajectory) {
    traj.push_back({{"t", p.t},
                    {"x", p.x},
                    {"y", p.y},
                    {"theta", p.theta},
                    {"v", p.v},
                    {"vy", p.vy},
                    {"omega", p.omega}});
  }
  j["trajectory"] = std::move(traj);
  CommandJson(r, &j);
  j["duration"] = r.duration;
  j["min_clearance"] =
      r.min_clearance ? ojson(*r.min_clearance) : ojson(nullptr);
  ojson violations = ojson::object();
  for (const auto& [name, value] : NamedViolations(r.violations))
    violations[name] = value;
  j["violations"] = std::move(violations);
  const PlanStats& s = r.stats;
  ojson cost = ojson::object();
  for (const auto& [family, value] : s.cost) cost[family] = value;
  j["stats"] = {{"poses", s.poses},
                {"solve_time_ms", s.solve_time_ms},
                {"outer_iterations", s.outer_iterations},
                {"ceres_iterations", s.ceres_iterations},
                {"successful_steps", s.successful_steps},
                {"admm_iterations", s.admm_iterations},
                {"admm_returned_iteration", s.admm_returned_iteration},
                {"admm_escalated", s.admm_escalated},
                {"warm_fallback", s.warm_fallback},
                {"problem_builds", s.problem_builds},
                {"cost", std::move(cost)}};
  ojson hist = ojson::array();
  for (const AdmmIteration& h : r.admm_history) {
    ojson row = {{"iteration", h.iteration},
                 {"augmented_lagrangian", h.augmented_lagrangian},
                 {"objective", h.objective},
                 {"primal_residual", h.primal_residual},
                 {"dual_residual", h.dual_residual},
                 {"rho", h.rho},
                 {"ceres_iterations", h.ceres_iterations},
                 {"primal_tolerance", h.primal_tolerance}};
    if (h.jt_dual_residual >= 0) {  // where the Jacobian was evaluated
      row["jt_dual_residual"] = h.jt_dual_residual;
      row["dual_tolerance"] = h.dual_tolerance;
      row["stationarity"] = h.stationarity;
    }
    hist.push_back(std::move(row));
  }
  j["admm_history"] = std::move(hist);
  j["solver_history"] = SolverHistoryJson(r);
  if (!r.warnings.empty()) j["warnings"] = r.warnings;
  if (!r.candidates.empty()) {
    ojson bands = ojson::array();
    for (const CandidateBand& c : r.candidates) {
      ojson points = ojson::array();
      for (const TrajectoryPoint& p : c.trajectory)
        points.push_back({p.x, p.y, p.t});
      bands.push_back(
          {{"signature_type", c.space_time ? "space_time" : "complex"},
           {"signature", c.signature},
           {"cost", std::isfinite(c.cost) ? ojson(c.cost) : ojson(nullptr)},
           {"feasible", c.feasible},
           {"chosen", c.chosen},
           {"initial_plan_class", c.initial_plan_class},
           {"warm", c.warm},
           {"planned", c.planned},
           {"dropped", c.dropped},
           {"status", PlanStatusName(c.status)},
           {"duration", c.duration},
           {"path", std::move(points)}});
    }
    j["candidates"] = std::move(bands);
  }
  return j.dump(indent) + "\n";
}

}  // namespace tebvs
