// libFuzzer target: the problem JSON loader (parse, then validate), as `tebvs
// solve` reads a file. Any input must give a Problem or a Status, never a
// crash, a leak or undefined behaviour. Map files the input names are resolved
// against a folder that does not exist.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/json_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tebvs::StatusOr<tebvs::Problem> p =
      tebvs::ParseProblem(text, "/nonexistent-tebvs-fuzz");
  if (p.ok()) {
    // Touch what was parsed, so the loader's work is not optimized away.
    volatile size_t n = p->obstacles.size() + p->via_points.size();
    (void)n;
  }
  return 0;
}
