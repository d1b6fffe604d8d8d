#include "core/options.h"

#include <gtest/gtest.h>

#include <set>

#include "core/parameters.h"

namespace tebvs {
namespace {

TEST(Parameters, NamesAreUniqueAndDefaultsAreValid) {
  std::set<std::string> names;
  const PlannerConfig defaults;
  for (const ParamInfo& p : Parameters()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_TRUE(CheckParameter(p, defaults).ok()) << p.name;
    EXPECT_NE(std::string(p.doc), "");
  }
  EXPECT_TRUE(ValidateConfig(defaults).ok());
  EXPECT_GE(names.size(), 50u);
}

TEST(Parameters, TebLocalPlannerDefaults) {
  const PlannerConfig c;
  EXPECT_EQ(FindParameter("max_vel_x")->Get(c), 0.4);
  EXPECT_EQ(FindParameter("weight_kinematics_nh")->Get(c), 1000.0);
  EXPECT_EQ(FindParameter("penalty_epsilon")->Get(c), 0.05);
  EXPECT_EQ(FindParameter("no_inner_iterations")->Get(c), 5.0);
  EXPECT_EQ(FindParameter("optimization", "weight_obstacle")->Get(c), 50.0);
  EXPECT_EQ(FindParameter("robot", "weight_obstacle"), nullptr);
  EXPECT_EQ(FindParameter("min_obstacle_dist")->Path(),
            "/obstacle_options/min_obstacle_dist");
}

TEST(Parameters, SetParameterChecksTypeAndRange) {
  PlannerConfig c;
  Status s =
      SetParameter(*FindParameter("max_vel_x"), -1, "/robot/max_vel_x", &c);
  EXPECT_EQ(s.message(), "/robot/max_vel_x: must be > 0, got -1");
  s = SetParameter(*FindParameter("max_samples"), 2.5, "--max_samples", &c);
  EXPECT_EQ(s.message(),
            "--max_samples: must be an integer >= 2 and <= 10000, got 2.5");
  EXPECT_TRUE(SetParameter(*FindParameter("max_samples"), 40, "x", &c).ok());
  EXPECT_EQ(c.trajectory.max_samples, 40);
  EXPECT_TRUE(SetParameter(*FindParameter("teb_autosize"), 0, "x", &c).ok());
  EXPECT_FALSE(c.trajectory.teb_autosize);
}

TEST(ValidateConfig, CrossFieldRules) {
  PlannerConfig c;
  c.trajectory.dt_hysteresis = 0.3;
  EXPECT_EQ(
      ValidateConfig(c).message(),
      "/trajectory/dt_hysteresis: must be < /trajectory/dt_ref (0.3), got 0.3");
  c = PlannerConfig();
  c.optimization.penalty_epsilon = 0.5;
  EXPECT_EQ(ValidateConfig(c).message(),
            "/optimization/penalty_epsilon: must be < /robot/max_vel_x (0.4), "
            "got 0.5");
  c = PlannerConfig();
  c.trajectory.min_samples = 600;
  EXPECT_EQ(ValidateConfig(c).message(),
            "/trajectory/min_samples: must be <= /trajectory/max_samples "
            "(500), got 600");
  c = PlannerConfig();
  c.robot.kinematics = Kinematics::kCarLike;
  EXPECT_EQ(
      ValidateConfig(c).message(),
      "/robot/min_turning_radius: must be > 0 for kinematics car_like, got 0");
  c = PlannerConfig();
  c.robot.kinematics = Kinematics::kOmni;
  EXPECT_EQ(ValidateConfig(c).message(),
            "/robot/max_vel_y: must be > 0 for kinematics omni, got 0");
  c = PlannerConfig();
  c.trajectory.dt_min = 0.25;
  EXPECT_EQ(
      ValidateConfig(c).message(),
      "/trajectory/dt_min: must be < dt_ref - dt_hysteresis (0.2), got 0.25");
  c = PlannerConfig();
  c.robot.footprint.type = FootprintSpec::Type::kPolygon;
  c.robot.footprint.vertices = {{0, 0}, {1, 0}};
  EXPECT_EQ(ValidateConfig(c).message(),
            "/robot/footprint/vertices: expected at least 3 vertices, got 2");
}

}  // namespace
}  // namespace tebvs

namespace tebvs {
namespace {

// One ToString / FromString pair beside each enum: every value round-trips,
// unknown names are refused.
TEST(EnumNames, RoundTripAndRefuseUnknown) {
  for (Kinematics k :
       {Kinematics::kDiffDrive, Kinematics::kCarLike, Kinematics::kOmni})
    EXPECT_EQ(KinematicsFromName(KinematicsName(k)), k);
  for (Method m : {Method::kTeb, Method::kTebVs})
    EXPECT_EQ(MethodFromName(MethodName(m)), m);
  for (int t = 0; t <= static_cast<int>(FootprintSpec::Type::kPolygon); ++t) {
    const auto type = static_cast<FootprintSpec::Type>(t);
    EXPECT_EQ(FootprintTypeFromName(FootprintTypeName(type)), type);
  }
  EXPECT_EQ(std::string(MethodName(Method::kTebVs)), "teb_vs");
  EXPECT_FALSE(MethodFromName("dwa").has_value());
  EXPECT_FALSE(KinematicsFromName("tank").has_value());
  EXPECT_FALSE(FootprintTypeFromName("").has_value());
}

}  // namespace
}  // namespace tebvs
