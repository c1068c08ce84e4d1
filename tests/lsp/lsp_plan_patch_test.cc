// SPDX-License-Identifier: Apache-2.0
// The priority-edit path of the language server (lsp/plan_patch.h): after
// many seeded random one-character edits to real plans (most of them to a
// priority digit, the edit the path takes; the rest anywhere, which must
// fall back), the incremental analysis equals a from-scratch one, plan and
// diagnostics alike, and the server publishes byte for byte the
// diagnostics it publishes when it analyses every version from scratch.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/fingerprint.h"
#include "compiler/xml_writer.h"
#include "lsp/analysis.h"
#include "lsp/plan_patch.h"
#include "lsp/server.h"
#include "lsp/xml_outline.h"
#include "tests/lsp/lsp_test_util.h"

namespace biimaps::lsp {
namespace {

// The plan as the decompiler writes it, and its fingerprint (which covers
// what the XML leaves out, such as ids).
std::string Render(const std::shared_ptr<const Plan>& plan) {
  if (!plan) return "no plan";
  return WritePlanXml(*plan) + FingerprintHex(PlanFingerprint(*plan));
}

using testing::Draws;

// Seeded random one-character edits: mostly a digit of a priority value
// replaced by a digit (valid or not); else a character replaced, inserted
// or deleted anywhere, which the next edit takes back (so that the plan
// does not drift into a text no priority edit can be patched on).
class Editor {
 public:
  Editor(std::string text, uint64_t seed)
      : base_(std::move(text)), draws_(seed) {}
  std::string Next() {
    if (broken_) {
      broken_ = false;
      return base_;
    }
    const XmlOutline outline = ScanOutline(base_);
    std::vector<const XmlAttribute*> priorities;
    for (const XmlElement& e : outline.elements) {
      for (const XmlAttribute& a : e.attributes) {
        if (a.name == "priority" && a.has_value) priorities.push_back(&a);
      }
    }
    const size_t kind = draws_.Below(8);
    std::string out = base_;
    if (kind < 6 && !priorities.empty()) {
      const XmlAttribute& a = *priorities[draws_.Below(priorities.size())];
      const size_t size = a.value_end - a.value_begin;
      out[a.value_begin + draws_.Below(size)] =
          static_cast<char>('0' + draws_.Below(10));
      const int value = std::atoi(out.substr(a.value_begin, size).c_str());
      // An invalid priority is taken back too.
      broken_ = value < 1 || value > 10;
      if (!broken_) base_ = out;
      return out;
    }
    broken_ = true;
    const char c = "0123456789 a\"<>\n"[draws_.Below(16)];
    const size_t at = draws_.Below(out.size());
    if (kind == 6) return out.replace(at, 1, 1, c);
    if (draws_.Below(2) == 0) return out.insert(at, 1, c);
    return out.erase(at, 1);
  }

 private:
  std::string base_;
  Draws draws_;
  bool broken_ = false;
};

// `text` with every priority of 10 made 9: the plans give most of their
// goals priority 10, of which no one-character edit is another valid
// priority, so the edits would hardly ever take the patch.
std::string OneDigitPriorities(std::string text) {
  const std::string ten = "priority=\"10\"";
  for (size_t at = text.find(ten); at != std::string::npos;
       at = text.find(ten, at)) {
    text.replace(at, ten.size(), "priority=\"9\"");
  }
  return text;
}

int RunEdits(const std::string& path, uint64_t seed, int edits) {
  const std::string original =
      OneDigitPriorities(testing::ReadSourceFile(path));
  EXPECT_FALSE(original.empty()) << path;
  Editor editor(original, seed);
  std::string text = original;
  Analysis analysis = Analyze(text, path);
  int patched = 0;
  for (int k = 0; k < edits; ++k) {
    std::string next = editor.Next();
    analysis = Reanalyze(std::move(analysis), text, next, path, {});
    text = std::move(next);
    patched += analysis.plan_patched ? 1 : 0;
    const Analysis fresh = Analyze(text, path);
    SCOPED_TRACE(path + " after edit " + std::to_string(k));
    EXPECT_EQ(testing::RenderDiagnostics(analysis.diagnostics),
              testing::RenderDiagnostics(fresh.diagnostics));
    EXPECT_EQ(Render(analysis.plan), Render(fresh.plan));
    EXPECT_EQ(analysis.linted, fresh.linted);
    EXPECT_EQ(analysis.goal_at, fresh.goal_at);
    if (::testing::Test::HasFailure()) break;
  }
  return patched;
}

TEST(PlanPatchTest, RandomEditsMatchAFreshAnalysis) {
  // The BIM404 example: its shadowed goal's priority is in the message,
  // so a patched edit there must re-run the floating-goals check.
  const int shadowed =
      RunEdits("tests/data/lint/bim404-floating-shadowed.xml", 11, 150);
  EXPECT_GT(shadowed, 30);
  int patched = 0;
  patched += RunEdits("plans/mcm-4auv.xml", 12, 200);
  patched += RunEdits("plans/harbour-inspection.xml", 13, 200);
  patched += RunEdits("plans/loch-earn.xml", 14, 150);
  patched += RunEdits("plans/minefield-crossing.xml", 15, 150);
  // The edits exercised the patch, not only the fallback.
  EXPECT_GT(patched, 200);
}

// The rerun check's findings change with the priority: a patched edit
// that lifts the shadowed goal to the shadowing one's priority keeps the
// finding but names the new priority.
TEST(PlanPatchTest, RerunsTheChecksThatReadPriorities) {
  const std::string path = "tests/data/lint/bim404-floating-shadowed.xml";
  const std::string text = testing::ReadSourceFile(path);
  const size_t at = text.find("priority=\"9\"");
  ASSERT_NE(at, std::string::npos);
  std::string next = text;
  next[at + 10] = '3';
  Analysis before = Analyze(text, path);
  ASSERT_NE(testing::RenderDiagnostics(before.diagnostics).find("(priority 9)"),
            std::string::npos);
  const Analysis after = Reanalyze(std::move(before), text, next, path, {});
  EXPECT_TRUE(after.plan_patched);
  EXPECT_NE(testing::RenderDiagnostics(after.diagnostics).find("(priority 3)"),
            std::string::npos);
  EXPECT_EQ(testing::RenderDiagnostics(after.diagnostics),
            testing::RenderDiagnostics(Analyze(next, path).diagnostics));
}

// What does not take the patch: a priority of another length, an invalid
// one, the <targets> priority, and a name.
TEST(PlanPatchTest, TakesOnlySameLengthGoalPriorityEdits) {
  const std::string path = "tests/data/lint/bim404-floating-shadowed.xml";
  const std::string text = testing::ReadSourceFile(path);
  auto patched = [&](const std::string& from, const std::string& to) {
    std::string next = text;
    const size_t at = next.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    next.replace(at, from.size(), to);
    return Reanalyze(Analyze(text, path), text, next, path, {}).plan_patched;
  };
  EXPECT_TRUE(patched("priority=\"9\"", "priority=\"7\""));
  EXPECT_FALSE(patched("priority=\"9\"", "priority=\"10\""));
  EXPECT_FALSE(patched("priority=\"9\"", "priority=\"0\""));
  EXPECT_FALSE(patched("<targets priority=\"10\"", "<targets priority=\"19\""));
  EXPECT_FALSE(patched("name=\"Search\"", "name=\"Seerch\""));
  AnalyzeOptions off;
  off.patch_plan = false;
  std::string next = text;
  next[text.find("priority=\"9\"") + 10] = '7';
  EXPECT_FALSE(
      Reanalyze(Analyze(text, path), text, next, path, off).plan_patched);
}

// Over the protocol: the diagnostics published after each edit are the
// bytes a server that analyses every version from scratch publishes.
TEST(PlanPatchTest, PublishesWhatAFromScratchServerPublishes) {
  const std::string text = OneDigitPriorities(
      testing::ReadSourceFile("plans/harbour-inspection.xml"));
  Editor editor(text, 21);
  std::vector<std::string> versions;
  for (int k = 0; k < 60; ++k) versions.push_back(editor.Next());
  ServerOptions incremental;
  incremental.project_config = false;
  ServerOptions scratch = incremental;
  scratch.incremental = false;
  testing::ExpectSamePublished(
      testing::EditScript("file:///plan-patch-test/harbour.xml", text,
                          versions),
      60, incremental, scratch);
}

}  // namespace
}  // namespace biimaps::lsp
