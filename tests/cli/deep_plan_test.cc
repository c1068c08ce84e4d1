// SPDX-License-Identifier: Apache-2.0
// A plan 100,000 goals deep through every stage after the front end: lint,
// the DOT writer, the binary encoder and decoder, the fingerprint, the XML
// writer (decompile) and a whole simulated run. None of them may recurse
// on depth (docs/limits.md): under AddressSanitizer's larger frames a
// recursive walk of this plan overflows the stack.
//
// The XML front end refuses nesting beyond 256, so the plan is parsed
// with that one limit raised; a binary plan has no depth limit of its own,
// which is how such a plan reaches `decompile` and `sim` for real.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "compiler/atomic_file.h"
#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/diagnostic.h"
#include "compiler/fingerprint.h"
#include "compiler/xml_frontend.h"
#include "compiler/xml_writer.h"
#include "lint/linter.h"
#include "render/dot_writer.h"
#include "schema/plan_schema.h"
#include "tests/cli/cli_test_util.h"
#include "tests/sanitizer/sanitized.h"

using ::testing::HasSubstr;

namespace biimaps::cli {
namespace {

namespace fs = std::filesystem;
using testing::RunBiimaps;

// xerces-c itself takes most of a minute to parse 100,000 nested elements
// under the sanitizers (its time grows faster than the depth; the front
// end stops at 256 normally): there a 25,000-deep plan, whose recursion
// would still overflow the stack with AddressSanitizer's frames.
constexpr int kDepth = biimaps::testing::kSanitized ? 25'000 : 100'000;

// Mission > g1 > g2 > ... > g(kDepth-1): the innermost goal is a waypoint 40 m
// from the one vehicle; every other goal completes with its only child.
std::string DeepPlanXml() {
  std::string xml =
      "<plan name=\"deep\" format=\"1\" id-bits=\"20\">\n"
      "<fleet><vehicle name=\"V\" id=\"1\" speed=\"2\"/></fleet>\n"
      "<goal name=\"Mission\">";
  for (int i = 1; i < kDepth; ++i) {
    xml += "<goal name=\"g" + std::to_string(i) + "\">";
  }
  xml +=
      "<operation><waypoint><request><coordinate x=\"40\" y=\"0\" "
      "z=\"0\"/></request></waypoint></operation>";
  for (int i = 1; i < kDepth; ++i) xml += "</goal>";
  return xml + "</goal>\n</plan>\n";
}

const Plan& DeepPlan() {
  static const Plan plan = [] {
    FrontEndOptions options = schema::ValidatingOptions();
    options.limits.max_depth = kDepth + 10;
    DiagnosticList list;
    std::optional<Plan> parsed =
        ParsePlan(DeepPlanXml(), "deep.xml", options, list);
    EXPECT_TRUE(list.items().empty()) << list.items()[0].message;
    return parsed.value_or(Plan{});
  }();
  return plan;
}

size_t Count(const std::string& text, std::string_view what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos;
       at = text.find(what, at + what.size())) {
    ++n;
  }
  return n;
}

void ParsesWithTheDepthLimitRaisedAndLintsClean() {
  const Plan& plan = DeepPlan();
  ASSERT_EQ(plan.goals.size(), static_cast<size_t>(kDepth));
  EXPECT_EQ(plan.goals.back().depth, static_cast<uint32_t>(kDepth - 1));
  DiagnosticList findings;
  (void)lint::Lint(plan, {}, findings);
  EXPECT_TRUE(findings.items().empty()) << findings.items()[0].message;
}

void RendersToDot() {
  std::ostringstream dot;
  render::WriteDot(DeepPlan(), render::RenderOptions{}, dot);
  const std::string text = dot.str();
  EXPECT_THAT(text, HasSubstr("g" + std::to_string(kDepth - 1)));
  EXPECT_GE(Count(text, "->"), static_cast<size_t>(kDepth - 1));
}

void CompilesDecompilesAndRoundTrips() {
  const Plan& plan = DeepPlan();
  BinaryWriteResult written = WriteBinaryPlan(plan, {});
  ASSERT_TRUE(written.ok()) << written.status().message();
  EXPECT_EQ(written->fingerprint, PlanFingerprint(plan));
  DiagnosticList list;
  std::optional<Plan> read = ReadBinaryPlan(written->bytes, "deep.bpl", list);
  ASSERT_TRUE(read.has_value()) << list.items()[0].message;
  EXPECT_EQ(read->goals.size(), plan.goals.size());
  EXPECT_EQ(PlanFingerprint(*read), written->fingerprint);
  EXPECT_EQ(WriteBinaryPlan(*read, {})->bytes, written->bytes);
  const std::string xml = WritePlanXml(*read);
  EXPECT_EQ(Count(xml, "<goal "), static_cast<size_t>(kDepth));
  EXPECT_EQ(Count(xml, "</goal>"), static_cast<size_t>(kDepth));
  // Linear in the depth: indentation stops growing at 64 levels (two
  // lines per goal, at most 128 spaces each; it once made 100,000 levels
  // 10 GB of spaces).
  EXPECT_LT(xml.size(), static_cast<size_t>(kDepth) * 400);
}

// The same through the commands: a deep .bpl decompiles (and the front
// end then refuses the deep XML with BIM004, never crashes) and simulates
// to completion.
void DecompileWritesTheDeepXmlAndLintRefusesIt(const fs::path& dir,
                                               const std::string& bpl) {
  const std::string xml = (dir / "deep.xml").string();
  testing::CliRun run = RunBiimaps({"decompile", bpl, "-o", xml});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_GT(fs::file_size(xml), static_cast<uintmax_t>(kDepth) * 10);
  run = RunBiimaps({"lint", xml});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.out,
              HasSubstr("element nesting depth exceeds the limit of 256 "
                        "[BIM004]"))
      << run.out << run.err;
}

void SimulatesToCompletion(const std::string& bpl) {
  testing::CliRun run =
      RunBiimaps({"sim", bpl, "--format", "json", "--max-time", "600"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("\"timed_out\": false")) << run.out;
  std::smatch goals;
  std::smatch achieved;
  ASSERT_TRUE(
      std::regex_search(run.out, goals, std::regex("\"goals\": (\\d+)")));
  ASSERT_TRUE(
      std::regex_search(run.out, achieved, std::regex("\"achieved\": (\\d+)")));
  EXPECT_EQ(goals[1], achieved[1]) << run.out;
}

// One test, so the deep document is parsed once (xerces-c takes seconds
// over it): each stage in turn.
TEST(DeepPlanTest, EveryStageAfterTheFrontEnd) {
  {
    SCOPED_TRACE("lint");
    ParsesWithTheDepthLimitRaisedAndLintsClean();
  }
  {
    SCOPED_TRACE("render");
    RendersToDot();
  }
  {
    SCOPED_TRACE("compile and decompile");
    CompilesDecompilesAndRoundTrips();
  }
  const fs::path dir = fs::temp_directory_path() /
                       ("biimaps-deep-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  BinaryWriteResult written = WriteBinaryPlan(DeepPlan(), {});
  ASSERT_TRUE(written.ok()) << written.status().message();
  const std::string bpl = (dir / "deep.bpl").string();
  ASSERT_TRUE(WriteFileAtomically(bpl, written->bytes).ok());
  {
    SCOPED_TRACE("biimaps decompile, lint");
    DecompileWritesTheDeepXmlAndLintRefusesIt(dir, bpl);
  }
  {
    SCOPED_TRACE("biimaps sim");
    SimulatesToCompletion(bpl);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace biimaps::cli
