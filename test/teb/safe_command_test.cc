// Result::command is safe to send: zero with a reason unless the plan is
// usable.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/json_io.h"
#include "core/result.h"
#include "teb/command.h"

namespace tebvs {
namespace {

Result WithCommand(PlanStatus status, bool feasible, double v) {
  Result r;
  r.status = status;
  r.feasible = feasible;
  r.command = VelocityCommand(v, 0.0, 0.3);
  return r;
}

TEST(SafeCommand, AUsablePlanKeepsItsCommand) {
  for (PlanStatus s : {PlanStatus::kConverged, PlanStatus::kIterationLimit,
                       PlanStatus::kTimeLimit}) {
    Result r = WithCommand(s, true, 0.2);
    MakeCommandSafe(&r);
    EXPECT_TRUE(r.command.safe);
    EXPECT_EQ(r.command.v, 0.2);
    EXPECT_EQ(r.command.omega, 0.3);
    EXPECT_TRUE(r.command.reason.empty());
    EXPECT_EQ(r.band_command.v, 0.2);
  }
}

TEST(SafeCommand, FailedInfeasibleOrNotFiniteStops) {
  Result failed = WithCommand(PlanStatus::kFailed, true, 0.2);
  failed.message = "the band became non-finite";
  MakeCommandSafe(&failed);
  EXPECT_FALSE(failed.command.safe);
  EXPECT_EQ(failed.command.v, 0.0);
  EXPECT_EQ(failed.command.omega, 0.0);
  EXPECT_EQ(failed.command.reason,
            "the plan failed: the band became non-finite");
  EXPECT_EQ(failed.band_command.v, 0.2);

  Result infeasible = WithCommand(PlanStatus::kInfeasible, false, 0.15);
  MakeCommandSafe(&infeasible);
  EXPECT_FALSE(infeasible.command.safe);
  EXPECT_EQ(infeasible.command.v, 0.0);
  EXPECT_EQ(infeasible.command.reason, "the plan is infeasible");

  // A time-limited plan that was not checked whole: not feasible, not safe.
  Result unchecked = WithCommand(PlanStatus::kTimeLimit, false, 0.15);
  MakeCommandSafe(&unchecked);
  EXPECT_FALSE(unchecked.command.safe);

  Result nan = WithCommand(PlanStatus::kConverged, true,
                           std::numeric_limits<double>::quiet_NaN());
  MakeCommandSafe(&nan);
  EXPECT_FALSE(nan.command.safe);
  EXPECT_EQ(nan.command.v, 0.0);
  EXPECT_EQ(nan.command.reason, "the command is not finite");
}

TEST(SafeCommand, ResultJsonAddsSafeReasonAndTheBandCommand) {
  Result ok = WithCommand(PlanStatus::kConverged, true, 0.2);
  MakeCommandSafe(&ok);
  const std::string ok_json = ResultToJson(ok, -1);
  EXPECT_NE(ok_json.find("\"safe\":true"), std::string::npos) << ok_json;
  EXPECT_EQ(ok_json.find("band_command"), std::string::npos);
  Result bad = WithCommand(PlanStatus::kInfeasible, false, 0.15);
  MakeCommandSafe(&bad);
  const std::string bad_json = ResultToJson(bad, -1);
  EXPECT_NE(
      bad_json.find("\"safe\":false,\"reason\":\"the plan is infeasible\""),
      std::string::npos)
      << bad_json;
  EXPECT_NE(bad_json.find("\"band_command\":{\"v\":0.15"), std::string::npos)
      << bad_json;
}

}  // namespace
}  // namespace tebvs
