// libFuzzer target: the PGM image reader of map_server maps (ParsePgm: binary
// P5 with 1- or 2-byte pixels, ASCII P2, # comments in the header) on the
// whole input. Any input must give an image or a Status, never a crash, a leak
// or undefined behaviour. An image that parses must be what ParsePgm promises:
// a positive size whose product is the number of pixels, at most
// ProblemLimits::kMaxMapCells of them, each 0..255; otherwise the target traps
// so that the fuzzer reports the input.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "collision/occupancy_map.h"
#include "core/validate.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  int width = -7, height = -7;
  std::vector<int> pixels;
  const tebvs::Status s =
      tebvs::ParsePgm(bytes, "fuzz.pgm", &width, &height, &pixels);
  if (!s.ok()) {
    if (s.message().empty()) __builtin_trap();
    return 0;
  }
  if (width <= 0 || height <= 0) __builtin_trap();
  if (static_cast<size_t>(width) * static_cast<size_t>(height) != pixels.size())
    __builtin_trap();
  if (pixels.size() > static_cast<size_t>(tebvs::ProblemLimits::kMaxMapCells))
    __builtin_trap();
  for (int p : pixels) {
    if (p < 0 || p > 255) __builtin_trap();
  }
  return 0;
}
