// The `--name=value` argument of the bench tools (bench/long_run.cc,
// bench/plan_calls.cc), or `dflt` when it is not given.
#ifndef TEBVS_BENCH_BENCH_ARGS_H_
#define TEBVS_BENCH_BENCH_ARGS_H_

#include <cstring>
#include <string>

namespace tebvs_bench {

inline std::string Arg(int argc, char** argv, const char* name,
                       const char* dflt) {
  const std::string prefix = std::string("--") + name + "=";
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], prefix.c_str(), prefix.size()) == 0)
      return argv[i] + prefix.size();
  }
  return dflt;
}

}  // namespace tebvs_bench

#endif  // TEBVS_BENCH_BENCH_ARGS_H_
