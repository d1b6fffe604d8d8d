// Resident and peak memory of this process, from /proc/self/status (Linux;
// 0 elsewhere). For the long-run test and bench/long_run.
#ifndef TEBVS_SIM_MEMORY_H_
#define TEBVS_SIM_MEMORY_H_

namespace tebvs {

struct MemoryUse {
  double rss_mb = 0.0;   // VmRSS: resident now
  double peak_mb = 0.0;  // VmHWM: the peak resident set so far
};
MemoryUse CurrentMemoryUse();

}  // namespace tebvs

#endif  // TEBVS_SIM_MEMORY_H_
