// The teb_local_planner mapping table (core/teb_local_planner_table.h) against
// the registry and against TebConfig's field list kept in
// test/data/ros_params/teb_config_fields.txt: it fails when the table names a
// tebvs parameter the registry does not have, when a registry parameter of
// teb_local_planner's (its name is a TebConfig field) is not mapped from that
// field, or when the table's fields are not exactly TebConfig's.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "core/parameters.h"
#include "core/ros_params.h"

namespace tebvs {
namespace {

// "group.field" lines of the kept list, comments and blank lines skipped.
std::vector<std::string> KeptTebConfigFields() {
  std::ifstream in(std::string(TEBVS_SOURCE_DIR) +
                   "/test/data/ros_params/teb_config_fields.txt");
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    out.push_back(line);
  }
  return out;
}

TEST(TebMapping, CoversExactlyTebConfigsFields) {
  const std::vector<std::string> kept = KeptTebConfigFields();
  ASSERT_EQ(kept.size(), 118u);  // teb_local_planner 0.9.1's TebConfig
  std::vector<std::string> table;
  for (const TebMappingRow& r : TebLocalPlannerMapping()) {
    if (std::string(r.group) != "ros")
      table.push_back(std::string(r.group) + "." + r.field);
  }
  // Same fields in the header's order, each once.
  EXPECT_EQ(table, kept);
  EXPECT_EQ(std::set<std::string>(kept.begin(), kept.end()).size(),
            kept.size());
}

TEST(TebMapping, FieldNamesAreUnique) {
  std::set<std::string> seen;
  for (const TebMappingRow& r : TebLocalPlannerMapping())
    EXPECT_TRUE(seen.insert(r.field).second) << r.field;
}

TEST(TebMapping, NamesOnlyRegistryParameters) {
  for (const TebMappingRow& r : TebLocalPlannerMapping()) {
    const std::string tebvs = r.tebvs;
    switch (r.kind) {
      case TebMappingKind::kSame:
        EXPECT_EQ(tebvs, r.field) << "same meaning, same name";
        EXPECT_NE(FindParameter(tebvs), nullptr) << r.field << " -> " << tebvs;
        break;
      case TebMappingKind::kRenamed:
        EXPECT_NE(tebvs, r.field) << r.field << ": kSame, not kRenamed";
        EXPECT_NE(FindParameter(tebvs), nullptr) << r.field << " -> " << tebvs;
        EXPECT_STRNE(r.note, "") << r.field << ": say how it differs";
        break;
      case TebMappingKind::kFootprint:
        EXPECT_NE(FindChoice(tebvs), nullptr) << r.field << " -> " << tebvs;
        break;
      case TebMappingKind::kHomotopy:
        EXPECT_EQ(tebvs, "") << r.field;
        break;
      default:
        EXPECT_EQ(tebvs, "") << r.field;
        EXPECT_STRNE(r.note, "") << r.field << ": say why or what replaces it";
    }
  }
}

// A registry parameter of teb_local_planner's: its name is a TebConfig field
// (docs/parameters.md: defaults and meanings are teb_local_planner's unless
// the name is tebvs's own), or its doc says "teb_local_planner's NAME".
TEST(TebMapping, MapsEveryRegistryParameterOfTebLocalPlanner) {
  std::set<std::string> fields;
  for (const std::string& f : KeptTebConfigFields())
    fields.insert(f.substr(f.find('.') + 1));
  int checked = 0;
  for (const ParamInfo& p : Parameters()) {
    std::string teb_name;
    if (fields.count(p.name)) teb_name = p.name;
    const std::string doc = p.doc;
    const std::string marker = "teb_local_planner's ";
    if (size_t at = doc.find(marker); at != std::string::npos) {
      size_t end = at + marker.size();
      while (end < doc.size() && (std::isalnum(doc[end]) || doc[end] == '_'))
        ++end;
      teb_name = doc.substr(at + marker.size(), end - at - marker.size());
    }
    if (teb_name.empty()) continue;
    ++checked;
    const TebMappingRow* row = FindTebField(teb_name);
    ASSERT_NE(row, nullptr) << p.name << ": teb_local_planner's " << teb_name
                            << " is not in the table";
    EXPECT_TRUE(row->kind == TebMappingKind::kSame ||
                row->kind == TebMappingKind::kRenamed)
        << teb_name;
    EXPECT_EQ(std::string(row->tebvs), p.name) << teb_name;
  }
  EXPECT_GE(checked, 40);  // robot, trajectory, obstacles, optimization, goal
}

// Issue 20: every behaviour of teb_local_planner's is built, mapped or
// explained; none is left "not yet built".
TEST(TebMapping, NothingIsLeftNotYetBuilt) {
  for (const TebMappingRow& r : TebLocalPlannerMapping())
    EXPECT_NE(r.kind, TebMappingKind::kNotYetBuilt) << r.field;
}

TEST(TebMapping, KindNamesSayWhichIssue) {
  EXPECT_STREQ(TebMappingKindName(TebMappingKind::kNotYetBuilt),
               "not yet built (issue 20)");
  EXPECT_STREQ(TebMappingKindName(TebMappingKind::kHomotopy),
               "homotopy classes (issue 19)");
  ASSERT_NE(FindTebField("complete_global_plan"), nullptr);
  EXPECT_EQ(FindTebField("complete_global_plan")->kind, TebMappingKind::kSame);
  EXPECT_EQ(FindTebField("oscillation_recovery")->kind, TebMappingKind::kSame);
  EXPECT_EQ(FindTebField("free_goal_vel")->kind, TebMappingKind::kSame);
  EXPECT_EQ(FindTebField("odom_topic")->kind, TebMappingKind::kNotApplicable);
  EXPECT_STREQ(FindTebField("max_global_plan_lookahead_dist")->tebvs,
               "lookahead");
  EXPECT_EQ(FindTebField("min_vel_x"), nullptr);  // not teb_local_planner's
}

}  // namespace
}  // namespace tebvs
