// libFuzzer target: the reader of sweep output files (`tebvs sweep-summary`
// and the resume of `tebvs sweep`): ParseRows on the input after its first
// byte, as CSV (bit 0 clear) or JSON Lines (bit 0 set). Any input must give a
// table or a Status, never a crash, a leak or undefined behaviour (a JSON line
// nested too deep must be refused, not overflow the stack). A table that parses
// must be rectangular: every row has one value per column; otherwise the
// target traps so that the fuzzer reports the input.
#include <cstddef>
#include <cstdint>
#include <string>

#include "apps/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const bool jsonl = data[0] & 1;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  tebvs::StatusOr<tebvs::app::RowTable> t = tebvs::app::ParseRows(text, jsonl);
  if (!t.ok()) {
    if (t.status().message().empty()) __builtin_trap();
    return 0;
  }
  if (!t->rows.empty() && t->columns.empty()) __builtin_trap();
  for (const auto& row : t->rows) {
    if (row.size() != t->columns.size()) __builtin_trap();
  }
  return 0;
}
