// SPDX-License-Identifier: Apache-2.0
#include "report/json_output.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

using ::testing::HasSubstr;

namespace biimaps::report {
namespace {

LintReport SampleReport() {
  LintReport report;
  report.files = {{"a.xml", std::nullopt},
                  {"gone.xml", "cannot open 'gone.xml': No such file"}};
  Diagnostic dup;
  dup.code = Code::kDuplicateGoalName;
  dup.severity = Severity::kError;
  dup.file = "a.xml";
  dup.loc = {9, 5};
  dup.message = "duplicate goal name 'L\xC3\xA9gende'";
  dup.notes.push_back({"", {6, 5}, "previous goal"});
  dup.help = "rename one";
  Diagnostic whole;
  whole.code = Code::kLimitExceeded;
  whole.severity = Severity::kError;
  whole.file = "a.xml";
  whole.message = "bad \"quote\"";
  report.diagnostics = {whole, dup};
  report.suppressed = 4;
  return report;
}

TEST(JsonOutputTest, ExactDocument) {
  std::ostringstream out;
  WriteJsonReport(SampleReport(), out);
  EXPECT_EQ(out.str(), R"({
  "version": 1,
  "files": [
    {
      "path": "a.xml"
    },
    {
      "path": "gone.xml",
      "io_error": "cannot open 'gone.xml': No such file"
    }
  ],
  "diagnostics": [
    {
      "code": "BIM004",
      "severity": "error",
      "file": "a.xml",
      "line": null,
      "column": null,
      "message": "bad \"quote\"",
      "notes": [],
      "help": null
    },
    {
      "code": "BIM101",
      "severity": "error",
      "file": "a.xml",
      "line": 9,
      "column": 5,
      "message": "duplicate goal name 'Légende'",
      "notes": [
        {
          "file": "a.xml",
          "line": 6,
          "column": 5,
          "message": "previous goal"
        }
      ],
      "help": "rename one"
    }
  ],
  "summary": {
    "errors": 2,
    "warnings": 0,
    "notes": 0,
    "suppressed": 4
  }
}
)");
}

TEST(JsonOutputTest, InvalidUtf8IsReplacedNotThrown) {
  LintReport report;
  Diagnostic d;
  d.file = "x.xml";
  d.message = "bad byte \xFF here";
  report.diagnostics = {d};
  std::ostringstream out;
  WriteJsonReport(report, out);
  EXPECT_THAT(out.str(), HasSubstr("bad byte \xEF\xBF\xBD here"));
}

}  // namespace
}  // namespace biimaps::report
