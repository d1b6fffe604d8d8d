// The parameter table, made from the option rows of core/option_table.h (each
// option declared once there). Defaults are read from a default-constructed
// PlannerConfig.
#include "core/parameters.h"

#include <cmath>

namespace tebvs {
namespace {

ParamInfo MakeRow(const char* section, const char* name, double min, double max,
                  bool min_exclusive, const char* doc,
                  double* (*field)(PlannerConfig&)) {
  return {
      name,    section, ParamType::kDouble, min, max, min_exclusive, doc, field,
      nullptr, nullptr};
}
ParamInfo MakeRow(const char* section, const char* name, double min, double max,
                  bool, const char* doc, int* (*field)(PlannerConfig&)) {
  return {name,  section, ParamType::kInt, min,   max,
          false, doc,     nullptr,         field, nullptr};
}
ParamInfo MakeRow(const char* section, const char* name, double, double, bool,
                  const char* doc, bool* (*field)(PlannerConfig&)) {
  return {name,  section, ParamType::kBool, 0,       1,
          false, doc,     nullptr,          nullptr, field};
}

// The registry row of an option, from its row in core/option_table.h.
#define TEBVS_OPTION_ROW(member, section, type, name, default_value, min, max, \
                         min_exclusive, doc)                                   \
  MakeRow(                                                                     \
      #section, #name, min, max, min_exclusive, doc,                           \
      +[](PlannerConfig& c) -> type* { return &c.member.name; }),

std::vector<ParamInfo> MakeTable() {
  return {TEBVS_ROBOT_OPTIONS(TEBVS_OPTION_ROW)
              TEBVS_TRAJECTORY_OPTIONS(TEBVS_OPTION_ROW)
                  TEBVS_OBSTACLE_OPTIONS(TEBVS_OPTION_ROW)
                      TEBVS_OPTIMIZATION_OPTIONS(TEBVS_OPTION_ROW)
                          TEBVS_ADMM_OPTIONS(TEBVS_OPTION_ROW)
                              TEBVS_DWA_OPTIONS(TEBVS_OPTION_ROW)
                                  TEBVS_SIMULATION_OPTIONS(TEBVS_OPTION_ROW)
                                      TEBVS_SOLVER_OPTIONS(TEBVS_OPTION_ROW)};
}

#undef TEBVS_OPTION_ROW

}  // namespace

std::string ParamInfo::Path() const {
  // The obstacles section is called obstacle_options in the problem file.
  // The noise parameters sit in the simulation section's "noise" object.
  const std::string sec = section;
  const std::string s = sec == "obstacles" ? "obstacle_options"
                        : sec == "noise"   ? "simulation/noise"
                                           : sec;
  return "/" + s + "/" + name;
}

std::string ParamInfo::RangeText() const {
  if (type == ParamType::kBool) return "true or false";
  std::string lo, hi;
  if (std::isfinite(min))
    lo = (min_exclusive ? "> " : ">= ") + FormatNumber(min);
  // The sanity bound of options without a natural one is not shown as a
  // range (docs/formats.md, "Limits", names it).
  if (std::isfinite(max) && max < kParameterMagnitudeLimit)
    hi = "<= " + FormatNumber(max);
  if (lo.empty() && hi.empty()) return "any number";
  if (lo.empty()) return hi;
  if (hi.empty()) return lo;
  return lo + " and " + hi;
}

double ParamInfo::Get(const PlannerConfig& config) const {
  auto& c = const_cast<PlannerConfig&>(config);  // the accessors only read here
  switch (type) {
    case ParamType::kDouble:
      return *double_field(c);
    case ParamType::kInt:
      return *int_field(c);
    case ParamType::kBool:
      return *bool_field(c) ? 1.0 : 0.0;
  }
  return 0.0;
}

const std::vector<ParamInfo>& Parameters() {
  static const std::vector<ParamInfo> table =
      MakeTable();  // immutable after init
  return table;
}

const ParamInfo* FindParameter(std::string_view name) {
  for (const ParamInfo& p : Parameters()) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

const ParamInfo* FindParameter(std::string_view section,
                               std::string_view name) {
  for (const ParamInfo& p : Parameters()) {
    if (section == p.section && name == p.name) return &p;
  }
  return nullptr;
}

namespace {
Status CheckValue(const ParamInfo& param, double value,
                  const std::string& where) {
  if (param.type == ParamType::kBool) return Status::Ok();
  const bool below =
      param.min_exclusive ? !(value > param.min) : !(value >= param.min);
  if (!std::isfinite(value) || below || value > param.max ||
      (param.type == ParamType::kInt && value != std::floor(value))) {
    const char* what = param.type == ParamType::kInt ? "an integer " : "";
    if (std::isfinite(value) && !below && value > param.max &&
        param.max >= kParameterMagnitudeLimit)
      return InvalidArgumentError(
          where + ": must be at most " + FormatNumber(param.max) +
          " (the bound of options without a natural one, docs/formats.md), "
          "got " +
          FormatNumber(value));
    return InvalidArgumentError(where + ": must be " + what +
                                param.RangeText() + ", got " +
                                FormatNumber(value));
  }
  return Status::Ok();
}
}  // namespace

Status SetParameter(const ParamInfo& param, double value,
                    const std::string& where, PlannerConfig* config) {
  Status s = CheckValue(param, value, where);
  if (!s.ok()) return s;
  switch (param.type) {
    case ParamType::kDouble:
      *param.double_field(*config) = value;
      break;
    case ParamType::kInt:
      *param.int_field(*config) = static_cast<int>(value);
      break;
    case ParamType::kBool:
      *param.bool_field(*config) = value != 0.0;
      break;
  }
  return Status::Ok();
}

Status CheckParameter(const ParamInfo& param, const PlannerConfig& config) {
  return CheckValue(param, param.Get(config), param.Path());
}

}  // namespace tebvs
