// Problems the benchmarks share: ../shared's reference problems, BARN worlds
// (their scenario's problem with the global path as initial_path) and this
// repository's examples.
#ifndef TEBVS_BENCH_BENCH_PROBLEMS_H_
#define TEBVS_BENCH_BENCH_PROBLEMS_H_

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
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

// A straight 70 m drive (about 500 poses at dt_ref 0.3 s) among 1000 random
// point obstacles kept 0.8 m off the line: the time-budget case of issue 7.
inline Problem LargeProblem() {
  Problem p;
  p.config.robot.max_vel_x = 0.5;
  p.config.robot.max_vel_theta = 1.0;
  p.config.robot.acc_lim_x = 0.5;
  p.config.robot.acc_lim_theta = 1.0;
  p.config.trajectory.max_samples = 1000;
  p.start.pose = Pose2(0, 0, 0);
  p.goal.pose = Pose2(70, 0, 0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(0.0, 70.0), uy(-10.0, 10.0);
  while (p.obstacles.size() < 1000) {
    Obstacle o;
    o.position = {ux(rng), uy(rng)};
    if (std::abs(o.position.y) < 0.8) continue;
    p.obstacles.push_back(o);
  }
  return p;
}

}  // namespace bench
}  // namespace tebvs

#endif  // TEBVS_BENCH_BENCH_PROBLEMS_H_
