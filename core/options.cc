// Validation of PlannerConfig: registered ranges first, then the cross-field
// rules.
#include "core/options.h"

#include <cmath>
#include <cstdio>

#include "core/geometry.h"
#include "core/parameters.h"
#include "core/validate.h"

namespace tebvs {

const char* KinematicsName(Kinematics k) {
  switch (k) {
    case Kinematics::kDiffDrive:
      return "diff_drive";
    case Kinematics::kCarLike:
      return "car_like";
    case Kinematics::kOmni:
      return "omni";
  }
  return "?";
}

const char* FootprintTypeName(FootprintSpec::Type t) {
  switch (t) {
    case FootprintSpec::Type::kPoint:
      return "point";
    case FootprintSpec::Type::kCircle:
      return "circle";
    case FootprintSpec::Type::kTwoCircles:
      return "two_circles";
    case FootprintSpec::Type::kLine:
      return "line";
    case FootprintSpec::Type::kPolygon:
      return "polygon";
  }
  return "?";
}

namespace {
// The value of `E` named `name`, trying every value up to `last`.
template <typename E>
std::optional<E> FromName(std::string_view name, E last,
                          const char* (*to_name)(E)) {
  for (int i = 0; i <= static_cast<int>(last); ++i) {
    if (name == to_name(static_cast<E>(i))) return static_cast<E>(i);
  }
  return std::nullopt;
}
}  // namespace

std::optional<Kinematics> KinematicsFromName(std::string_view name) {
  return FromName(name, Kinematics::kOmni, KinematicsName);
}

std::optional<FootprintSpec::Type> FootprintTypeFromName(
    std::string_view name) {
  return FromName(name, FootprintSpec::Type::kPolygon, FootprintTypeName);
}

std::optional<Method> MethodFromName(std::string_view name) {
  return FromName(name, Method::kTebVs, MethodName);
}

const char* RotDirName(RotDir d) {
  switch (d) {
    case RotDir::kNone:
      return "none";
    case RotDir::kLeft:
      return "left";
    case RotDir::kRight:
      return "right";
  }
  return "?";
}

std::optional<RotDir> RotDirFromName(std::string_view name) {
  return FromName(name, RotDir::kRight, RotDirName);
}

std::vector<std::string> AdmmPresetNames() { return {"paper"}; }

const char* MethodName(Method m) {
  return m == Method::kTeb ? "teb" : "teb_vs";
}

std::string FormatNumber(double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.10g", value);
  return buf;
}

namespace {

Status Rule(bool ok, const std::string& path, const std::string& rule,
            double value) {
  if (ok) return Status::Ok();
  return InvalidArgumentError(path + ": must be " + rule + ", got " +
                              FormatNumber(value));
}

bool Finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

constexpr double kMaxFootprintExtent = ProblemLimits::kMaxFootprintExtent;
constexpr size_t kMaxFootprintVertices = ProblemLimits::kMaxFootprintVertices;

Status Extent(Vec2 p, double radius, const std::string& path) {
  if (Finite(p) && std::hypot(p.x, p.y) + radius <= kMaxFootprintExtent)
    return Status::Ok();
  return InvalidArgumentError(path + ": the footprint must lie within " +
                              FormatNumber(kMaxFootprintExtent) +
                              " m of the robot's origin (docs/formats.md, "
                              "Limits)");
}

Status ValidateFootprint(const FootprintSpec& f) {
  const std::string base = "/robot/footprint/";
  switch (f.type) {
    case FootprintSpec::Type::kPoint:
      return Status::Ok();
    case FootprintSpec::Type::kCircle: {
      Status s = Rule(f.radius > 0, base + "radius", "> 0", f.radius);
      if (!s.ok()) return s;
      return Extent({0, 0}, f.radius, base + "radius");
    }
    case FootprintSpec::Type::kTwoCircles: {
      Status s = Rule(f.front_radius > 0, base + "front_radius", "> 0",
                      f.front_radius);
      if (!s.ok()) return s;
      s = Rule(f.rear_radius > 0, base + "rear_radius", "> 0", f.rear_radius);
      if (!s.ok()) return s;
      s = Extent({f.front_offset, 0}, f.front_radius, base + "front_offset");
      if (!s.ok()) return s;
      return Extent({f.rear_offset, 0}, f.rear_radius, base + "rear_offset");
    }
    case FootprintSpec::Type::kLine: {
      Status s = Extent(f.line_start, 0, base + "start");
      if (!s.ok()) return s;
      s = Extent(f.line_end, 0, base + "end");
      if (!s.ok()) return s;
      if (f.line_start.x == f.line_end.x && f.line_start.y == f.line_end.y) {
        return InvalidArgumentError(base + "end: must differ from start");
      }
      return Status::Ok();
    }
    case FootprintSpec::Type::kPolygon: {
      if (f.vertices.size() > kMaxFootprintVertices) {
        return InvalidArgumentError(
            base + "vertices: at most " +
            std::to_string(kMaxFootprintVertices) +
            " vertices (docs/formats.md, Limits), got " +
            std::to_string(f.vertices.size()));
      }
      for (size_t i = 0; i < f.vertices.size(); ++i) {
        Status s =
            Extent(f.vertices[i], 0, base + "vertices/" + std::to_string(i));
        if (!s.ok()) return s;
      }
      ConvexShape shape;
      return MakeConvexPolygon(f.vertices, base + "vertices", &shape);
    }
  }
  return Status::Ok();
}

}  // namespace

Status ValidateConfig(const PlannerConfig& c) {
  for (const ParamInfo& p : Parameters()) {
    Status s = CheckParameter(p, c);
    if (!s.ok()) return s;
  }
  const TrajectoryOptions& t = c.trajectory;
  const RobotOptions& r = c.robot;
  Status s = Rule(t.dt_hysteresis < t.dt_ref, "/trajectory/dt_hysteresis",
                  "< /trajectory/dt_ref (" + FormatNumber(t.dt_ref) + ")",
                  t.dt_hysteresis);
  if (!s.ok()) return s;
  s = Rule(t.dt_min < t.dt_ref - t.dt_hysteresis, "/trajectory/dt_min",
           "< dt_ref - dt_hysteresis (" +
               FormatNumber(t.dt_ref - t.dt_hysteresis) + ")",
           t.dt_min);
  if (!s.ok()) return s;
  s = Rule(t.min_samples <= t.max_samples, "/trajectory/min_samples",
           "<= /trajectory/max_samples (" + std::to_string(t.max_samples) + ")",
           t.min_samples);
  if (!s.ok()) return s;
  s = Rule(c.optimization.penalty_epsilon < r.max_vel_x,
           "/optimization/penalty_epsilon",
           "< /robot/max_vel_x (" + FormatNumber(r.max_vel_x) + ")",
           c.optimization.penalty_epsilon);
  if (!s.ok()) return s;
  // DWA scores at most 10^5 samples per cycle.
  const DwaOptions& d = c.dwa;
  const double samples = static_cast<double>(d.vx_samples) * d.vth_samples *
                         (r.kinematics == Kinematics::kOmni ? d.vy_samples : 1);
  s = Rule(samples <= 1e5, "/dwa/vth_samples",
           "such that vx_samples x vth_samples (x vy_samples, omni) <= 10^5",
           d.vth_samples);
  if (!s.ok()) return s;
  // A simulated run has at most 10^7 control cycles (the cycle counter is an
  // int, and a run that long would not end anyway).
  const SimulationOptions& sim = c.simulation;
  s = Rule(sim.max_time <= 1e7 * sim.control_period, "/simulation/max_time",
           "<= 10^7 control periods (" +
               FormatNumber(1e7 * sim.control_period) + " s)",
           sim.max_time);
  if (!s.ok()) return s;
  // Commands waiting for their latency are queued: at most 10^4 of them.
  s = Rule(sim.command_latency <= 1e4 * sim.control_period,
           "/simulation/command_latency",
           "<= 10^4 control periods (" +
               FormatNumber(1e4 * sim.control_period) + " s)",
           sim.command_latency);
  if (!s.ok()) return s;
  // The rolling costmap has at most 4000 x 4000 cells (16 MB per layer).
  s = Rule(sim.costmap_size <= 4000 * sim.costmap_resolution,
           "/simulation/perception/costmap_size",
           "<= 4000 costmap_resolution (" +
               FormatNumber(4000 * sim.costmap_resolution) + " m)",
           sim.costmap_size);
  if (!s.ok()) return s;
  if (r.kinematics == Kinematics::kCarLike) {
    s = Rule(r.min_turning_radius > 0, "/robot/min_turning_radius",
             "> 0 for kinematics car_like", r.min_turning_radius);
    if (!s.ok()) return s;
  }
  if (r.kinematics == Kinematics::kOmni) {
    s = Rule(r.max_vel_y > 0, "/robot/max_vel_y", "> 0 for kinematics omni",
             r.max_vel_y);
    if (!s.ok()) return s;
  }
  return ValidateFootprint(r.footprint);
}

}  // namespace tebvs
