// Problems the benchmarks share: ../shared's reference problems, BARN worlds
// (their scenario's problem with the global path as initial_path) and this
// repository's examples.
#ifndef TEBVS_BENCH_BENCH_PROBLEMS_H_
#define TEBVS_BENCH_BENCH_PROBLEMS_H_

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/json_io.h"

namespace tebvs {
namespace bench {

inline std::string Shared(const std::string& rel) {
  return std::string(TEBVS_SHARED_DIR) + "/" + rel;
}

// ../shared/bench/NAME.json; an empty Problem if it cannot be read.
inline Problem Reference(const std::string& name) {
  StatusOr<Problem> p = LoadProblemFile(Shared("bench/") + name + ".json");
  return p.ok() ? *p : Problem();
}

inline Problem Example(const std::string& name) {
  StatusOr<Problem> p = LoadProblemFile(std::string(TEBVS_SOURCE_DIR) +
                                        "/examples/" + name + ".json");
  return p.ok() ? *p : Problem();
}

// BARN world k as a classic TEB problem planned along its global path.
inline Problem Barn(int k) {
  std::ifstream in(Shared("datasets/barn/barn_" + std::to_string(k) + ".json"));
  std::stringstream s;
  s << in.rdbuf();
  nlohmann::json scenario = nlohmann::json::parse(s.str(), nullptr, false);
  if (scenario.is_discarded()) return Problem();
  nlohmann::json problem = scenario["problem"];
  problem["initial_path"] = scenario["global_path"];
  problem["method"] = "teb";
  StatusOr<Problem> p = ParseProblem(problem.dump());
  return p.ok() ? *p : Problem();
}

}  // namespace bench
}  // namespace tebvs

#endif  // TEBVS_BENCH_BENCH_PROBLEMS_H_
