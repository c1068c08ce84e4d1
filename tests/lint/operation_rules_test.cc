// SPDX-License-Identifier: Apache-2.0
// Fleet and operation rules: BIM501-BIM504.
#include <gtest/gtest.h>

#include "tests/lint/lint_test_util.h"

namespace biimaps::lint {
namespace {

using testing::LintText;

constexpr std::string_view kFleet = R"(
  <fleet>
    <vehicle name="REMUS" id="1" speed="2.0" capabilities="sidescan"/>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"/>
  </fleet>)";

// `before` goes before the fleet (definitions), `after` after it
// (targets).
std::string PlanText(std::string_view goals, std::string_view after = "",
                     std::string_view before = "") {
  return fmt::format(
      "<plan name=\"P\" format=\"1\">{}{}{}\n  <goal name=\"Mission\">{}\n  "
      "</goal>\n</plan>",
      before, kFleet, after, goals);
}

TEST(OperationRulesTest, CapabilityNoVehicleHas) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Film"><operation><video/></operation></goal>
    <goal name="Probe"><operation><action type="probe" capability="probe"/></operation></goal>)"),
                     Code::kMissingCapability),
            "8:35: error: 'action' of 'Probe' needs capability 'probe', which "
            "no vehicle in the fleet has [BIM501]\n"
            "  help: add 'probe' to the capabilities of the vehicle that "
            "carries it, or change the operation\n");
}

TEST(OperationRulesTest, PayloadOfAnAncestorCombinesWithTheSubGoal) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Search">
      <operation><sidescan/></operation>
      <goal name="Look"><operation><inspect><coordinate x="1" y="2"/></inspect></operation></goal>
    </goal>)"),
                     Code::kMissingCapability),
            "9:36: error: no vehicle in the fleet has all of 'camera', "
            "'hover' and 'sidescan' that 'Look' needs [BIM501]\n"
            "  8:18: note: 'Search' runs 'sidescan' during its sub-goals\n"
            "  help: give one vehicle all of these capabilities, or split the "
            "work so that each goal needs what one vehicle has\n");
}

TEST(OperationRulesTest, TargetTemplateNeedsACapability) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Search"><operation><sidescan/></operation></goal>)",
                              R"(
  <targets><goal name="Target"><operation><action type="dispose" capability="rov"/></operation></goal></targets>)"),
                     Code::kMissingCapability),
            "6:43: error: 'action' of 'Target' needs capability 'rov', which "
            "no vehicle in the fleet has [BIM501]\n"
            "  help: add 'rov' to the capabilities of the vehicle that carries "
            "it, or change the operation\n");
}

TEST(OperationRulesTest, WithoutAFleetCapabilitiesAreNotChecked) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission"><operation><action type="probe" capability="probe"/></operation></goal>
</plan>)"),
            "");
}

TEST(OperationRulesTest, BadParameters) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Fast">
      <operation><waypoint><request><coordinate x="0" y="NaN"/><speed value="3"/></request>
        <tolerance><coordinate x="1" y="1" z="0"/><heading value="-5"/></tolerance></waypoint></operation>
    </goal>
    <goal name="Mow"><operation><lawnmower legs="3" leg-length="0"><origin x="0" y="0"/></lawnmower></operation></goal>
    <goal name="Wait"><operation><loiter duration="INF" radius="-1"/></operation></goal>)"),
                     Code::kBadOperationParameter),
            "8:37: error: coordinate y of 'Fast' must be a finite number, not "
            "nan [BIM502]\n"
            "  help: write a finite number\n"
            "8:64: error: speed 3 m/s of 'Fast' is above the fastest "
            "vehicle's 2 m/s [BIM502]\n"
            "  3:5: note: the fastest vehicle, 'REMUS', does 2 m/s\n"
            "  help: ask for at most 2 m/s, or add a faster vehicle\n"
            "9:20: error: position tolerance z of 'Fast' must be positive, "
            "not 0 [BIM502]\n"
            "  help: give a position tolerance z greater than 0\n"
            "9:51: error: heading tolerance of 'Fast' must be positive, not "
            "-5 [BIM502]\n"
            "  help: give a heading tolerance greater than 0\n"
            "11:33: error: leg-length of 'Mow' must be positive, not 0 "
            "[BIM502]\n"
            "  help: give a leg-length greater than 0\n"
            "11:33: error: spacing of 'Mow' must be positive with 3 legs, not "
            "0 [BIM502]\n"
            "  help: give the distance between legs in metres\n"
            "12:34: error: duration of 'Wait' must be a finite number, not inf "
            "[BIM502]\n"
            "  help: write a finite number\n"
            "12:34: error: radius of 'Wait' must be positive, not -1 "
            "[BIM502]\n"
            "  help: give a radius greater than 0\n");
}

TEST(OperationRulesTest, ParameterFromADefinitionNotesTheDefinition) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Go"><operation><waypoint><request><coordinate x="1"/><speed ref="stop"/></request></waypoint></operation></goal>)",
                              "", R"(
  <definitions><number name="stop" value="0"/></definitions>)"),
                     Code::kBadOperationParameter),
            "8:70: error: speed of 'Go' must be positive, not 0 [BIM502]\n"
            "  2:16: note: 'stop' is defined here\n"
            "  help: give a speed greater than 0\n");
}

TEST(OperationRulesTest, VehicleSpeedMustBePositive) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <fleet><vehicle name="Drifter" id="1" speed="0"/></fleet>
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>)"),
            "2:10: error: speed of vehicle 'Drifter' must be a positive "
            "number, not 0 [BIM502]\n"
            "  help: give the vehicle's cruise speed in m/s\n");
}

TEST(OperationRulesTest, MotionOperationOnANonLeafGoal) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Search">
      <operation><waypoint><request><coordinate x="5"/></request></waypoint></operation>
      <goal name="Leg"><operation><surface/></operation></goal>
    </goal>)"),
                     Code::kMotionOnNonLeaf),
            "8:18: warning: motion operation 'waypoint' on non-leaf goal "
            "'Search' [BIM503]\n"
            "  help: move the 'waypoint' into a sub-goal of its own; only "
            "payloads (sidescan, camera, video) run during sub-goals\n");
}

TEST(OperationRulesTest, TargetTemplateProblems) {
  EXPECT_EQ(
      LintText(PlanText(R"(
    <goal name="Search"><operation><sidescan/></operation></goal>
    <goal name="After Targets">
      <dependency ref="Target"/>
      <operation><inspect/></operation>
    </goal>
    <goal name="Go There">
      <operation><waypoint><request><coordinate ref="target"/></request></waypoint></operation>
    </goal>)",
                        R"(
  <targets><goal name="Target"><operation><inspect/></operation></goal></targets>)"),
               Code::kTargetTemplateProblem),
      "10:19: error: 'After Targets' refers to 'Target', a goal of the "
      "target template [BIM504]\n"
      "  6:12: note: 'Target' exists only as the copies made for each "
      "discovered target\n"
      "  help: refer to a static goal, such as the survey that discovers "
      "the targets\n"
      "11:18: error: 'inspect' of 'After Targets' has no coordinate, and "
      "only goals of the target template inspect a discovered target "
      "[BIM504]\n"
      "  6:3: note: the target template is here\n"
      "  help: give it a coordinate, or move 'After Targets' into "
      "<targets>\n"
      "14:37: error: 'Go There' uses the target's position, but it is "
      "not in the target template [BIM504]\n"
      "  6:3: note: the target template is here\n"
      "  help: give it a coordinate, or move 'Go There' into <targets>\n");
}

}  // namespace
}  // namespace biimaps::lint
