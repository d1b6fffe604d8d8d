// The parameter tables, made from the option rows of core/option_table.h (each
// option declared once there). Defaults are read from a default-constructed
// PlannerConfig (name options: Problem).
#include "core/parameters.h"

#include <algorithm>
#include <cmath>

#include "core/families.h"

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
  return {TEBVS_ROBOT_OPTIONS(TEBVS_OPTION_ROW) TEBVS_TRAJECTORY_OPTIONS(
      TEBVS_OPTION_ROW) TEBVS_OBSTACLE_OPTIONS(TEBVS_OPTION_ROW)
              TEBVS_OPTIMIZATION_OPTIONS(TEBVS_OPTION_ROW)
                  TEBVS_ADMM_OPTIONS(TEBVS_OPTION_ROW)
                      TEBVS_HOMOTOPY_OPTIONS(TEBVS_OPTION_ROW)
                          TEBVS_DWA_OPTIONS(TEBVS_OPTION_ROW)
                              TEBVS_RECOVERY_OPTIONS(TEBVS_OPTION_ROW)
                                  TEBVS_SIMULATION_OPTIONS(TEBVS_OPTION_ROW)
                                      TEBVS_SOLVER_OPTIONS(TEBVS_OPTION_ROW)};
}

#undef TEBVS_OPTION_ROW

}  // namespace

std::string ParamInfo::Path() const {
  // The obstacles section is called obstacle_options in the problem file.
  // The noise parameters sit in the simulation section's "noise" object.
  const std::string sec = section;
  const std::string s = sec == "obstacles"    ? "obstacle_options"
                        : sec == "noise"      ? "simulation/noise"
                        : sec == "perception" ? "simulation/perception"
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

namespace {
// The row of `rows` named `name`, or null.
template <typename Row>
const Row* FindByName(const std::vector<Row>& rows, std::string_view name) {
  for (const Row& r : rows) {
    if (name == r.name) return &r;
  }
  return nullptr;
}
}  // namespace

const ParamInfo* FindParameter(std::string_view name) {
  return FindByName(Parameters(), name);
}

const ParamInfo* FindParameter(std::string_view section,
                               std::string_view name) {
  for (const ParamInfo& p : Parameters()) {
    if (section == p.section && name == p.name) return &p;
  }
  return nullptr;
}

namespace {
bool Below(const ParamInfo& param, double value) {
  return param.min_exclusive ? !(value > param.min) : !(value >= param.min);
}

bool InRange(const ParamInfo& param, double value) {
  if (param.type == ParamType::kBool) return true;
  return std::isfinite(value) && !Below(param, value) && !(value > param.max) &&
         !(param.type == ParamType::kInt && value != std::floor(value));
}

Status CheckValue(const ParamInfo& param, double value,
                  const std::string& where) {
  if (!InRange(param, value)) {
    const bool below = Below(param, value);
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
  // The path is only formed for the message: ValidateConfig checks every
  // parameter at every plan, and forming the path strings was 2-3% of a plan
  // (docs/design.md, "Speed (issue 17)").
  const double value = param.Get(config);
  if (InRange(param, value)) return Status::Ok();
  return CheckValue(param, value, param.Path());
}

namespace {

using Names = std::vector<std::string>;

ChoiceInfo MakeChoice(const char* name, const char* path, ChoiceKind kind,
                      bool has_flag, Names values, const char* noun,
                      const char* doc) {
  ChoiceInfo c{name,    path,   kind, has_flag, noun, doc, std::move(values),
               nullptr, nullptr};
  return c;
}

// An enum field: stored as its enumerator, the index of its name in
// `values` (EnumNames lists them in enumerator order).
template <typename E>
ChoiceInfo MakeChoice(const char* name, const char* path, ChoiceKind kind,
                      bool has_flag, E* (*field)(Problem&), Names values,
                      const char* noun, const char* doc) {
  ChoiceInfo c = MakeChoice(name, path, kind, has_flag, values, noun, doc);
  c.get = [field, values](const Problem& p) -> Names {
    return {values[static_cast<size_t>(*field(const_cast<Problem&>(p)))]};
  };
  c.set = [field, values](const Names& names, Problem* p) {
    const auto it = std::find(values.begin(), values.end(), names.at(0));
    *field(*p) = static_cast<E>(it - values.begin());
  };
  return c;
}

// A string field ("" is none).
ChoiceInfo MakeChoice(const char* name, const char* path, ChoiceKind kind,
                      bool has_flag, std::string* (*field)(Problem&),
                      Names values, const char* noun, const char* doc) {
  ChoiceInfo c = MakeChoice(name, path, kind, has_flag, values, noun, doc);
  c.get = [field](const Problem& p) -> Names {
    const std::string& v = *field(const_cast<Problem&>(p));
    return v.empty() ? Names{} : Names{v};
  };
  c.set = [field](const Names& names, Problem* p) { *field(*p) = names.at(0); };
  return c;
}

// A list field.
ChoiceInfo MakeChoice(const char* name, const char* path, ChoiceKind kind,
                      bool has_flag, Names* (*field)(Problem&), Names values,
                      const char* noun, const char* doc) {
  ChoiceInfo c = MakeChoice(name, path, kind, has_flag, values, noun, doc);
  c.get = [field](const Problem& p) -> Names {
    return *field(const_cast<Problem&>(p));
  };
  c.set = [field](const Names& names, Problem* p) { *field(*p) = names; };
  return c;
}

constexpr ChoiceKind One = ChoiceKind::kOne;
constexpr ChoiceKind List = ChoiceKind::kList;

#define TEBVS_CHOICE_ROW(name, path, kind, flag, field, values, noun, doc)   \
  MakeChoice(                                                                \
      #name, path, kind, flag, +[](Problem& p) { return &(field); }, values, \
      noun, doc),

std::vector<ChoiceInfo> MakeChoiceTable() {
  return {TEBVS_CHOICE_OPTIONS(TEBVS_CHOICE_ROW)};
}

#undef TEBVS_CHOICE_ROW

// "a, b or c" style lists: `a`, `a or b`, `one of a, b, c`.
std::string Alternatives(const Names& names, bool quoted) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string n = quoted ? "\"" + names[i] + "\"" : names[i];
    out += (i == 0 ? "" : names.size() == 2 ? " or " : ", ") + n;
  }
  return names.size() > 2 ? "one of " + out : out;
}

std::string Joined(const Names& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::string ChoiceInfo::Section() const {
  const std::string p = path;
  const size_t slash = p.find('/', 1);
  return slash == std::string::npos ? "problem" : p.substr(1, slash - 1);
}

bool ChoiceInfo::Allows(const std::string& value) const {
  return std::find(values.begin(), values.end(), value) != values.end();
}

std::string ChoiceInfo::ExpectedText(bool quoted) const {
  if (noun != nullptr) return std::string(noun) + " (" + Joined(values) + ")";
  return Alternatives(values, quoted);
}

std::string ChoiceInfo::RangeText() const {
  if (kind == ChoiceKind::kList) return "any of " + Joined(values);
  return Alternatives(values, false);
}

std::string ChoiceInfo::DefaultText() const {
  const Names d = get(Problem());
  if (d.empty()) return "none";
  std::string out;
  for (const std::string& n : d) out += (out.empty() ? "" : ",") + n;
  return out;
}

const std::vector<ChoiceInfo>& Choices() {
  static const std::vector<ChoiceInfo> table =
      MakeChoiceTable();  // immutable after init
  return table;
}

const ChoiceInfo* FindChoice(std::string_view name) {
  return FindByName(Choices(), name);
}

}  // namespace tebvs
