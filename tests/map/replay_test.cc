// SPDX-License-Identifier: Apache-2.0
// Replays: the trace changes nothing in a run, the recorder keeps what
// the run did (positions where motion changes, mines, events), and the
// SVG and HTML draw it.
#include "map/replay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <sstream>
#include <string>

#include "tests/render/render_test_util.h"

namespace biimaps::map {
namespace {

using executor::sim::SimConfig;
using ::testing::HasSubstr;
using ::testing::Not;

SimConfig Config(const Plan& plan) {
  SimConfig c;
  c.vehicles = static_cast<uint32_t>(plan.fleet.size());
  c.seed = 3;
  c.comm = 0.5;
  return c;
}

Replay Record(const Plan& plan, SimConfig c,
              executor::sim::RunResult* result = nullptr) {
  ReplayRecorder recorder(plan);
  c.trace = &recorder;
  auto run = executor::sim::Simulate(plan, c, nullptr);
  EXPECT_TRUE(run.ok()) << run.status().message();
  if (run.ok() && result) *result = *run;
  return recorder.replay();
}

TEST(ReplayTest, TheTraceChangesNothingInTheRun) {
  const Plan plan = render::testing::LoadOk("plans/loch-earn.xml");
  for (auto system :
       {executor::sim::System::kBiimaps, executor::sim::System::kStoplight}) {
    SimConfig c = Config(plan);
    c.system = system;
    std::ostringstream plain, traced;
    ASSERT_TRUE(executor::sim::Simulate(plan, c, &plain).ok());
    ReplayRecorder recorder(plan);
    c.trace = &recorder;
    ASSERT_TRUE(executor::sim::Simulate(plan, c, &traced).ok());
    EXPECT_EQ(plain.str(), traced.str());
    EXPECT_FALSE(recorder.replay().events.empty());
  }
}

TEST(ReplayTest, RecordsTracksMinesAndEvents) {
  const Plan plan = render::testing::LoadOk("plans/loch-earn.xml");
  executor::sim::RunResult run;
  const Replay replay = Record(plan, Config(plan), &run);
  EXPECT_EQ(replay.mines.size(), run.mines);
  ASSERT_EQ(replay.tracks.size(), plan.fleet.size());
  for (size_t v = 0; v < plan.fleet.size(); ++v) {
    ASSERT_GE(replay.tracks[v].size(), 2u);
    EXPECT_EQ(replay.tracks[v].front().t, 0);
    EXPECT_EQ(replay.tracks[v].front().x, plan.fleet[v].start.x);
    // Thinned: far fewer points than steps.
    EXPECT_LT(replay.tracks[v].size(), static_cast<size_t>(run.time_s) / 4);
  }
  size_t found = 0, discovered = 0, inspected = 0;
  for (const ReplayEvent& e : replay.events) {
    found += e.kind == ReplayEvent::Kind::kMineFound;
    discovered += e.kind == ReplayEvent::Kind::kTargetDiscovered;
    inspected += e.kind == ReplayEvent::Kind::kTargetInspected;
  }
  EXPECT_EQ(found, run.mines_found);
  EXPECT_GE(discovered, run.mines_found);
  EXPECT_GT(inspected, 0u);
}

TEST(ReplayTest, PredictionsAndRollbacksAreMarked) {
  const Plan plan = render::testing::LoadOk("plans/mcm-4auv.xml");
  SimConfig c = Config(plan);
  c.comm = 0.2;
  executor::sim::RunResult run;
  const Replay replay = Record(plan, c, &run);
  size_t predictions = 0, rollbacks = 0;
  for (const ReplayEvent& e : replay.events) {
    predictions += e.kind == ReplayEvent::Kind::kPrediction;
    rollbacks += e.kind == ReplayEvent::Kind::kRollback;
  }
  ASSERT_GT(run.predictions, 0u);
  EXPECT_GT(predictions, 0u);
  EXPECT_EQ(rollbacks > 0, run.rollbacks > 0);
}

TEST(ReplayTest, LeaksAreMarked) {
  const Plan plan = render::testing::LoadOk("plans/loch-earn.xml");
  SimConfig c = Config(plan);
  c.leak = executor::sim::LeakEvent{0, 120};
  const Replay replay = Record(plan, c);
  bool leak = false;
  for (const ReplayEvent& e : replay.events) {
    leak = leak || (e.kind == ReplayEvent::Kind::kLeak && e.t == 120);
  }
  EXPECT_TRUE(leak);
}

TEST(ReplayTest, SvgAndHtmlDrawTheRun) {
  const Plan plan = render::testing::LoadOk("plans/loch-earn.xml");
  const Replay replay = Record(plan, Config(plan));
  const std::string svg = WriteReplay(plan, replay, ReplayFormat::kSvg);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.data(), svg.size()), tinyxml2::XML_SUCCESS);
  EXPECT_THAT(svg, HasSubstr("id=\"track-0\""));
  EXPECT_THAT(svg, HasSubstr("id=\"track-1\""));
  EXPECT_THAT(svg, HasSubstr("class=\"event mine-found\""));
  EXPECT_THAT(svg, HasSubstr("class=\"mine\" id=\"mine-1\""));
  const std::string html = WriteReplay(plan, replay, ReplayFormat::kHtml);
  EXPECT_THAT(html, HasSubstr("<!DOCTYPE html>"));
  EXPECT_THAT(html, HasSubstr("<input type=\"range\" id=\"time\""));
  EXPECT_THAT(html, HasSubstr(svg));
  // Self-contained: nothing loaded from anywhere.
  for (const char* fetch : {"src=", "href=", "<link", "@import", "url("}) {
    EXPECT_THAT(html, Not(HasSubstr(fetch))) << fetch;
  }
  EXPECT_EQ(svg,
            WriteReplay(plan, Record(plan, Config(plan)), ReplayFormat::kSvg));
}

TEST(ReplayTest, FormatComesFromTheExtension) {
  EXPECT_EQ(ReplayFormatOf("a.svg"), ReplayFormat::kSvg);
  EXPECT_EQ(ReplayFormatOf("dir.x/A.HTML"), ReplayFormat::kHtml);
  EXPECT_EQ(ReplayFormatOf("a.htm"), ReplayFormat::kHtml);
  EXPECT_EQ(ReplayFormatOf("a.png"), std::nullopt);
  EXPECT_EQ(ReplayFormatOf("svg"), std::nullopt);
}

}  // namespace
}  // namespace biimaps::map
