// Plans one problem through the installed library's C++ API.
#include <tebvs/tebvs.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) return std::cerr << "usage: consumer PROBLEM.json\n", 2;
  tebvs::StatusOr<tebvs::Problem> problem = tebvs::LoadProblemFile(argv[1]);
  if (!problem.ok()) return std::cerr << problem.status().message() << "\n", 2;
  tebvs::Planner planner;
  tebvs::StatusOr<tebvs::Result> result = planner.Plan(*problem);
  if (!result.ok()) return std::cerr << result.status().message() << "\n", 1;
  std::cout << tebvs::PlanStatusName(result->status) << ": "
            << result->stats.poses << " poses, " << result->duration
            << " s, command v=" << result->command.v
            << " omega=" << result->command.omega << "\n";
  return 0;
}
