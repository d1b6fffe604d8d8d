// The registry of tunable parameters: one row per numeric or boolean option
// (name, section, type, range, doc, where it lives in PlannerConfig), made
// from its declaration in core/option_table.h. The JSON loader,
// ValidateConfig(), the gflags flags of the program and its --help read this
// one table.
#ifndef TEBVS_CORE_PARAMETERS_H_
#define TEBVS_CORE_PARAMETERS_H_

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "tebvs/core/options.h"
#include "tebvs/core/status.h"

namespace tebvs {

enum class ParamType { kDouble, kInt, kBool };

// kParameterMagnitudeLimit (core/option_table.h) bounds the options that have
// no natural upper bound.

struct ParamInfo {
  const char* name;     // flat name, unique: also the gflags flag
  const char* section;  // JSON object it sits in: robot, trajectory, ...
  ParamType type;
  double min;  // range; ignored for kBool
  double max;
  bool min_exclusive;
  const char* doc;
  double* (*double_field)(PlannerConfig&);
  int* (*int_field)(PlannerConfig&);
  bool* (*bool_field)(PlannerConfig&);

  // "/section/name".
  std::string Path() const;
  // "> 0", ">= 1 and <= 10000", "any number", "true or false".
  std::string RangeText() const;
  double Get(const PlannerConfig& config) const;  // bools as 0 / 1
};

// All parameters, in documentation order. The table is immutable.
const std::vector<ParamInfo>& Parameters();
const ParamInfo* FindParameter(std::string_view name);
const ParamInfo* FindParameter(std::string_view section, std::string_view name);

// Sets a parameter after checking its type and range. `where` prefixes the
// message
// ("/robot/max_vel_x" or "--max_vel_x"): "<where>: must be > 0, got -1".
Status SetParameter(const ParamInfo& param, double value,
                    const std::string& where, PlannerConfig* config);

// Checks one parameter's current value against its range.
Status CheckParameter(const ParamInfo& param, const PlannerConfig& config);

}  // namespace tebvs

#endif  // TEBVS_CORE_PARAMETERS_H_
