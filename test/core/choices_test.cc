// The name options (core/option_table.h, TEBVS_CHOICE_OPTIONS): one row each,
// read from the problem file with every allowed value, refused with the exact
// message otherwise.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "core/families.h"
#include "core/json_io.h"
#include "core/parameters.h"

namespace tebvs {
namespace {

using Names = std::vector<std::string>;

TEST(Choices, EachNameOptionIsOneRowWithItsValuesAndDefault) {
  struct Row {
    const char* name;
    const char* path;
    Names values;
    const char* default_text;
    bool flag;
  };
  const std::vector<Row> rows = {
      {"method", "/method", {"teb", "teb_vs"}, "teb", true},
      {"kinematics",
       "/robot/kinematics",
       {"diff_drive", "car_like", "omni"},
       "diff_drive",
       true},
      {"footprint_type",
       "/robot/footprint/type",
       {"point", "circle", "two_circles", "line", "polygon"},
       "point",
       false},
      {"prefer_rotdir",
       "/optimization/prefer_rotdir",
       {"none", "left", "right"},
       "none",
       true},
      {"admm_preset", "/admm/preset", {"paper"}, "none", true},
      {"admm_split", "/admm/split", FamilyNames(), "none", true}};
  ASSERT_EQ(Choices().size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const ChoiceInfo& c = Choices()[i];
    EXPECT_EQ(std::string(c.name), rows[i].name);
    EXPECT_EQ(std::string(c.path), rows[i].path);
    EXPECT_EQ(c.values, rows[i].values) << c.name;
    EXPECT_EQ(c.DefaultText(), rows[i].default_text) << c.name;
    EXPECT_EQ(c.has_flag, rows[i].flag) << c.name;
    EXPECT_EQ(FindChoice(rows[i].name), &c);
  }
  EXPECT_EQ(FamilyNames().size(), static_cast<size_t>(kNumFamilies));
  EXPECT_EQ(FindChoice("max_vel_x"), nullptr);
  EXPECT_EQ(FindChoice("kinematics")->Section(), "robot");
  EXPECT_EQ(FindChoice("method")->Section(), "problem");
  EXPECT_EQ(FindChoice("method")->RangeText(), "teb or teb_vs");
  EXPECT_EQ(FindChoice("kinematics")->ExpectedText(true),
            "one of \"diff_drive\", \"car_like\", \"omni\"");
}

// A minimal problem with `robot` and `extra` (more root keys) spliced in.
std::string ProblemText(const std::string& robot, const std::string& extra) {
  return R"({"start": {"x": 0, "y": 0, "theta": 0},
             "goal": {"x": 1, "y": 0, "theta": 0}, "robot": {)" +
         robot + "}" + (extra.empty() ? "" : ", " + extra) + "}";
}

TEST(ChoiceReader, AcceptsEveryAllowedValue) {
  for (const std::string& m : FindChoice("method")->values) {
    StatusOr<Problem> p =
        ParseProblem(ProblemText("", "\"method\": \"" + m + "\""));
    ASSERT_TRUE(p.ok()) << p.status().message();
    EXPECT_EQ(MethodName(p->method), m);
  }
  // Each drive with the limit it needs.
  const std::map<std::string, std::string> needs = {
      {"diff_drive", ""},
      {"car_like", ", \"min_turning_radius\": 0.5"},
      {"omni", ", \"max_vel_y\": 0.3"}};
  for (const std::string& k : FindChoice("kinematics")->values) {
    StatusOr<Problem> p = ParseProblem(
        ProblemText("\"kinematics\": \"" + k + "\"" + needs.at(k), ""));
    ASSERT_TRUE(p.ok()) << p.status().message();
    EXPECT_EQ(KinematicsName(p->config.robot.kinematics), k);
    EXPECT_EQ(FindChoice("kinematics")->get(*p), Names{k});
  }
  const std::map<std::string, std::string> shapes = {
      {"point", ""},
      {"circle", ", \"radius\": 0.2"},
      {"two_circles",
       ", \"front_offset\": 0.2, \"front_radius\": 0.2, \"rear_offset\": "
       "-0.2, \"rear_radius\": 0.2"},
      {"line", ", \"start\": [-0.2, 0], \"end\": [0.2, 0]"},
      {"polygon", ", \"vertices\": [[0.2, 0.1], [-0.2, 0.1], [-0.2, -0.1]]"}};
  for (const std::string& t : FindChoice("footprint_type")->values) {
    StatusOr<Problem> p = ParseProblem(ProblemText(
        "\"footprint\": {\"type\": \"" + t + "\"" + shapes.at(t) + "}", ""));
    ASSERT_TRUE(p.ok()) << t << ": " << p.status().message();
    EXPECT_EQ(FootprintTypeName(p->config.robot.footprint.type), t);
  }
  StatusOr<Problem> paper =
      ParseProblem(ProblemText("", R"("admm": {"preset": "paper"})"));
  ASSERT_TRUE(paper.ok()) << paper.status().message();
  EXPECT_EQ(paper->config.admm.preset, "paper");
  // Every family, in one list.
  std::string all;
  for (const std::string& f : FamilyNames())
    all += (all.empty() ? "\"" : ", \"") + f + "\"";
  StatusOr<Problem> split =
      ParseProblem(ProblemText("", "\"admm\": {\"split\": [" + all + "]}"));
  ASSERT_TRUE(split.ok()) << split.status().message();
  EXPECT_EQ(split->config.admm.split, FamilyNames());
  EXPECT_EQ(FindChoice("admm_split")->get(*split), FamilyNames());
}

TEST(ChoiceReader, RefusesOtherValuesWithTheirPathAndTheAllowedNames) {
  const std::pair<std::string, std::string> cases[] = {
      {ProblemText("", R"("method": "dwa")"),
       "/method: expected \"teb\" or \"teb_vs\", got string \"dwa\""},
      {ProblemText(R"("kinematics": "tank")", ""),
       "/robot/kinematics: expected one of \"diff_drive\", \"car_like\", "
       "\"omni\", got string \"tank\""},
      {ProblemText(R"("kinematics": 3)", ""),
       "/robot/kinematics: expected a string, got 3"},
      {ProblemText(R"("footprint": {"type": "square"})", ""),
       "/robot/footprint/type: expected one of \"point\", \"circle\", "
       "\"two_circles\", \"line\", \"polygon\", got string \"square\""},
      {ProblemText("", R"("admm": {"preset": "fast"})"),
       "/admm/preset: expected \"paper\", got string \"fast\""},
      {ProblemText("", R"("admm": {"preset": ""})"),
       "/admm/preset: expected \"paper\", got string \"\""},
      {ProblemText("", R"("admm": {"split": ["velocity", "speed"]})"),
       "/admm/split/1: expected a constraint family (velocity, "
       "angular_velocity, acceleration, angular_acceleration, clearance, "
       "dynamic_clearance, turning_radius, forward_drive, kinematics), got "
       "string \"speed\""},
      {ProblemText("", R"("admm": {"split": "velocity"})"),
       "/admm/split: expected an array of constraint family names, got "
       "string \"velocity\""},
  };
  for (const auto& [text, message] : cases) {
    StatusOr<Problem> p = ParseProblem(text);
    ASSERT_FALSE(p.ok()) << text;
    EXPECT_EQ(p.status().message(), message);
  }
}

}  // namespace
}  // namespace tebvs
