// SPDX-License-Identifier: Apache-2.0
// Stopping the deep check (BIM305) once its answer is no longer wanted:
// the explorer ends at a set stop flag (executor::ExploreOptions::stop),
// and the server sets it when a newer version of the document supersedes
// the one being checked. On plans/mcm-4auv.xml, the largest plan in
// plans/, whose full check explores about 12,000 states.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "compiler/xml_frontend.h"
#include "executor/explorer.h"
#include "lsp/server.h"
#include "schema/plan_schema.h"
#include "tests/lsp/lsp_test_util.h"

namespace biimaps::lsp {
namespace {

using testing::Initialize;
using testing::Notification;
using testing::Open;
using testing::Request;
using testing::Serve;
using testing::Session;

constexpr const char* kUri = "file:///tmp/mcm-4auv.xml";

std::string ReadPlan() {
  std::ifstream in(std::string(BIIMAPS_SOURCE_DIR) + "/plans/mcm-4auv.xml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The plan with a second goal named "Leg 1": BIM101, no deep check.
std::string Clashing(std::string text) {
  const size_t at = text.find("name=\"Leg 2\"");
  return text.replace(at, 12, "name=\"Leg 1\"");
}

TEST(DeepStopTest, TheExplorerEndsAtASetStopFlag) {
  DiagnosticList diagnostics;
  std::optional<Plan> plan = ParsePlan(
      ReadPlan(), "mcm-4auv.xml", schema::ValidatingOptions(), diagnostics);
  ASSERT_TRUE(plan.has_value());
  std::atomic<bool> stop{true};
  executor::ExploreOptions options;
  options.stop = &stop;
  const executor::ExploreResult stopped = executor::Explore(*plan, options);
  EXPECT_TRUE(stopped.stopped);
  EXPECT_FALSE(stopped.complete);
  EXPECT_EQ(stopped.transitions, 0u);  // stopped before the first state
  stop = false;
  const executor::ExploreResult full = executor::Explore(*plan, options);
  EXPECT_FALSE(full.stopped);
  EXPECT_TRUE(full.complete);
  EXPECT_GT(full.states, 1000u);
}

// The last publishDiagnostics of a session.
Json LastPublished(const Session& s) {
  Json last;
  for (const Json& m : s.messages) {
    if (m.value("method", "") == "textDocument/publishDiagnostics") {
      last = m["params"];
    }
  }
  return last;
}

TEST(DeepStopTest, ANewerVersionStopsTheRunningCheck) {
  // The edit is sent once the first check has started, and the check
  // waits (bounded) until its stop flag is set: the edit reaches a check
  // that is running, whatever the machine's speed.
  const std::string v1 = ReadPlan();
  const std::string v2 = Clashing(v1);
  testing::Feed feed;
  std::vector<bool> ends;  // stopped, per check, in order
  std::mutex ends_mutex;
  ServerOptions options;
  options.deep_delay = std::chrono::milliseconds(0);
  options.on_deep_start = [&](const std::string&,
                              const std::atomic<bool>& stop) {
    feed.Add(
        {Notification("textDocument/didChange",
                      {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                       {"contentChanges", Json::array({{{"text", v2}}})}})});
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!stop.load() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  };
  options.on_deep_end = [&](const std::string&, bool stopped) {
    {
      std::lock_guard lock(ends_mutex);
      ends.push_back(stopped);
    }
    feed.Add({Request(99, "shutdown"), Notification("exit")});
    feed.Close();
  };
  feed.Add({Initialize(), Open(kUri, v1)});
  const Session s = testing::ServeFeed(feed, options);
  ASSERT_EQ(ends.size(), 1u);  // v2 has an error: no second check
  EXPECT_TRUE(ends[0]);        // the superseded check did not complete
  // What the editor is left with is the new text's diagnostics, as a
  // server given v2 alone publishes them.
  ServerOptions no_deep;
  no_deep.deep_check = false;
  const Session fresh = Serve({Initialize(), Open(kUri, v2, 2),
                               Request(2, "textDocument/documentSymbol",
                                       {{"textDocument", {{"uri", kUri}}}}),
                               Request(99, "shutdown"), Notification("exit")},
                              no_deep);
  const Json last = LastPublished(s);
  EXPECT_EQ(last["version"], 2);
  EXPECT_EQ(last, LastPublished(fresh));
  EXPECT_NE(last["diagnostics"].dump().find("BIM101"), std::string::npos);
  EXPECT_EQ(s.exit_code, 0);
}

}  // namespace
}  // namespace biimaps::lsp
