// SPDX-License-Identifier: Apache-2.0
// The simulator and the paper's properties, over many seeds.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "executor/goal_graph.h"
#include "executor/sim/random.h"
#include "executor/sim/simulation.h"
#include "executor/sim/survey.h"
#include "executor/sim/timeline.h"
#include "schema/plan_schema.h"
#include "tests/executor/test_plan.h"
#include "tests/test_files.h"
#include "tests/test_plans.h"

using ::testing::HasSubstr;

namespace biimaps::executor::sim {
namespace {

using ::biimaps::testing::ReadFile;

std::string Repo(const std::string& path) {
  return std::string(BIIMAPS_SOURCE_DIR) + "/" + path;
}

using ::biimaps::testing::Mcm;

RunResult RunSim(const Plan& plan, const SimConfig& c,
                 std::string* log = nullptr) {
  std::ostringstream out;
  StatusOr<RunResult> r = Simulate(plan, c, log ? &out : nullptr);
  EXPECT_TRUE(r.ok()) << r.status().message();
  if (log != nullptr) *log = out.str();
  return r.value_or(RunResult{});
}

SimConfig Config(System system, uint32_t vehicles, double comm, uint64_t seed) {
  SimConfig c;
  c.system = system;
  c.vehicles = vehicles;
  c.comm = comm;
  c.seed = seed;
  return c;
}

TEST(SimTest, AtFullCommsNoGoalIsAchievedTwiceAndNoneIsMissed) {
  for (System system : {System::kBiimaps, System::kBiimaps2x}) {
    for (uint32_t n = 2; n <= 4; ++n) {
      for (uint64_t seed = 1; seed <= 25; ++seed) {
        const RunResult r = RunSim(Mcm(), Config(system, n, 1.0, seed));
        SCOPED_TRACE(::testing::Message()
                     << SystemName(system) << " n=" << n << " seed=" << seed);
        EXPECT_FALSE(r.timed_out);
        EXPECT_EQ(r.redundant, 0u);
        EXPECT_EQ(r.achieved, r.goals);
        EXPECT_EQ(r.goals, 12 + r.mines_found);  // legs + one per found mine
      }
    }
  }
}

TEST(SimTest, TheMissionEndsWheneverThePlanCanComplete) {
  for (System system :
       {System::kBiimaps, System::kBiimaps2x, System::kStoplight}) {
    for (double comm : {0.9, 0.5, 0.2, 0.1}) {
      for (uint64_t seed = 1; seed <= 8; ++seed) {
        const RunResult r = RunSim(Mcm(), Config(system, 3, comm, seed));
        EXPECT_FALSE(r.timed_out)
            << SystemName(system) << " comm " << comm << " seed " << seed;
        EXPECT_EQ(r.channel.decode_failures, 0u);
        EXPECT_LE(r.channel.max_frame_bytes, kMaxFrameBytes);
      }
    }
  }
}

// Every example plan with a fleet, under every system: the mission ends,
// and at full comms BIIMAPS achieves every goal exactly once.
TEST(SimTest, EveryExamplePlanRunsToItsEnd) {
  for (const char* name :
       {"loch-earn", "minefield-crossing", "harbour-inspection", "mcm-4auv"}) {
    DiagnosticList sink;
    LoadResult loaded =
        schema::LoadPlan(Repo(std::string("plans/") + name + ".xml"), sink);
    ASSERT_TRUE(loaded.plan) << name;
    const Plan& plan = *loaded.plan;
    for (System system :
         {System::kBiimaps, System::kBiimaps2x, System::kStoplight}) {
      for (double comm : {1.0, 0.3}) {
        SimConfig c = Config(system, 0, comm, 4);
        c.mines = 2;
        if (std::string(name) == "harbour-inspection") {
          // Modules the simulator does not model: water clear, the CAD/CAC
          // classifies the hull after ten minutes.
          c.world.push_back({FindVariable(plan, "visibility"), 12});
          c.messages.push_back({"hull-clear", "cad-cac", 600});
        }
        const RunResult r = RunSim(plan, c);
        SCOPED_TRACE(::testing::Message()
                     << name << " " << SystemName(system) << " comm " << comm);
        EXPECT_FALSE(r.timed_out);
        if (system == System::kBiimaps && comm == 1.0) {
          EXPECT_EQ(r.achieved, r.goals);
          EXPECT_EQ(r.redundant, 0u);
        }
      }
    }
  }
}

TEST(SimTest, APlanThatCannotCompleteRunsToTheTimeLimit) {
  // Leg B needs a camera nobody has: the mission cannot complete.
  Plan plan = testing::ParseClean(
      "<plan name=\"stuck\" format=\"1\"><fleet>"
      "<vehicle name=\"A\" id=\"1\" speed=\"2\"/></fleet>"
      "<goal name=\"Mission\">" +
      testing::Waypoint("W", 20, 0) +
      "<goal name=\"B\"><operation><inspect><coordinate x=\"5\"/></inspect>"
      "</operation></goal></goal></plan>");
  SimConfig c = Config(System::kBiimaps, 1, 1.0, 1);
  c.max_time_s = 600;
  const RunResult r = RunSim(plan, c);
  EXPECT_TRUE(r.timed_out);
  EXPECT_EQ(r.time_s, 600);
  EXPECT_EQ(r.achieved, 1u);
  EXPECT_EQ(r.goals, 2u);
  EXPECT_DOUBLE_EQ(r.m(), 0.5);
  // Its time is only a lower bound: never scored as on time.
  const Scores none = Score(r, std::nullopt);
  EXPECT_FALSE(none.t);
  EXPECT_FALSE(none.efficiency);
  const Scores bounded = Score(r, 300.0);
  EXPECT_DOUBLE_EQ(*bounded.t, 0.5);  // expected / max_time
  EXPECT_DOUBLE_EQ(*bounded.efficiency, 25);
}

RunResult RunWithMessage(const Plan& plan, const std::string& type) {
  SimConfig c = Config(System::kBiimaps, 0, 1.0, 1);
  if (!type.empty()) c.messages.push_back({type, "", 0});
  return RunSim(plan, c);
}

TEST(SimTest, AGoalMetByAMessageIsAccomplished) {
  DiagnosticList sink;
  LoadResult loaded =
      schema::LoadPlan(Repo("plans/harbour-inspection.xml"), sink);
  ASSERT_TRUE(loaded.plan);
  SimConfig c = Config(System::kBiimaps, 0, 1.0, 1);
  c.world.push_back({FindVariable(*loaded.plan, "visibility"), 12});
  c.messages.push_back({"hull-clear", "cad-cac", 0});
  // Nobody loiters at Hull Check: the CAD/CAC's message met its condition.
  const RunResult r = RunSim(*loaded.plan, c);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.goals, 5u);  // 2 wall runs, the hull, 2 of the 3 bottles
  EXPECT_EQ(r.achieved, 5u);
  EXPECT_EQ(r.redundant, 0u);
  EXPECT_DOUBLE_EQ(r.m(), 1.0);
}

TEST(SimTest, AGroupMetByAMessageCountsAsOneGoal) {
  // Box is complete once "box-clear" arrives; nothing under it is needed.
  Plan plan = testing::ParseClean(
      "<plan name=\"msg\" format=\"1\"><fleet>"
      "<vehicle name=\"A\" id=\"1\" speed=\"2\"/></fleet>"
      "<goal name=\"Mission\">" +
      testing::Waypoint("W", 20, 0) +
      "<goal name=\"Box\"><condition><message type=\"box-clear\"/>"
      "</condition>" +
      testing::Waypoint("B1", 0, 40) + testing::Waypoint("B2", 0, 80) +
      "</goal></goal></plan>");
  const RunResult cleared = RunWithMessage(plan, "box-clear");
  EXPECT_FALSE(cleared.timed_out);
  EXPECT_EQ(cleared.goals, 2u);  // W, and Box as one
  EXPECT_EQ(cleared.achieved, 2u);
  EXPECT_EQ(cleared.redundant, 0u);
  const RunResult flown = RunWithMessage(plan, "");
  EXPECT_EQ(flown.goals, 3u);  // W, B1, B2
  EXPECT_EQ(flown.achieved, 3u);
}

TEST(SimTest, ASparseSurveyMissesMines) {
  DiagnosticList sink;
  LoadResult loaded =
      schema::LoadPlan(Repo("tests/data/executor/sparse-survey.xml"), sink);
  ASSERT_TRUE(loaded.plan);
  uint32_t mines = 0, found = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const RunResult r =
        RunSim(*loaded.plan, Config(System::kBiimaps, 0, 1, seed));
    EXPECT_FALSE(r.timed_out);
    EXPECT_EQ(r.achieved, r.goals);
    mines += r.mines;
    found += r.mines_found;
  }
  EXPECT_EQ(mines, 120u);
  EXPECT_GT(found, 0u);
  // The swaths cover under half of the area (less still after the nadir
  // gap and the fall-off); allow for the transits between legs.
  EXPECT_LT(found, mines / 2);
}

TEST(SimTest, DetectionIsNeverCertainOnTheMcmPlan) {
  uint32_t mines = 0, found = 0;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    const RunResult r = RunSim(Mcm(), Config(System::kBiimaps, 4, 1.0, seed));
    mines += r.mines;
    found += r.mines_found;
  }
  EXPECT_LT(found, mines);  // nadir gaps, fall-off and the plateau's 0.95
  EXPECT_GT(found, mines / 2);
}

TEST(SimTest, GoldenTimeline) {
  std::string log;
  const RunResult r = RunSim(Mcm(), Config(System::kBiimaps, 2, 0.5, 7), &log);
  const std::string path =
      Repo("tests/data/executor/mcm-2auv-comm50-seed7.log");
  if (std::getenv("BIIMAPS_UPDATE_GOLDEN") != nullptr) {
    std::ofstream(path, std::ios::binary) << log;
  }
  EXPECT_EQ(log, ReadFile(path));
  // The paper's Figure 11 vocabulary is all there.
  for (const char* words :
       {": executing Leg", ": finished Leg",
        "Got a status update from: ", "Predicting that REMUS 1 has completed",
        "will next do goal", "Rolling back: ", "discovered Target ["}) {
    EXPECT_THAT(log, HasSubstr(words)) << words;
  }
  EXPECT_FALSE(r.timed_out);
}

// The same run without the status-update lines is the golden timeline
// without them.
TEST(SimTest, StatusLinesCanBeLeftOut) {
  TimelineOptions options;
  options.status_lines = false;
  std::ostringstream out;
  ASSERT_TRUE(
      Simulate(Mcm(), Config(System::kBiimaps, 2, 0.5, 7), options, &out).ok());
  std::istringstream golden(
      ReadFile(Repo("tests/data/executor/mcm-2auv-comm50-seed7.log")));
  std::string expected, line;
  size_t dropped = 0;
  while (std::getline(golden, line)) {
    if (line.find("Got a status update from: ") != std::string::npos) {
      ++dropped;
      continue;
    }
    expected += line + "\n";
  }
  EXPECT_GT(dropped, 100u);
  EXPECT_EQ(out.str(), expected);
}

TEST(TimelineTest, StartTimesAndStamps) {
  EXPECT_EQ(ParseStartTime("1970-01-01T00:00:00"), 0);
  EXPECT_EQ(ParseStartTime("2008-10-02T12:32:41"), 1222950761);
  EXPECT_EQ(ParseStartTime("2008-02-29T00:00:00"), 1204243200);
  for (const char* bad :
       {"2009-02-29T00:00:00", "2008-13-01T00:00:00", "2008-10-02 12:32:41",
        "2008-10-02T24:00:00", "1969-12-31T23:59:59", "2008-10-2T12:32:41",
        "2008-10-02T12:32:41Z", ""}) {
    EXPECT_FALSE(ParseStartTime(bad)) << bad;
  }
  TimelineOptions o;
  EXPECT_EQ(TimelineStamp(o, 272.9), "[00:04:32]");
  EXPECT_EQ(TimelineStamp(o, 100 * 3600), "[100:00:00]");
  o.start_s = ParseStartTime("2008-12-31T23:59:30");
  EXPECT_EQ(TimelineStamp(o, 45), "[2009-01-01 00:00:15]");
}

TEST(TimelineTest, TextsWrapAtSpacesAndLongWordsAreCut) {
  EXPECT_EQ(WrapText("Predicting that REMUS 1 has completed Leg 1", 20),
            (std::vector<std::string>{"Predicting that", "REMUS 1 has",
                                      "completed Leg 1"}));
  EXPECT_EQ(WrapText("Target [326.1,188.3,5]", 10),
            (std::vector<std::string>{"Target", "[326.1,188", ".3,5]"}));
  // Code points, not bytes: "DELPHÍS" is seven wide.
  EXPECT_EQ(WrapText("DELPHÍS DELPHÍS", 7),
            (std::vector<std::string>{"DELPHÍS", "DELPHÍS"}));
  EXPECT_EQ(WrapText("ÍÍÍÍÍ", 2), (std::vector<std::string>{"ÍÍ", "ÍÍ", "Í"}));
  EXPECT_TRUE(WrapText("", 5).empty());
}

TEST(TimelineTest, ColumnsPutEachVehicleInItsOwn) {
  TimelineOptions o;
  o.format = TimelineFormat::kColumns;
  o.column_width = 12;
  std::ostringstream out;
  TimelineWriter w(o, {"REMUS", "Nessie III"}, 3600, out);
  w.Comment("# header");
  w.Event(1, 1, "finished Target [56.38,-4.27,5]");
  w.Event(2, 0, "executing Waypoint 8");
  EXPECT_EQ(out.str(),
            "# header\n"
            "Time       | REMUS        | Nessie III\n"
            "-----------+--------------+-------------\n"
            "[00:00:01] |              | finished\n"
            "           |              | Target\n"
            "           |              | [56.38,-4.27\n"
            "           |              | ,5]\n"
            "[00:00:02] | executing\n"
            "           | Waypoint 8\n");
}

TEST(SimTest, TheSameSeedGivesTheSameBytes) {
  for (System system : {System::kBiimaps2x, System::kStoplight}) {
    std::string a, b;
    RunSim(Mcm(), Config(system, 4, 0.3, 99), &a);
    RunSim(Mcm(), Config(system, 4, 0.3, 99), &b);
    EXPECT_EQ(a, b);
    std::string c;
    RunSim(Mcm(), Config(system, 4, 0.3, 100), &c);
    EXPECT_NE(a, c);
  }
}

TEST(SimTest, ACompiledPlanRunsExactlyLikeItsXml) {
  for (bool strip : {false, true}) {
    BinaryWriteResult bin = WriteBinaryPlan(Mcm(), {.strip_names = strip});
    ASSERT_TRUE(bin.ok()) << bin.status().message();
    DiagnosticList sink;
    std::optional<Plan> plan = ReadBinaryPlan(bin->bytes, "mcm.bpl", sink);
    ASSERT_TRUE(plan);
    std::string from_xml, from_bpl;
    const SimConfig c = Config(System::kBiimaps, 3, 0.4, 5);
    const RunResult a = RunSim(Mcm(), c, &from_xml);
    const RunResult b = RunSim(*plan, c, &from_bpl);
    EXPECT_EQ(a.time_s, b.time_s);
    EXPECT_EQ(a.achieved, b.achieved);
    EXPECT_EQ(a.rollbacks, b.rollbacks);
    EXPECT_EQ(a.channel.frames_received, b.channel.frames_received);
    if (!strip) {
      EXPECT_EQ(from_xml, from_bpl);  // names and all
    }
  }
}

TEST(SimTest, ALeakTakesOneVehicleOutAndBiimapsCoversItsWork) {
  SimConfig c = Config(System::kBiimaps, 3, 1.0, 3);
  c.leak = LeakEvent{0, 300};
  std::string log;
  const RunResult biimaps = RunSim(Mcm(), c, &log);
  EXPECT_THAT(log, HasSubstr("[00:05:00] REMUS 1: leak detected"));
  EXPECT_THAT(log, HasSubstr("REMUS 1: executing Leak"));
  EXPECT_EQ(biimaps.achieved, biimaps.goals);  // the others fly its legs
  c.system = System::kStoplight;
  const RunResult stoplight = RunSim(Mcm(), c);
  // Its script's legs are lost, and the inspector waits at its last
  // stoplight for them until the time limit.
  EXPECT_LT(stoplight.achieved, stoplight.goals);
  EXPECT_TRUE(stoplight.timed_out);
}

TEST(SimTest, ConfigurationErrorsAreReportedNotCrashed) {
  SimConfig c = Config(System::kBiimaps, 5, 1.0, 1);
  EXPECT_EQ(Simulate(Mcm(), c, nullptr).status().message(),
            "--vehicles must be 1..4 (the plan's fleet)");
  c.vehicles = 2;
  c.comm = 1.5;
  EXPECT_EQ(Simulate(Mcm(), c, nullptr).status().message(),
            "--comm must be in [0, 1]");
  Plan no_fleet =
      testing::ParseClean("<plan name=\"n\" format=\"1\"><goal name=\"M\">" +
                          testing::Waypoint("W", 1, 1) + "</goal></plan>");
  EXPECT_EQ(Simulate(no_fleet, SimConfig{}, nullptr).status().message(),
            "the plan has no fleet to simulate");
}

// The stoplight scripts are tested in stoplight_test.cc.

TEST(SurveyTest, MinesLieInTheOperatingAreaApartFromEachOther) {
  GoalGraph graph(Mcm());
  const std::vector<Segment> segments = SurveySegments(graph);
  ASSERT_EQ(segments.size(), 23u);  // 12 legs and the 11 turns between them
  const std::optional<Area> area = OperatingArea(segments);
  // The legs' lanes: the tracks' box, 550 x 500, and half the 50 m leg
  // spacing on either side across the legs (north-south), nothing beyond
  // the legs' ends.
  ASSERT_TRUE(area);
  EXPECT_NEAR(area->x0, -25, 1e-9);
  EXPECT_NEAR(area->y0, 0, 1e-9);
  EXPECT_NEAR(area->x1, 575, 1e-9);
  EXPECT_NEAR(area->y1, 500, 1e-9);
  bool outside_the_tracks_box = false;
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    Rng rng(seed, Stream::kMines);
    const std::vector<Vec3> mines = PlaceMines(segments, 6, 30, rng);
    ASSERT_EQ(mines.size(), 6u);
    for (size_t i = 0; i < mines.size(); ++i) {
      EXPECT_GE(mines[i].x, -25);
      EXPECT_LE(mines[i].x, 575);
      EXPECT_GE(mines[i].y, 0);
      EXPECT_LE(mines[i].y, 500);
      outside_the_tracks_box = outside_the_tracks_box || mines[i].x < 0 ||
                               mines[i].x > 550 || mines[i].y < 0 ||
                               mines[i].y > 500;
      EXPECT_EQ(mines[i].z, 5);
      for (size_t k = 0; k < i; ++k) {
        EXPECT_GE(HorizontalDistance(mines[i], mines[k]), 30);
      }
    }
  }
  EXPECT_TRUE(outside_the_tracks_box);
}

TEST(SurveyTest, TheSidescanCurveHasANadirGapAPlateauAndAFallOff) {
  const SidescanModel model;  // nadir 0.1 R, plateau to 0.7 R at 0.95
  EXPECT_EQ(DetectionProbability(model, 0, 40), 0);    // under the vehicle
  EXPECT_EQ(DetectionProbability(model, 3.9, 40), 0);  // still the gap
  EXPECT_EQ(DetectionProbability(model, 4, 40), 0.95);
  EXPECT_EQ(DetectionProbability(model, 20, 40), 0.95);
  EXPECT_EQ(DetectionProbability(model, -20, 40), 0.95);  // either side
  EXPECT_EQ(DetectionProbability(model, 28, 40), 0.95);
  EXPECT_NEAR(DetectionProbability(model, 34, 40), 0.475, 1e-12);  // halfway
  EXPECT_NEAR(DetectionProbability(model, 40, 40), 0, 1e-12);
  EXPECT_EQ(DetectionProbability(model, 40.1, 40), 0);
  EXPECT_EQ(DetectionProbability(model, 10, 0), 0);  // no sonar
  // Falling off: never rising between the plateau and the range.
  double last = 1;
  for (double x = 28; x <= 40; x += 0.5) {
    const double p = DetectionProbability(model, x, 40);
    EXPECT_LE(p, last);
    last = p;
  }
}

TEST(SimTest, ABadSidescanModelIsRefused) {
  SimConfig c = Config(System::kBiimaps, 2, 1.0, 1);
  c.sidescan.nadir_fraction = 0.8;  // beyond the plateau's end
  EXPECT_EQ(Simulate(Mcm(), c, nullptr).status().message(),
            "the sidescan model needs 0 <= nadir <= plateau end <= 1 and a "
            "probability in [0, 1]");
}

TEST(RandomTest, StreamsAreFixedAndIndependent) {
  Rng a(42, Stream::kChannel);
  Rng b(42, Stream::kChannel);
  Rng c(42, Stream::kMines);
  const double first = a.Uniform();
  EXPECT_EQ(first, b.Uniform());
  EXPECT_NE(first, c.Uniform());
  EXPECT_GE(first, 0);
  EXPECT_LT(first, 1);
  EXPECT_TRUE(a.Chance(1.0));
  EXPECT_FALSE(a.Chance(0.0));
  EXPECT_EQ(Mix64(0), 0xE220A8397B1DCDAFull);
}

}  // namespace
}  // namespace biimaps::executor::sim
