// libFuzzer target: the sweep-grid parser (`tebvs sweep --grid=...`), in grid
// and in random mode (the first byte chooses), then the space-size check and,
// within the size limit the fuzzer can afford, the expansion itself.
#include <cstddef>
#include <cstdint>
#include <string>

#include "apps/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const bool random = data[0] & 1;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  tebvs::StatusOr<std::vector<tebvs::app::SweepAxis>> axes =
      tebvs::app::ParseGrid(text, random);
  if (!axes.ok()) return 0;
  const int samples = 1 + data[0] / 2;
  if (!tebvs::app::CheckSpaceSize(*axes, samples).ok()) return 0;
  double points = 1;
  for (const auto& a : *axes) points *= a.random ? 1 : a.values.size();
  if (points <= 4096) {
    volatile size_t n = tebvs::app::SweepPoints(*axes, samples, 1).size();
    (void)n;
  }
  return 0;
}
