// The registry of tunable parameters: one row per numeric or boolean option
// (name, section, type, range, doc, where it lives in PlannerConfig), and one
// per name or name-list option (ChoiceInfo: allowed names, JSON path, flag),
// made from their declarations in core/option_table.h. The JSON loader,
// ValidateConfig(), the gflags flags of the program, its --help and
// `tebvs params` read these tables.
#ifndef TEBVS_CORE_PARAMETERS_H_
#define TEBVS_CORE_PARAMETERS_H_

#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "tebvs/core/options.h"
#include "tebvs/core/problem.h"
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

// An option whose value is one name of a fixed set (an enum, admm.preset) or
// a list of them (admm.split), from its row of TEBVS_CHOICE_OPTIONS.
enum class ChoiceKind { kOne, kList };

struct ChoiceInfo {
  const char* name;  // flat name, unique: also the flag when has_flag
  const char* path;  // JSON path: "/robot/kinematics"
  ChoiceKind kind;
  bool has_flag;
  const char* noun;  // what one value is called in messages, or nullptr
  const char* doc;
  std::vector<std::string> values;  // the allowed names
  // The value as names (one for kOne; none for an empty string or list).
  std::function<std::vector<std::string>(const Problem&)> get;
  // Stores names that are all in `values` (one for kOne).
  std::function<void(const std::vector<std::string>&, Problem*)> set;

  // The section it is grouped under: the first part of its path, or
  // "problem" for the root ("/method").
  std::string Section() const;
  // Whether `name` is one of the allowed values.
  bool Allows(const std::string& name) const;
  // What a value must be, for messages: with `quoted` the names in JSON
  // quotes. "\"paper\"", "teb or teb_vs", "one of \"point\", \"circle\", ...",
  // and for rows with a noun "a constraint family (velocity, ...)".
  std::string ExpectedText(bool quoted) const;
  // "one of diff_drive, car_like, omni", "teb or teb_vs", "paper"; lists:
  // "any of velocity, ..." (comma-separated as a flag).
  std::string RangeText() const;
  // The value of a default Problem: names comma-separated, "none" if empty.
  std::string DefaultText() const;
};

// All name options, in documentation order. The table is immutable.
const std::vector<ChoiceInfo>& Choices();
const ChoiceInfo* FindChoice(std::string_view name);

}  // namespace tebvs

#endif  // TEBVS_CORE_PARAMETERS_H_
