// The simulator and the paper's properties, over many seeds.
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
#include "schema/plan_schema.h"
#include "tests/executor/test_plan.h"
#include "tests/test_files.h"

namespace biimaps::executor::sim {
namespace {

using ::biimaps::testing::ReadFile;

std::string Repo(const std::string& path) {
  return std::string(BIIMAPS_SOURCE_DIR) + "/" + path;
}

const Plan& Mcm() {
  static const Plan plan = [] {
    DiagnosticList sink;
    LoadResult loaded = schema::LoadPlan(Repo("plans/mcm-4auv.xml"), sink);
    EXPECT_FALSE(sink.HasErrors());
    return loaded.plan.value_or(Plan{});
  }();
  return plan;
}

RunResult RunSim(const Plan& plan, const SimConfig& c,
                 std::string* log = nullptr) {
  std::ostringstream out;
  std::string error;
  std::optional<RunResult> r = Simulate(plan, c, log ? &out : nullptr, &error);
  EXPECT_TRUE(r) << error;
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
        EXPECT_EQ(r.mines_found, r.mines);
        EXPECT_EQ(r.goals, 12 + r.mines);  // legs + one target per mine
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
  Plan plan = testing::ParseOrFail(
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
    EXPECT_NE(log.find(words), std::string::npos) << words;
  }
  EXPECT_FALSE(r.timed_out);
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
    ASSERT_TRUE(bin.ok()) << bin.error;
    DiagnosticList sink;
    std::optional<Plan> plan = ReadBinaryPlan(bin.bytes, "mcm.bpl", sink);
    ASSERT_TRUE(plan);
    std::string from_xml, from_bpl;
    const SimConfig c = Config(System::kBiimaps, 3, 0.4, 5);
    const RunResult a = RunSim(Mcm(), c, &from_xml);
    const RunResult b = RunSim(*plan, c, &from_bpl);
    EXPECT_EQ(a.time_s, b.time_s);
    EXPECT_EQ(a.achieved, b.achieved);
    EXPECT_EQ(a.rollbacks, b.rollbacks);
    EXPECT_EQ(a.channel.frames_received, b.channel.frames_received);
    if (!strip) EXPECT_EQ(from_xml, from_bpl);  // names and all
  }
}

TEST(SimTest, ALeakTakesOneVehicleOutAndBiimapsCoversItsWork) {
  SimConfig c = Config(System::kBiimaps, 3, 1.0, 3);
  c.leak = LeakEvent{0, 300};
  std::string log;
  const RunResult biimaps = RunSim(Mcm(), c, &log);
  EXPECT_NE(log.find("[00:05:00] REMUS 1: leak detected"), std::string::npos);
  EXPECT_NE(log.find("REMUS 1: executing Leak"), std::string::npos);
  EXPECT_EQ(biimaps.achieved, biimaps.goals);  // the others fly its legs
  c.system = System::kStoplight;
  const RunResult stoplight = RunSim(Mcm(), c);
  // Its script's legs are lost, and the inspector waits at its last
  // stoplight for them until the time limit.
  EXPECT_LT(stoplight.achieved, stoplight.goals);
  EXPECT_TRUE(stoplight.timed_out);
}

TEST(SimTest, ConfigurationErrorsAreReportedNotCrashed) {
  std::string error;
  SimConfig c = Config(System::kBiimaps, 5, 1.0, 1);
  EXPECT_FALSE(Simulate(Mcm(), c, nullptr, &error));
  EXPECT_EQ(error, "--vehicles must be 1..4 (the plan's fleet)");
  c.vehicles = 2;
  c.comm = 1.5;
  EXPECT_FALSE(Simulate(Mcm(), c, nullptr, &error));
  EXPECT_EQ(error, "--comm must be in [0, 1]");
  Plan no_fleet =
      testing::ParseOrFail("<plan name=\"n\" format=\"1\"><goal name=\"M\">" +
                           testing::Waypoint("W", 1, 1) + "</goal></plan>");
  EXPECT_FALSE(Simulate(no_fleet, SimConfig{}, nullptr, &error));
  EXPECT_EQ(error, "the plan has no fleet to simulate");
}

// The stoplight scripts are tested in stoplight_test.cc.

TEST(SurveyTest, MinesLieInTheSurveyedAreaApartFromEachOther) {
  GoalGraph graph(Mcm());
  const std::vector<Segment> segments = SurveySegments(graph);
  ASSERT_EQ(segments.size(), 23u);  // 12 legs and the 11 turns between them
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    Rng rng(seed, Stream::kMines);
    const std::vector<Vec3> mines = PlaceMines(segments, 6, 30, rng);
    ASSERT_EQ(mines.size(), 6u);
    for (size_t i = 0; i < mines.size(); ++i) {
      EXPECT_GE(mines[i].x, 0);
      EXPECT_LE(mines[i].x, 550);
      EXPECT_GE(mines[i].y, 0);
      EXPECT_LE(mines[i].y, 500);
      EXPECT_EQ(mines[i].z, 5);
      for (size_t k = 0; k < i; ++k) {
        EXPECT_GE(HorizontalDistance(mines[i], mines[k]), 30);
      }
    }
  }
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
