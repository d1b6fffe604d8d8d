// Shared pieces of the simulator tests.
#ifndef TEBVS_TEST_SIM_SIM_TEST_UTIL_H_
#define TEBVS_TEST_SIM_SIM_TEST_UTIL_H_

namespace tebvs::testing {

// A scenario's JSON up to its "simulation" value: a 0.2 m circle robot
// driving 2 m along x. Append a simulation object and "}".
inline constexpr const char* kScenarioHead =
    R"({"problem": {"start": {"x": 0, "y": 0, "theta": 0},
                    "goal": {"x": 2, "y": 0, "theta": 0},
                    "robot": {"footprint": {"type": "circle",
                                            "radius": 0.2}}},
        "simulation": )";

}  // namespace tebvs::testing

#endif  // TEBVS_TEST_SIM_SIM_TEST_UTIL_H_
