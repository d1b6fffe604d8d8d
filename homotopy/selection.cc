// Band selection (see homotopy/selection.h).
#include "homotopy/selection.h"

#include <cmath>
#include <limits>

#include "core/se2.h"

namespace tebvs {

double SelectionCost(const Result& r, const HomotopyOptions& o) {
  if (r.status == PlanStatus::kFailed || !r.feasible)
    return std::numeric_limits<double>::infinity();
  double cost = 0.0;
  for (const auto& [family, value] : r.stats.cost) {
    if (family.find("obstacle") != std::string::npos)
      cost += value * o.selection_obst_cost_scale;
    else if (family.find("via") != std::string::npos)
      cost += value * o.selection_viapoint_cost_scale;
    else if (family == "time_optimal" && o.selection_alternative_time_cost)
      cost += r.duration;
    else
      cost += value;
  }
  return cost;
}

int SelectBand(const std::vector<SelectionEntry>& entries,
               const HomotopyOptions& o, double time, SwitchState* state) {
  int best = -1, last = -1;
  double min_cost = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < entries.size(); ++i) {
    const SelectionEntry& e = entries[i];
    if (!e.selectable || !std::isfinite(e.cost)) continue;
    double c = e.cost;
    if (e.last_best) {
      last = static_cast<int>(i);
      c *= o.selection_cost_hysteresis;
    } else if (e.initial_class) {
      c *= o.selection_prefer_initial_plan;
    }
    if (c < min_cost) {
      min_cost = c;
      best = static_cast<int>(i);
    }
  }
  if (last >= 0 && best != last) {
    if (!state->switched_before ||
        time - state->last_switch_time > o.switching_blocking_period) {
      state->switched_before = true;
      state->last_switch_time = time;
    } else {
      best = last;  // blocked
    }
  }
  return best;
}

bool StartHeading(const std::vector<TrajectoryPoint>& t, double length,
                  double* heading) {
  if (t.empty()) return false;
  for (const TrajectoryPoint& p : t) {
    const double dx = p.x - t.front().x, dy = p.y - t.front().y;
    if (std::hypot(dx, dy) > length) {
      *heading = std::atan2(dy, dx);
      return true;
    }
  }
  return false;
}

std::string DetourReason(const std::vector<TrajectoryPoint>& band,
                         double band_duration,
                         const std::vector<TrajectoryPoint>& best,
                         double best_duration, const HomotopyOptions& o) {
  double a = 0.0, b = 0.0;
  if (StartHeading(best, o.length_start_orientation_vector, &b) &&
      StartHeading(band, o.length_start_orientation_vector, &a) &&
      std::abs(NormalizeAngle(a - b)) > o.detours_orientation_tolerance)
    return "detour backwards";
  if (band_duration / std::max(best_duration, 1.0) >
      o.max_ratio_detours_duration_best_duration)
    return "too long";
  return "";
}

}  // namespace tebvs
