// The family table's lookups (core/families.h).
#include "core/families.h"

#include <iterator>

#include "core/result.h"

namespace tebvs {
namespace {

constexpr const char* kNames[kNumFamilies] = {
#define TEBVS_FAMILY_NAME(e, name, slot) name,
    TEBVS_CONSTRAINT_FAMILIES(TEBVS_FAMILY_NAME)
#undef TEBVS_FAMILY_NAME
};

}  // namespace

const char* FamilyName(Family f) { return kNames[static_cast<int>(f)]; }

std::optional<Family> FamilyFromName(std::string_view name) {
  for (int f = 0; f < kNumFamilies; ++f) {
    if (name == kNames[f]) return static_cast<Family>(f);
  }
  return std::nullopt;
}

std::vector<std::string> FamilyNames() {
  return std::vector<std::string>(std::begin(kNames), std::end(kNames));
}

std::string FamilyNameList() {
  std::string all;
  for (const char* f : kNames)
    all += (all.empty() ? "" : ", ") + std::string(f);
  return all;
}

double* ViolationSlot(Violations* v, Family f) {
#define TEBVS_FIELD(member) &v->member
#define TEBVS_NONE nullptr
#define TEBVS_EXTRA &v->extra[name]
#define TEBVS_FAMILY_SLOT(e, family_name, slot)      \
  case Family::e: {                                  \
    [[maybe_unused]] const char* name = family_name; \
    return slot;                                     \
  }
  switch (f) {
    TEBVS_CONSTRAINT_FAMILIES(TEBVS_FAMILY_SLOT)
    case Family::kCount:
      break;
  }
  return nullptr;
#undef TEBVS_FAMILY_SLOT
#undef TEBVS_EXTRA
#undef TEBVS_NONE
#undef TEBVS_FIELD
}

std::vector<std::pair<std::string, double>> NamedViolations(
    const Violations& v) {
  std::vector<std::pair<std::string, double>> out = {
      {"velocity", v.velocity},
      {"angular_velocity", v.angular_velocity},
      {"acceleration", v.acceleration},
      {"angular_acceleration", v.angular_acceleration},
      {"kinematics", v.kinematics},
      {"clearance", v.clearance},
      {"clearance_at_poses", v.clearance_at_poses},
      {"turning_radius", v.turning_radius}};
  for (const auto& [name, value] : v.extra) out.emplace_back(name, value);
  return out;
}

std::vector<std::string> ExtraViolationNames() {
  std::vector<std::string> out;
  Violations probe;
  for (int f = 0; f < kNumFamilies; ++f) {
    const size_t before = probe.extra.size();
    ViolationSlot(&probe, static_cast<Family>(f));
    if (probe.extra.size() != before) out.push_back(kNames[f]);
  }
  return out;
}

}  // namespace tebvs
