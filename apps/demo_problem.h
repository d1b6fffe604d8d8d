// The embedded demo problem that `tebvs solve` plans when given no file: the
// paper's manoeuvre (start (2, 5) facing -x, goal (9, 5) facing +x: rotate,
// then drive) for a TurtleBot2-like differential-drive robot. Same as
// examples/paper_case.json.
#ifndef TEBVS_APPS_DEMO_PROBLEM_H_
#define TEBVS_APPS_DEMO_PROBLEM_H_

namespace tebvs::app {

inline constexpr const char* kDemoProblemName = "<embedded demo: paper case>";
inline constexpr const char* kDemoProblem = R"json({
  "start": {"x": 2.0, "y": 5.0, "theta": 3.141592653589793, "v": 0.0, "omega": 0.0},
  "goal": {"x": 9.0, "y": 5.0, "theta": 0.0},
  "robot": {
    "kinematics": "diff_drive",
    "footprint": {"type": "circle", "radius": 0.18},
    "max_vel_x": 0.5, "max_vel_x_backwards": 0.2, "max_vel_theta": 1.0,
    "acc_lim_x": 0.5, "acc_lim_theta": 1.0
  },
  "method": "teb"
})json";

}  // namespace tebvs::app

#endif  // TEBVS_APPS_DEMO_PROBLEM_H_
