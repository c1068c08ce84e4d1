// SPDX-License-Identifier: Apache-2.0
// `biimaps lint` and `biimaps compile` on plans big enough for the front
// end to validate on a second thread while the plan is built and linted
// (LoadPlanFileThen, at 1 MiB and up): clean, with a name error, a lint
// error, schema errors early and late, and a document cut short. Each
// must report exactly what the one validating parse and the linter report
// in-process, exit as they would, and `compile` must write the reference
// encoding or nothing at all.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "compiler/binary_writer.h"
#include "compiler/diagnostic.h"
#include "compiler/xml_frontend.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"
#include "tests/cli/cli_test_util.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;
using ::testing::Not;

namespace biimaps::cli {
namespace {

namespace fs = std::filesystem;
using ::biimaps::testing::ReadFile;
using testing::RunBiimaps;

constexpr int kLeaves = 6000;

// A mission of kLeaves waypoint leaves in groups of 50, each leaf after
// the one before it in its group.
std::string BigPlanXml() {
  std::string xml =
      "<plan name=\"big\" format=\"1\" id-bits=\"16\">\n"
      "  <fleet>\n"
      "    <vehicle name=\"V\" id=\"1\" speed=\"2\"/>\n"
      "  </fleet>\n"
      "  <goal name=\"Mission\">\n";
  for (int i = 0; i < kLeaves; ++i) {
    const std::string name = "leaf-" + std::to_string(i);
    if (i % 50 == 0) {
      xml += "    <goal name=\"group-" + std::to_string(i / 50) + "\">\n";
    }
    xml += "      <goal name=\"" + name + "\">\n";
    if (i % 50 != 0) {
      xml +=
          "        <dependency ref=\"leaf-" + std::to_string(i - 1) + "\"/>\n";
    }
    xml += "        <operation><waypoint><request><coordinate x=\"" +
           std::to_string(i % 97) + "\" y=\"" + std::to_string(i % 89) +
           "\" z=\"5\"/></request></waypoint></operation>\n"
           "      </goal>\n";
    if (i % 50 == 49) xml += "    </goal>\n";
  }
  return xml + "  </goal>\n</plan>\n";
}

// `text` with `what` inserted before the last occurrence of `before`
// (or the first, with `first`).
std::string Insert(std::string text, const std::string& before,
                   const std::string& what, bool first = false) {
  const size_t at = first ? text.find(before) : text.rfind(before);
  EXPECT_NE(at, std::string::npos);
  return text.insert(at, what);
}

struct Variant {
  const char* name;
  std::string xml;
};
void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

std::vector<Variant> Variants() {
  const std::string clean = BigPlanXml();
  const std::string last_leaf =
      "<goal name=\"leaf-" + std::to_string(kLeaves - 1) + "\">";
  return {
      {"clean", clean},
      {"unknown_ref",
       Insert(clean, "<operation>", "<dependency ref=\"no-such-goal\"/>")},
      {"lint_cycle",  // leaf-0 after leaf-1, which is after leaf-0
       Insert(clean, "<operation>", "<dependency ref=\"leaf-1\"/>", true)},
      {"schema_error_late", Insert(clean, last_leaf, "<bogus/>")},
      {"schema_error_early",
       Insert(clean, "<goal name=\"leaf-3\">", "<bogus/>")},
      {"cut_short", clean.substr(0, clean.size() - 30)},
  };
}

// What the CLI must report: the validating parse, then the linter on a
// plan without front-end errors, sorted as the CLI prints them.
struct Reference {
  std::vector<Diagnostic> diagnostics;
  std::optional<Plan> plan;
  bool errors = false;
};

Reference ReferenceFor(const std::string& xml, const std::string& path) {
  Reference ref;
  DiagnosticList list;
  ErrorCounter counter(list);
  ref.plan = ParsePlan(xml, path, schema::ValidatingOptions(), counter);
  if (ref.plan && counter.errors() == 0) {
    (void)lint::Lint(*ref.plan, lint::LintOptions{}, counter);
  }
  ref.errors = counter.errors() > 0;
  ref.diagnostics = list.Take();
  SortDiagnostics(ref.diagnostics);
  return ref;
}

std::string Lines(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) {
    out += std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) +
           " " + CodeName(d.code) + " " + d.message + "\n";
  }
  return out;
}

std::string Lines(const nlohmann::json& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) {
    const auto number = [](const nlohmann::json& v) {
      return v.is_null() ? std::string("0") : std::to_string(v.get<int>());
    };
    out += number(d["line"]) + ":" + number(d["column"]) + " " +
           d["code"].get<std::string>() + " " +
           d["message"].get<std::string>() + "\n";
  }
  return out;
}

class BigPlanTest : public ::testing::TestWithParam<Variant> {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("biimaps-big-" + std::to_string(::getpid()) + "-" + GetParam().name);
    fs::create_directories(dir_);
    plan_ = (dir_ / "plan.xml").string();
    std::ofstream(plan_, std::ios::binary) << GetParam().xml;
    ASSERT_GE(GetParam().xml.size(), FrontEndOptions{}.overlap_min_bytes)
        << "too small to take the overlapped path";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  std::string plan_;
};

TEST_P(BigPlanTest, LintReportsWhatTheValidatingParseAndLinterReport) {
  const Reference ref = ReferenceFor(GetParam().xml, plan_);
  const auto run = RunBiimaps({"lint", "--no-deep", "--format", "json", plan_});
  EXPECT_EQ(run.exit_code, ref.errors ? 1 : 0) << run.err;
  const nlohmann::json doc = nlohmann::json::parse(run.out);
  EXPECT_EQ(Lines(doc["diagnostics"]), Lines(ref.diagnostics));
}

TEST_P(BigPlanTest, CompileWritesTheReferenceEncodingOrNothing) {
  const Reference ref = ReferenceFor(GetParam().xml, plan_);
  const fs::path out = dir_ / "plan.bpl";
  const auto run = RunBiimaps({"compile", plan_, "-o", out.string()});
  if (ref.errors) {
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_THAT(run.err, HasSubstr("nothing written")) << run.err;
    return;
  }
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_TRUE(ref.plan.has_value());
  EXPECT_TRUE(ReadFile(out) == WriteBinaryPlan(*ref.plan)->bytes);
}

INSTANTIATE_TEST_SUITE_P(Variants, BigPlanTest, ::testing::ValuesIn(Variants()),
                         [](const ::testing::TestParamInfo<Variant>& info) {
                           return std::string(info.param.name);
                         });

// The variants must mean what their names say.
TEST(BigPlanVariantsTest, EachVariantHasTheFindingItIsNamedFor) {
  for (const Variant& v : Variants()) {
    const std::string lines =
        Lines(ReferenceFor(v.xml, "plan.xml").diagnostics);
    const std::string name = v.name;
    if (name == "clean") {
      EXPECT_THAT(lines, Not(HasSubstr("BIM0"))) << lines;
      EXPECT_THAT(lines, Not(HasSubstr("BIM1"))) << lines;
    } else if (name == "unknown_ref") {
      EXPECT_THAT(lines, HasSubstr("BIM103")) << lines;
    } else if (name == "lint_cycle") {
      EXPECT_THAT(lines, HasSubstr("BIM201")) << lines;
    } else if (name.starts_with("schema_error")) {
      EXPECT_THAT(lines, HasSubstr("BIM002")) << lines;
    } else if (name == "cut_short") {
      EXPECT_THAT(lines, HasSubstr("BIM001")) << lines;
    }
  }
}

}  // namespace
}  // namespace biimaps::cli
