// SPDX-License-Identifier: Apache-2.0
// The rest of the hostile corpus (docs/security.md), beside
// frontend_hostile_test.cc: every numeric attribute given NaN, infinities,
// out-of-range doubles, integers beyond 64 bits and negative values;
// invalid UTF-8; a 20 MB attribute; 200,000 sibling goals. Each input gets
// its code (or passes when it is valid) in bounded time. The corpus through
// the real `biimaps` executable is tests/cli/hostile_cli_test.cc.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "compiler/xml_frontend.h"
#include "executor/sim/simulation.h"
#include "lint/linter.h"
#include "render/dot_writer.h"
#include "schema/plan_schema.h"
#include "tests/schema/schema_test_util.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;

namespace biimaps {
namespace {

namespace fs = std::filesystem;

// CPU seconds, generous for AddressSanitizer: an expansion or a quadratic
// walk takes far longer. CPU time, not wall time, because the machine
// running the tests is shared (a stalled network fetch is NetworkTest's).
constexpr double kQuickSeconds = 30.0;

double CpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

struct Checked {
  std::optional<Plan> plan;
  std::vector<Diagnostic> diagnostics;  // front end, then lint if clean
  bool errors = false;
  double seconds = 0;
};

// What `biimaps lint` does: the front end, then the linter on a plan
// without document or name errors.
Checked Check(std::string_view xml) {
  Checked checked;
  const double start = CpuSeconds();
  DiagnosticList list;
  checked.plan =
      ParsePlan(xml, "hostile.xml", schema::ValidatingOptions(), list);
  if (checked.plan && !list.HasErrors()) {
    (void)lint::Lint(*checked.plan, lint::LintOptions{}, list);
  }
  checked.seconds = CpuSeconds() - start;
  checked.diagnostics = list.Take();
  SortDiagnostics(checked.diagnostics);
  for (const Diagnostic& d : checked.diagnostics) {
    checked.errors = checked.errors || d.severity == Severity::kError;
  }
  return checked;
}

using testing::ReadFile;
using testing::SourcePath;
using testing::Summary;

// Every diagnostic carries its code and a real position.
void ExpectLocated(const std::vector<Diagnostic>& diagnostics,
                   const std::string& what) {
  for (const Diagnostic& d : diagnostics) {
    EXPECT_GE(d.loc.line, 1u) << what << ": " << d.message;
    EXPECT_GE(d.loc.column, 1u) << what << ": " << d.message;
    EXPECT_EQ(CodeName(d.code).rfind("BIM", 0), 0u) << what;
  }
}

// ------------------------------------------------ numeric attributes

// Every kind of numeric attribute the language has, each with a value of
// its own, in a plan that lints clean and simulates.
constexpr std::string_view kNumbers =
    R"(<plan name="Numbers" format="1" id-bits="16">
  <definitions>
    <number name="cruise" value="1.5"/>
    <coordinate name="home" x="-40" y="-41" z="0.5"/>
  </definitions>
  <world>
    <variable name="battery" type="number" min="0" max="100" initial="100" source="power"/>
  </world>
  <fleet>
    <vehicle name="A" id="1" speed="2.0" capabilities="sidescan camera hover" x="-30" y="-31" z="0.25"/>
  </fleet>
  <targets max-per-vehicle="16" priority="10">
    <goal name="Target"><operation><inspect duration="60"/></operation></goal>
  </targets>
  <goal name="Mission" id="0" priority="5">
    <goal name="Go" priority="6">
      <constraint><var name="battery" op="gt" value="20"/></constraint>
      <operation><waypoint mode="10"><request><coordinate x="10" y="20" z="3"/><heading value="90"/><speed value="1.25"/></request><tolerance><coordinate x="2" y="2.5" z="1"/><heading value="15"/></tolerance></waypoint></operation>
    </goal>
    <goal name="Mow"><operation><lawnmower legs="2" leg-length="100" spacing="30" heading="45"><origin x="0" y="1" z="5"/><speed value="1.75"/></lawnmower></operation></goal>
    <goal name="Hold"><operation><loiter duration="20" radius="7"><coordinate x="5" y="6" z="2"/></loiter></operation></goal>
    <goal name="Look"><operation><inspect duration="30"><coordinate x="8" y="9" z="4"/></inspect></operation></goal>
    <goal name="Scan"><operation><sidescan range="40"/></operation></goal>
    <goal name="Act"><operation><action type="sample" capability="hover" duration="12"><param name="depth" value="three"/></action></operation></goal>
    <goal name="Any"><condition><atleast n="1"><completed ref="Sub"/><completed ref="Sub2"/></atleast></condition>
      <goal name="Sub"><operation><waypoint><request><coordinate ref="home"/><speed ref="cruise"/></request></waypoint></operation></goal>
      <goal name="Sub2"><operation><surface/></operation></goal>
    </goal>
  </goal>
</plan>
)";

struct NumericSite {
  size_t value_begin = 0;  // offset of the value inside the quotes
  size_t value_end = 0;
  std::string attribute;
  std::string element;
  uint32_t line = 0;
};

std::vector<NumericSite> NumericSites() {
  std::vector<NumericSite> sites;
  const std::string text(kNumbers);
  const std::regex attribute(R"re(([\w-]+)="(-?[0-9.]+)")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), attribute);
       it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    NumericSite site;
    site.attribute = m[1];
    site.value_begin = static_cast<size_t>(m.position(2));
    site.value_end = site.value_begin + static_cast<size_t>(m.length(2));
    size_t open = text.rfind('<', site.value_begin);
    site.element =
        text.substr(open + 1, text.find_first_of(" />", open) - open - 1);
    site.line = static_cast<uint32_t>(
        std::count(text.begin(), text.begin() + static_cast<long>(open), '\n') +
        1);
    sites.push_back(site);
  }
  return sites;
}

std::string WithValue(const NumericSite& site, std::string_view value) {
  std::string xml(kNumbers);
  xml.replace(site.value_begin, site.value_end - site.value_begin, value);
  return xml;
}

// xs:integer and its restrictions; every other numeric attribute is an
// xs:double.
bool IsIntegerAttribute(const NumericSite& site) {
  static const std::set<std::string> kIntegers = {
      "format",          "id-bits", "id", "priority",
      "max-per-vehicle", "legs",    "n",  "mode"};
  return kIntegers.count(site.attribute) > 0;
}

// Where infinity means something: an unbounded range, and a constraint
// that always or never holds (the linter then judges the plan).
bool InfinityMeansSomething(const NumericSite& site) {
  return site.element == "variable" && site.attribute != "initial";
}

TEST(NumericAttributeTest, TheBasePlanIsCleanAndCoversEveryKind) {
  Checked checked = Check(kNumbers);
  EXPECT_EQ(Summary(checked.diagnostics), "");
  std::set<std::string> kinds;
  for (const NumericSite& site : NumericSites()) {
    kinds.insert(site.element + "@" + site.attribute);
  }
  // Coordinates (definitions, vehicles, operations, tolerances), speeds,
  // headings, durations, ranges, world bounds, constraint values, ids,
  // priorities, id-bits, format, max-per-vehicle, legs, n, mode.
  EXPECT_EQ(kinds.size(), 35u) << ::testing::PrintToString(kinds);
}

TEST(NumericAttributeTest, NotANumberIsAnErrorEverywhere) {
  for (const NumericSite& site : NumericSites()) {
    const std::string what = "line " + std::to_string(site.line) + " " +
                             site.element + "@" + site.attribute + "=\"NaN\"";
    Checked checked = Check(WithValue(site, "NaN"));
    EXPECT_TRUE(checked.errors) << what;
    ExpectLocated(checked.diagnostics, what);
    EXPECT_LT(checked.seconds, kQuickSeconds) << what;
  }
}

TEST(NumericAttributeTest, InfinitiesAreErrorsWhereAFiniteValueIsNeeded) {
  // 1e400 is a valid xs:double beyond the range of doubles: infinity, not
  // the attribute's default.
  for (std::string_view value : {"INF", "-INF", "1e400", "-1e400"}) {
    for (const NumericSite& site : NumericSites()) {
      const std::string what = "line " + std::to_string(site.line) + " " +
                               site.element + "@" + site.attribute + "=\"" +
                               std::string(value) + "\"";
      Checked checked = Check(WithValue(site, value));
      ExpectLocated(checked.diagnostics, what);
      EXPECT_LT(checked.seconds, kQuickSeconds) << what;
      if (InfinityMeansSomething(site)) continue;
      // battery > -INF always holds: a pointless constraint, not a wrong
      // one.
      if (site.element == "var" && value.front() == '-') continue;
      EXPECT_TRUE(checked.errors) << what << "\n"
                                  << Summary(checked.diagnostics);
    }
  }
}

TEST(NumericAttributeTest, IntegersBeyond64BitsAndNegativesAreRefused) {
  for (std::string_view value :
       {"18446744073709551616", "99999999999999999999999",
        "-99999999999999999999999", "-1"}) {
    for (const NumericSite& site : NumericSites()) {
      if (!IsIntegerAttribute(site)) continue;
      const std::string what = "line " + std::to_string(site.line) + " " +
                               site.element + "@" + site.attribute + "=\"" +
                               std::string(value) + "\"";
      Checked checked = Check(WithValue(site, value));
      ASSERT_FALSE(checked.diagnostics.empty()) << what;
      EXPECT_TRUE(checked.errors) << what;
      EXPECT_FALSE(checked.plan.has_value()) << what;
      const Code code = checked.diagnostics[0].code;
      EXPECT_TRUE(code == Code::kSchemaViolation ||
                  code == Code::kUnsupportedFormat)
          << what << "\n"
          << Summary(checked.diagnostics);
      ExpectLocated(checked.diagnostics, what);
    }
  }
}

// Huge finite doubles are legal; whatever the linter accepts goes through
// every later stage without a crash (the sanitizer build checks the float
// to integer conversions on the way): compile, decode, render, sim.
TEST(NumericAttributeTest, HugeFiniteValuesThatLintCleanCompileAndRun) {
  int clean = 0;
  for (std::string_view value :
       {"99999999999999999999999", "-99999999999999999999999", "1e-400",
        "4.9e-324", "1.7976931348623157e308"}) {
    for (const NumericSite& site : NumericSites()) {
      if (IsIntegerAttribute(site)) continue;
      const std::string what = site.element + "@" + site.attribute + "=\"" +
                               std::string(value) + "\"";
      Checked checked = Check(WithValue(site, value));
      ExpectLocated(checked.diagnostics, what);
      if (checked.errors) continue;
      ++clean;
      ASSERT_TRUE(checked.plan.has_value()) << what;
      BinaryWriteResult written = WriteBinaryPlan(*checked.plan, {});
      ASSERT_TRUE(written.ok()) << what << ": " << written.status().message();
      DiagnosticList list;
      std::optional<Plan> read =
          ReadBinaryPlan(written->bytes, "hostile.bpl", list);
      ASSERT_TRUE(read.has_value()) << what << "\n" << Summary(list.items());
      EXPECT_EQ(WriteBinaryPlan(*read, {})->bytes, written->bytes) << what;
      std::ostringstream dot;
      render::WriteDot(*read, render::RenderOptions{}, dot);
      EXPECT_FALSE(dot.str().empty()) << what;
      // And a simulated run (status frames quantise the huge positions),
      // as `biimaps sim PLAN --max-time 100` runs it.
      executor::sim::SimConfig config;
      config.vehicles = static_cast<uint32_t>(checked.plan->fleet.size());
      config.seed = 1;
      config.max_time_s = 100;
      const StatusOr<executor::sim::RunResult> run =
          executor::sim::Simulate(*checked.plan, config, nullptr);
      EXPECT_TRUE(run.ok()) << what << ": " << run.status().message();
    }
  }
  EXPECT_GT(clean, 0);
}

// The data files for the same: each fixes one error's exact text.
struct HostileFile {
  std::string_view path;
  std::string_view expected;  // Summary()
};

void PrintTo(const HostileFile& f, std::ostream* out) { *out << f.path; }

const HostileFile kFiles[] = {
    {"tests/data/hostile/nan-coordinate.xml",
     "5:5: BIM502: start position x of vehicle 'A' must be a finite number, "
     "not nan\n"
     "10:28: BIM502: coordinate y of 'Go' must be a finite number, not inf\n"
     "14:18: BIM502: duration of 'Hold' must be a finite number, not inf\n"},
    {"tests/data/hostile/integer-beyond-64-bits.xml",
     "3:1: BIM002: value '18446744073709551617' must be less than or equal to "
     "maxInclusive facet value '32'\n"
     "5:5: BIM002: value '340282366920938463463374607431768211456' must be "
     "less than or equal to maxInclusive facet value '4294967295'\n"
     "7:3: BIM002: value '99999999999999999999999' must be less than or "
     "equal to maxInclusive facet value '1000000'\n"
     "7:3: BIM002: value '-99999999999999999999999' must be greater than or "
     "equal to minInclusive facet value '1'\n"
     "11:3: BIM002: value '18446744073709551616' must be less than or equal "
     "to maxInclusive facet value '4294967295'\n"
     "11:3: BIM002: value '18446744073709551616' must be less than or equal "
     "to maxInclusive facet value '10'\n"
     "14:9: BIM002: value '99999999999999999999999' must be less than or "
     "equal to maxInclusive facet value '1000000'\n"},
    {"tests/data/hostile/format-beyond-64-bits.xml",
     "3:26: BIM005: unsupported plan format '18446744073709551617' (this "
     "biimaps reads format 1)\n"},
    {"tests/data/hostile/negative-ids.xml",
     "5:5: BIM002: value '-1' must be greater than or equal to minInclusive "
     "facet value '0'\n"
     "7:3: BIM002: value '-5' must be greater than or equal to minInclusive "
     "facet value '0'\n"},
    {"tests/data/hostile/two-roots.xml",
     "6:1: BIM001: comment or processing instruction expected\n"},
};

class HostileCorpusFileTest : public ::testing::TestWithParam<HostileFile> {};

TEST_P(HostileCorpusFileTest, RefusedWithItsCodeAtItsLocation) {
  Checked checked = Check(ReadFile(SourcePath(GetParam().path)));
  EXPECT_EQ(Summary(checked.diagnostics), GetParam().expected);
  EXPECT_LT(checked.seconds, kQuickSeconds);
}

std::string FileName(const ::testing::TestParamInfo<HostileFile>& info) {
  return testing::TestNameFromPath(info.param.path);
}

INSTANTIATE_TEST_SUITE_P(DataFiles, HostileCorpusFileTest,
                         ::testing::ValuesIn(kFiles), FileName);

// ------------------------------------------------------ invalid UTF-8

// Each is reported where the bad bytes are (xerces alone reports them where
// its decode buffer ends), with the bytes.
TEST(InvalidUtf8Test, EveryKindIsNotWellFormedWhereItIs) {
  const std::pair<std::string_view, std::string_view> kCases[] = {
      {"tests/data/hostile/invalid-utf8.xml",
       "3:18: BIM001: invalid UTF-8: 0xC3 0x28 does not encode a character\n"},
      {"tests/data/hostile/invalid-utf8-overlong.xml",
       "3:16: BIM001: invalid UTF-8: 0xC0 does not encode a character\n"},
      {"tests/data/hostile/invalid-utf8-surrogate.xml",
       "3:16: BIM001: invalid UTF-8: 0xED 0xA0 does not encode a character\n"},
      {"tests/data/hostile/invalid-utf8-truncated.xml",
       "5:6: BIM001: invalid UTF-8: 0xE2 0x82 does not encode a character\n"},
  };
  for (const auto& [path, expected] : kCases) {
    Checked checked = Check(ReadFile(SourcePath(path)));
    EXPECT_EQ(Summary(checked.diagnostics), expected) << path;
    EXPECT_FALSE(checked.plan.has_value()) << path;
    ExpectLocated(checked.diagnostics, std::string(path));
  }
}

// ------------------------------------------------ generated, large

TEST(LargeInputTest, TwentyMegabyteAttribute) {
  const std::string huge(20u << 20, 'a');
  // As a name: longer than a name may be (BIM004 at the attribute), and
  // the message does not quote it.
  Checked named = Check("<plan name=\"" + huge +
                        "\" format=\"1\"><goal name=\"M\"><operation>"
                        "<surface/></operation></goal></plan>");
  EXPECT_EQ(Summary(named.diagnostics),
            "1:7: BIM004: the length of 'name' (20971520 characters) exceeds "
            "the limit of 1024 characters\n");
  EXPECT_LT(named.seconds, kQuickSeconds);

  // As an action parameter, a string of any length: a valid plan.
  Checked param = Check(
      "<plan name=\"p\" format=\"1\"><goal name=\"M\"><operation>"
      "<action type=\"upload\"><param name=\"blob\" value=\"" +
      huge + "\"/></action></operation></goal></plan>");
  EXPECT_EQ(Summary(param.diagnostics), "");
  ASSERT_TRUE(param.plan.has_value());
  EXPECT_LT(param.seconds, kQuickSeconds);
}

TEST(LargeInputTest, TwoHundredThousandSiblingGoals) {
  const int goals = 200'000;
  std::string xml =
      "<plan name=\"wide\" format=\"1\" id-bits=\"20\">\n<goal name=\"M\">\n";
  for (int i = 0; i < goals; ++i) {
    xml += "<goal name=\"g" + std::to_string(i) +
           "\"><operation><surface/></operation></goal>\n";
  }
  xml += "</goal>\n</plan>\n";
  Checked checked = Check(xml);
  EXPECT_EQ(Summary(checked.diagnostics), "");
  ASSERT_TRUE(checked.plan.has_value());
  EXPECT_EQ(checked.plan->goals.size(), static_cast<size_t>(goals + 1));
  EXPECT_LT(checked.seconds, kQuickSeconds);

  // Beyond the default 16 id bits: BIM105, in the same bounded time.
  std::string narrow = xml;
  narrow.replace(narrow.find(" id-bits=\"20\""), 13, "");
  Checked refused = Check(narrow);
  ASSERT_FALSE(refused.diagnostics.empty());
  EXPECT_EQ(refused.diagnostics[0].code, Code::kIdSpaceExhausted);
  EXPECT_LT(refused.seconds, kQuickSeconds);
}

}  // namespace
}  // namespace biimaps
