// SPDX-License-Identifier: Apache-2.0
// `biimaps sim` and `biimaps sweep` end to end, in-process.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;
using ::testing::Not;

namespace biimaps::cli {
namespace {

using ::biimaps::testing::ReadFile;

const std::string kPlan =
    std::string(BIIMAPS_SOURCE_DIR) + "/plans/mcm-4auv.xml";
const std::string kHarbour =
    std::string(BIIMAPS_SOURCE_DIR) + "/plans/harbour-inspection.xml";

struct Result {
  int code;
  std::string out;
  std::string err;
};

Result Cli(std::vector<std::string> args) {
  std::ostringstream out, err;
  Io io{out, err};
  const int code = RunCli(args, io);
  return {code, out.str(), err.str()};
}

std::string Temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("biimaps-sim-test-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

TEST(SimCommandTest, TextReportsTheScores) {
  Result r =
      Cli({"sim", kPlan, "--vehicles", "2", "--seed", "7", "--comm", "0.5"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind(
                "plan 'MCM four AUVs': biimaps, 2 vehicles, comm 0.50, seed 7\n"
                "time_s      ",
                0),
            0u);
  for (const char* line : {"\nt           ", "\nr           ", "\nm           ",
                           "\nx           ", "\nefficiency  "}) {
    EXPECT_THAT(r.out, HasSubstr(line)) << line;
  }
}

TEST(SimCommandTest, JsonHasTheMetricsAndTheLogIsWritten) {
  const std::string log = Temp("timeline.log");
  Result r =
      Cli({"sim", kPlan, "--system", "stoplight", "--vehicles", "3", "--comm",
           "0.8", "--seed", "3", "--format", "json", "--log", log});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* key :
       {"\"time_s\": ", "\"t\": ", "\"r\": ", "\"m\": ", "\"x\": ",
        "\"efficiency\": ", "\"system\": \"stoplight\""}) {
    EXPECT_THAT(r.out, HasSubstr(key)) << key;
  }
  EXPECT_EQ(r.out.front(), '{');
  const std::string timeline = ReadFile(log);
  EXPECT_THAT(timeline, HasSubstr("waiting at stoplight 'start'"));
  std::filesystem::remove(log);
}

TEST(SimCommandTest, RunsACompiledPlanToTheSameResult) {
  const std::string bpl = Temp("mcm.bpl");
  ASSERT_EQ(Cli({"compile", kPlan, "-o", bpl}).code, 0);
  Result xml = Cli(
      {"sim", kPlan, "--vehicles", "3", "--comm", "0.4", "--format", "json"});
  Result bin =
      Cli({"sim", bpl, "--vehicles", "3", "--comm", "0.4", "--format", "json"});
  ASSERT_EQ(bin.code, 0) << bin.err;
  EXPECT_EQ(bin.out, xml.out);
  std::filesystem::remove(bpl);
}

TEST(SimCommandTest, BadInputsAreRefusedWithAReason) {
  Result r = Cli({"sim", kPlan, "--vehicles", "9"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_EQ(r.err, "error: cannot simulate '" + kPlan +
                       "': --vehicles must be 1..4 (the plan's fleet)\n");
  r = Cli({"sim", kPlan, "--leak", "Nobody@10"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_THAT(r.err, HasSubstr("--leak wants VEHICLE@SECONDS"));
  r = Cli({"sim", "/nonexistent/plan.xml"});
  EXPECT_EQ(r.code, kExitUsage);
  const std::string broken = Temp("broken.xml");
  std::ofstream(broken) << "<plan name=\"b\" format=\"1\"><goal name=\"M\">"
                           "<goal name=\"A\"/></goal></plan>";
  r = Cli({"sim", broken});
  EXPECT_EQ(r.code, kExitFindings);
  EXPECT_THAT(r.err, HasSubstr("has errors; not simulated"));
  std::filesystem::remove(broken);
}

TEST(SweepCommandTest, ShardFilesConcatenateToTheWholeCsv) {
  const std::vector<std::string> common = {
      "sweep",      kPlan, "--systems", "biimaps,stoplight",
      "--vehicles", "2,3", "--comm",    "1.0,0.3",
      "--trials",   "2",   "--seed",    "5"};
  auto run = [&](std::vector<std::string> extra, const std::string& out) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"-o", out});
    Result r = Cli(args);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");  // no progress bar off a terminal
    return ReadFile(out);
  };
  const std::string whole = run({"--jobs", "1"}, Temp("whole.csv"));
  EXPECT_EQ(
      whole.rfind("system,vehicles,comm,trial,seed,time_s,timed_out,t,r,m,x,"
                  "efficiency\n",
                  0),
      0u);
  EXPECT_EQ(run({"--jobs", "3"}, Temp("jobs.csv")), whole);
  std::string joined;
  for (int i = 0; i < 3; ++i) {  // each after its part line
    const std::string part =
        run({"--shard", std::to_string(i) + "/3"}, Temp("shard.csv"));
    EXPECT_EQ(part.rfind("# biimaps sweep part ", 0), 0u);
    joined += part.substr(part.find('\n') + 1);
  }
  EXPECT_EQ(joined, whole);
  for (const char* f : {"whole.csv", "jobs.csv", "shard.csv"}) {
    std::filesystem::remove(Temp(f));
  }
}

TEST(SweepCommandTest, PlotsAChartAndReplotsFromCsv) {
  const std::string csv = Temp("plot.csv"), svg = Temp("plot.svg"),
                    again = Temp("again.svg");
  Result r = Cli({"sweep", kPlan, "--vehicles", "2", "--comm", "1.0,0.5",
                  "--trials", "2", "-o", csv, "--plot", svg});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string chart = ReadFile(svg);
  EXPECT_THAT(chart, HasSubstr("<polyline "));
  r = Cli({"sweep", "--from", csv, "--plot", again});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(ReadFile(again), HasSubstr("<polyline "));
  r = Cli({"sweep", kPlan, "--shard", "3/3"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_EQ(r.err, "error: --shard wants I/N with 0 <= I < N, got '3/3'\n");
  for (const std::string& f : {csv, svg, again}) std::filesystem::remove(f);
}

// The harbour plan's wall survey waits for visibility the simulator does
// not model: without --world every run hits the time limit.
TEST(SimCommandTest, ATimedOutRunIsNotScoredAsOnTime) {
  Result r = Cli({"sim", kHarbour, "--max-time", "600", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* key :
       {"\"timed_out\": true,", "\"expected_time_s\": null,", "\"t\": null,",
        "\"efficiency\": null,", "\"m\": 0.4,"}) {
    EXPECT_THAT(r.out, HasSubstr(key)) << key << "\n" << r.out;
  }
  r = Cli({"sim", kHarbour, "--max-time", "600"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out,
              HasSubstr("time_s      600.0 (time limit: the mission did not "
                        "end) (expected undefined"))
      << r.out;
  EXPECT_THAT(r.out, HasSubstr("\nt           undefined (no expected time"));
  EXPECT_THAT(r.out, HasSubstr("\nefficiency  undefined"));
  // The leak strands the stoplight inspector; biimaps, the reference,
  // finishes: t is bounded by expected / max_time.
  r = Cli({"sim", kPlan, "--system", "stoplight", "--vehicles", "3", "--seed",
           "3", "--leak", "0@300", "--max-time", "7200", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("\"timed_out\": true,"));
  const size_t at = r.out.find("\"t\": ");
  ASSERT_NE(at, std::string::npos);
  const double t = std::stod(r.out.substr(at + 5));
  EXPECT_GT(t, 0.2);
  EXPECT_LT(t, 0.5);  // about 2,000 s of 7,200
}

TEST(SimCommandTest, AGoalMetByAMessageIsAccomplished) {
  Result r = Cli({"sim", kHarbour, "--world", "visibility=12", "--message",
                  "hull-clear/cad-cac@0"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out,
              HasSubstr("\nm           1.0000 (5 of 5 goals achieved)\n"))
      << r.out;
  EXPECT_THAT(r.out,
              HasSubstr("\nr           1.0000 (5 of 5 achieved goals only "
                        "once)\n"));
}

TEST(SimCommandTest, GoldenColumnsTimeline) {
  const std::string log = Temp("columns.log");
  Result r = Cli({"sim", kPlan, "--vehicles", "2", "--comm", "0.5", "--seed",
                  "7", "--log", log, "--log-format", "columns", "--start",
                  "2008-10-02T12:32:41", "--no-status-lines"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string path = std::string(BIIMAPS_SOURCE_DIR) +
                           "/tests/data/executor/mcm-2auv-comm50-seed7.columns";
  const std::string got = ReadFile(log);
  if (std::getenv("BIIMAPS_UPDATE_GOLDEN") != nullptr) {
    std::ofstream(path, std::ios::binary) << got;
  }
  EXPECT_EQ(got, ReadFile(path));
  EXPECT_THAT(got, HasSubstr("\n[2008-10-02 12:32:41] | executing Leg 1\n"));
  EXPECT_THAT(got, Not(HasSubstr("Got a status update")));
  std::filesystem::remove(log);
}

TEST(SimCommandTest, TimelineOptionsAreChecked) {
  Result r =
      Cli({"sim", kPlan, "--log", "-", "--start", "2008-02-30T00:00:00"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_EQ(r.err,
            "error: --start wants a date and time YYYY-MM-DDTHH:MM:SS (1970 or "
            "later), got '2008-02-30T00:00:00'\n");
  r = Cli({"sim", kPlan, "--log-format", "columns"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_EQ(r.err,
            "error: --log-format, --start and --no-status-lines lay out the "
            "timeline: give --log FILE too\n");
  r = Cli({"sim", kPlan, "--log", "-", "--log-format", "table"});
  EXPECT_EQ(r.code, kExitUsage);
}

TEST(SweepCommandTest, WorldAndMessageApplyToEveryRun) {
  const std::vector<std::string> args = {"sweep",      kHarbour,
                                         "--systems",  "biimaps,stoplight",
                                         "--vehicles", "2",
                                         "--comm",     "1.0,0.5",
                                         "--trials",   "2",
                                         "--world",    "visibility=12",
                                         "--message",  "hull-clear/cad-cac@0"};
  Result r = Cli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  std::istringstream csv(r.out);
  std::string line;
  std::getline(csv, line);  // the header
  size_t rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    // timed_out 0, t defined, m 1: the message met Hull Check.
    EXPECT_THAT(line, HasSubstr(",0,")) << line;
    EXPECT_THAT(line, HasSubstr(",1.0000,1.0000,1.0000,")) << line;
  }
  EXPECT_EQ(rows, 8u);
  // The same parsing as sim's.
  r = Cli({"sweep", kHarbour, "--world", "clarity=3"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_EQ(r.err,
            "error: --world wants NAME=VALUE with a world variable of the "
            "plan, got 'clarity=3'\n");
  r = Cli({"sweep", kHarbour, "--message", "@5"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_EQ(r.err, "error: --message wants TYPE[/SOURCE]@SECONDS, got '@5'\n");
}

TEST(SweepCommandTest, TimedOutRunsAreReportedAndNotPlotted) {
  const std::string csv = Temp("late.csv"), svg = Temp("late.svg");
  Result r = Cli({"sweep", kHarbour, "--systems", "biimaps", "--vehicles", "2",
                  "--comm", "1.0,0.5", "--trials", "2", "--max-time", "900",
                  "-o", csv, "--plot", svg});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err,
            "note: 4 of 4 runs hit the time limit (900 s; timed_out = 1): "
            "their t and efficiency, where defined, are upper bounds\n"
            "note: no biimaps run at 100% comms with 2 vehicles finished: t "
            "and efficiency are undefined (empty) for 2 vehicles\n");
  const std::string rows = ReadFile(csv);
  EXPECT_THAT(rows, HasSubstr("\nbiimaps,2,1.00,1,"));
  EXPECT_THAT(rows, HasSubstr(",900.0,1,,1.0000,0.4000,1.0000,\n")) << rows;
  EXPECT_THAT(ReadFile(svg), Not(HasSubstr("<polyline ")));
  r = Cli({"sweep", "--from", csv, "--plot", svg});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "note: " + csv +
                       ": 4 rows have no efficiency (undefined) and are not "
                       "plotted\n");
  EXPECT_THAT(ReadFile(svg), Not(HasSubstr("<polyline ")));
  for (const std::string& f : {csv, svg}) std::filesystem::remove(f);
}

// Vehicle names may hold DEL and C1 characters (XML 1.0 allows them and
// the linter accepts them); the timeline and the text report escape them,
// in the log file as on stdout, and keep their line breaks.
TEST(SimCommandTest, ControlCharactersInNamesAreEscaped) {
  const std::string plan = Temp("controls.xml"), log = Temp("controls.log");
  std::ofstream(plan) << "<plan name=\"bell&#x85;\" format=\"1\"><fleet>"
                         "<vehicle name=\"V&#x7F;1\" id=\"1\" speed=\"2\"/>"
                         "</fleet><goal name=\"Go&#x9B;2J\"><operation>"
                         "<waypoint><request><coordinate x=\"10\" y=\"0\" "
                         "z=\"0\"/></request></waypoint></operation></goal>"
                         "</plan>";
  Result r = Cli({"sim", plan, "--log", log});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string timeline = ReadFile(log);
  EXPECT_THAT(timeline, HasSubstr("] V\\x7F1: executing Go\\u009B2J\n"))
      << timeline;
  r = Cli({"sim", plan, "--log", "-"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const std::string& text : {timeline, r.out}) {
    for (char c : text) {
      const auto b = static_cast<unsigned char>(c);
      EXPECT_TRUE(b == '\n' || (b >= 0x20 && b != 0x7F)) << int{b};
    }
    EXPECT_THAT(text, Not(HasSubstr("\xC2\x85")));
    EXPECT_THAT(text, Not(HasSubstr("\xC2\x9B")));
  }
  EXPECT_THAT(r.out, HasSubstr("bell\\u0085")) << r.out;
  for (const std::string& f : {plan, log}) std::filesystem::remove(f);
}

// --trust: sim, sweep, study and estimate run a binary only when one of
// the keys verifies its signature. The keys are the fixed test keys of
// tests/data/signed/README.md; the plans are compiled here from kPlan.
std::string KeyFile(const std::string& name) {
  return std::string(BIIMAPS_SOURCE_DIR) + "/tests/data/signed/" + name;
}

class SimTrustTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(Cli({"compile", kPlan, "-o", Temp("unsigned.bpl")}).code, 0);
    ASSERT_EQ(Cli({"compile", kPlan, "-o", Temp("signed.bpl"), "--sign",
                   KeyFile("fleet.key")})
                  .code,
              0);
    ASSERT_EQ(Cli({"compile", kPlan, "-o", Temp("other.bpl"), "--sign",
                   KeyFile("other.key")})
                  .code,
              0);
    std::string bytes = ReadFile(Temp("signed.bpl"));
    std::string changed = bytes;
    changed[40] = static_cast<char>(changed[40] ^ 0x01);
    std::ofstream(Temp("tampered.bpl"), std::ios::binary) << changed;
    std::ofstream(Temp("truncated.bpl"), std::ios::binary)
        << bytes.substr(0, bytes.size() - 1);
  }
  void TearDown() override {
    for (const char* name : {"unsigned.bpl", "signed.bpl", "other.bpl",
                             "tampered.bpl", "truncated.bpl"}) {
      std::filesystem::remove(Temp(name));
    }
  }
};

TEST_F(SimTrustTest, ASignedPlanByATrustedKeyRuns) {
  Result r = Cli({"sim", Temp("signed.bpl"), "--trust", KeyFile("other.pub"),
                  "--trust", KeyFile("fleet.pub")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("efficiency"));
  // The same run as the XML plan's.
  EXPECT_EQ(r.out, Cli({"sim", kPlan}).out);
  // Without --trust a binary runs signed or not.
  EXPECT_EQ(Cli({"sim", Temp("signed.bpl")}).code, 0);
  EXPECT_EQ(Cli({"sim", Temp("unsigned.bpl")}).code, 0);
}

TEST_F(SimTrustTest, UnsignedUntrustedAndChangedPlansAreRefused) {
  struct Case {
    std::string file;
    std::string code;
  };
  for (const Case& c : std::vector<Case>{{"unsigned.bpl", "[BIM605]"},
                                         {"other.bpl", "[BIM606]"},
                                         {"tampered.bpl", "[BIM607]"},
                                         {"truncated.bpl", "[BIM608]"}}) {
    Result r = Cli({"sim", Temp(c.file), "--trust", KeyFile("fleet.pub")});
    EXPECT_EQ(r.code, 1) << c.file;
    EXPECT_THAT(r.err, HasSubstr(c.code)) << c.file;
    EXPECT_THAT(r.err, HasSubstr("has errors; not simulated")) << c.file;
    EXPECT_TRUE(r.out.empty()) << c.file;
  }
}

TEST_F(SimTrustTest, SweepStudyAndEstimateRequireTheSignatureToo) {
  const std::vector<std::string> grid = {"--systems", "biimaps", "--vehicles",
                                         "2",         "--comm",  "1",
                                         "--trials",  "1"};
  for (const std::string command : {"sweep", "study", "estimate"}) {
    std::vector<std::string> args = {command, Temp("unsigned.bpl"), "--trust",
                                     KeyFile("fleet.pub")};
    if (command == "estimate") {
      args.insert(args.end(), {"--trials", "1"});
    } else {
      args.insert(args.end(), grid.begin(), grid.end());
    }
    Result r = Cli(args);
    EXPECT_EQ(r.code, 1) << command << r.err;
    EXPECT_THAT(r.err, HasSubstr("[BIM605]")) << command;
    args[1] = Temp("signed.bpl");
    r = Cli(args);
    EXPECT_EQ(r.code, 0) << command << r.err;
  }
}

TEST_F(SimTrustTest, AnXmlPlanOrABadKeyFileIsAUsageError) {
  Result r = Cli({"sim", kPlan, "--trust", KeyFile("fleet.pub")});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--trust needs a signed binary plan (.bpl)"));
  r = Cli({"sim", Temp("signed.bpl"), "--trust", KeyFile("fleet.key")});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("is not a public key file"));
  r = Cli({"sim", Temp("signed.bpl"), "--trust", KeyFile("none.pub")});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("cannot open"));
}

}  // namespace
}  // namespace biimaps::cli
