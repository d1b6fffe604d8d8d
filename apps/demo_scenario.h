// The embedded scenario that `tebvs simulate` runs when given no file: the
// paper's experiment, the same text as examples/paper_experiment.json (a test
// compares them).
#ifndef TEBVS_APPS_DEMO_SCENARIO_H_
#define TEBVS_APPS_DEMO_SCENARIO_H_

namespace tebvs::app {

inline constexpr const char* kDemoScenarioName =
    "<embedded scenario: paper experiment>";
inline constexpr const char* kDemoScenario = R"json({
  "name": "paper_experiment",
  "description": "The TEB-VS paper's experiment: a TurtleBot2-like robot in a walled 11 m x 10 m room turns from facing -x at (2, 5) to drive to (9, 5) facing +x; a few obstacles away from the straight line; noise on the executed velocity and on the measured pose, 0.1 s actuator lag.",
  "source": "tebvs; after Section V of ../shared/reference/teb-vs-paper.tex",
  "problem": {
    "start": {"x": 2.0, "y": 5.0, "theta": 3.141592653589793},
    "goal": {"x": 9.0, "y": 5.0, "theta": 0.0},
    "robot": {
      "kinematics": "diff_drive",
      "footprint": {"type": "circle", "radius": 0.18},
      "max_vel_x": 0.5, "max_vel_x_backwards": 0.2, "max_vel_theta": 1.0,
      "acc_lim_x": 0.5, "acc_lim_theta": 1.0
    },
    "obstacles": [
      {"type": "polygon", "vertices": [[0.0, 0.0], [11.0, 0.0], [11.0, 0.2], [0.0, 0.2]]},
      {"type": "polygon", "vertices": [[0.0, 9.8], [11.0, 9.8], [11.0, 10.0], [0.0, 10.0]]},
      {"type": "polygon", "vertices": [[0.0, 0.2], [0.2, 0.2], [0.2, 9.8], [0.0, 9.8]]},
      {"type": "polygon", "vertices": [[10.8, 0.2], [11.0, 0.2], [11.0, 9.8], [10.8, 9.8]]},
      {"type": "circle", "center": [4.0, 7.6], "radius": 0.4},
      {"type": "circle", "center": [6.5, 2.4], "radius": 0.5},
      {"type": "polygon", "vertices": [[7.5, 7.2], [8.5, 7.2], [8.5, 8.2], [7.5, 8.2]]},
      {"type": "segment", "start": [3.0, 2.0], "end": [4.5, 2.0]}
    ],
    "obstacle_options": {"min_obstacle_dist": 0.3, "inflation_dist": 0.6}
  },
  "global_path": [[2.0, 5.0], [5.5, 5.0], [9.0, 5.0]],
  "simulation": {"control_period": 0.1, "max_time": 60.0, "xy_goal_tolerance": 0.1,
                 "yaw_goal_tolerance": 0.1, "seed": 1, "lookahead": 3.0,
                 "noise": {"v_std": 0.01, "omega_std": 0.02, "pose_std": 0.005},
                 "actuator_time_constant": 0.1},
  "planners": ["dwa", "teb", "teb_vs"]
}
)json";

}  // namespace tebvs::app

#endif  // TEBVS_APPS_DEMO_SCENARIO_H_
