// Constraint families: one row per family, the one list every use reads (the
// Family enum, the names admm.split takes, where a family's largest excess is
// reported in Violations, the result JSON and the sweep's violation columns).
//
//   X(enumerator, name, slot)
//
// `slot` says where the family's excess goes: TEBVS_FIELD(member) for a field
// of Violations (core/result.h), TEBVS_NONE when it is not reported from the
// functor (clearance: the exact feasibility check reports it; forward drive: a
// preference, not a limit), TEBVS_EXTRA for a family added later, reported in
// Violations::extra under its name, in the result JSON and as a sweep column
// "violation_<name>" with no other edit (docs/design.md, "Adding a
// constraint"). The terms that evaluate the families are in teb/terms.cc.
#ifndef TEBVS_CORE_FAMILIES_H_
#define TEBVS_CORE_FAMILIES_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#define TEBVS_CONSTRAINT_FAMILIES(X)                                     \
  X(kVelocity, "velocity", TEBVS_FIELD(velocity))                        \
  X(kAngularVelocity, "angular_velocity", TEBVS_FIELD(angular_velocity)) \
  X(kAcceleration, "acceleration", TEBVS_FIELD(acceleration))            \
  X(kAngularAcceleration, "angular_acceleration",                        \
    TEBVS_FIELD(angular_acceleration))                                   \
  X(kClearance, "clearance", TEBVS_NONE)                                 \
  X(kDynamicClearance, "dynamic_clearance", TEBVS_NONE)                  \
  X(kTurningRadius, "turning_radius", TEBVS_FIELD(turning_radius))       \
  X(kForwardDrive, "forward_drive", TEBVS_NONE)                          \
  X(kKinematics, "kinematics", TEBVS_FIELD(kinematics))

namespace tebvs {

struct Violations;

enum class Family : int8_t {
#define TEBVS_FAMILY_ENUM(e, name, slot) e,
  TEBVS_CONSTRAINT_FAMILIES(TEBVS_FAMILY_ENUM)
#undef TEBVS_FAMILY_ENUM
      kCount
};
constexpr int kNumFamilies = static_cast<int>(Family::kCount);

// The family's name ("angular_velocity").
const char* FamilyName(Family f);
// The family of that name, if any.
std::optional<Family> FamilyFromName(std::string_view name);
// Every family name, in table order (the values admm.split takes).
std::vector<std::string> FamilyNames();
// Every family name, comma-separated, for error messages.
std::string FamilyNameList();
// Where `f`'s excess is recorded in `v`, or null when it is not reported.
double* ViolationSlot(Violations* v, Family f);
// The families reported in Violations::extra, in table order.
std::vector<std::string> ExtraViolationNames();

}  // namespace tebvs

#endif  // TEBVS_CORE_FAMILIES_H_
