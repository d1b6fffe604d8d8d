#include "sim/memory.h"

#include <fstream>
#include <sstream>
#include <string>

namespace tebvs {

MemoryUse CurrentMemoryUse() {
  MemoryUse m;
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string key;
    double kb = 0.0;
    fields >> key >> kb;
    if (key == "VmRSS:") m.rss_mb = kb / 1024.0;
    if (key == "VmHWM:") m.peak_mb = kb / 1024.0;
  }
  return m;
}

}  // namespace tebvs
