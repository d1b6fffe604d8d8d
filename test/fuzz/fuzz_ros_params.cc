// libFuzzer target: the teb_local_planner YAML reader (core/ros_params.h),
// ParseRosParams on the input text, then RosParamsReport on what it read and
// the overlay merged into an empty problem as the problem reader does.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/ros_params.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tebvs::StatusOr<tebvs::RosParamsOverlay> o =
      tebvs::ParseRosParams(text, "fuzz.yaml");
  if (o.ok()) {
    volatile size_t n = tebvs::RosParamsReport(*o).size();
    (void)n;
    nlohmann::json merged = nlohmann::json::object();
    tebvs::MergeMissing(o->problem, &merged);
    volatile size_t m = merged.dump().size();
    (void)m;
  }
  return 0;
}
