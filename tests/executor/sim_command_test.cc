// `biimaps sim` and `biimaps sweep` end to end, in-process.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "tests/test_files.h"

namespace biimaps::cli {
namespace {

using ::biimaps::testing::ReadFile;

const std::string kPlan =
    std::string(BIIMAPS_SOURCE_DIR) + "/plans/mcm-4auv.xml";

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
    EXPECT_NE(r.out.find(line), std::string::npos) << line;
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
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  }
  EXPECT_EQ(r.out.front(), '{');
  const std::string timeline = ReadFile(log);
  EXPECT_NE(timeline.find("waiting at stoplight 'start'"), std::string::npos);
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
  EXPECT_NE(r.err.find("--leak wants VEHICLE@SECONDS"), std::string::npos);
  r = Cli({"sim", "/nonexistent/plan.xml"});
  EXPECT_EQ(r.code, kExitUsage);
  const std::string broken = Temp("broken.xml");
  std::ofstream(broken) << "<plan name=\"b\" format=\"1\"><goal name=\"M\">"
                           "<goal name=\"A\"/></goal></plan>";
  r = Cli({"sim", broken});
  EXPECT_EQ(r.code, kExitFindings);
  EXPECT_NE(r.err.find("has errors; not simulated"), std::string::npos);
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
      whole.rfind("system,vehicles,comm,trial,seed,time_s,t,r,m,x,efficiency\n",
                  0),
      0u);
  EXPECT_EQ(run({"--jobs", "3"}, Temp("jobs.csv")), whole);
  std::string joined;
  for (int i = 0; i < 3; ++i) {
    joined += run({"--shard", std::to_string(i) + "/3"}, Temp("shard.csv"));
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
  EXPECT_NE(chart.find("<polyline "), std::string::npos);
  r = Cli({"sweep", "--from", csv, "--plot", again});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(ReadFile(again).find("<polyline "), std::string::npos);
  r = Cli({"sweep", kPlan, "--shard", "3/3"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_EQ(r.err, "error: --shard wants I/N with 0 <= I < N, got '3/3'\n");
  for (const std::string& f : {csv, svg, again}) std::filesystem::remove(f);
}

}  // namespace
}  // namespace biimaps::cli
