// SPDX-License-Identifier: Apache-2.0
// Cancelling a request while it runs (lsp/cancel.h): the features that
// walk a whole document stop at a cancelled token, and the server answers
// RequestCancelled, on a big generated plan.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <sstream>
#include <streambuf>
#include <string>
#include <thread>
#include <vector>

#include "lsp/analysis.h"
#include "lsp/document.h"
#include "lsp/features.h"
#include "lsp/server.h"
#include "tests/lsp/lsp_test_util.h"

namespace biimaps::lsp {
namespace {

using testing::At;
using testing::Initialize;
using testing::Notification;
using testing::Open;
using testing::Request;
using testing::Serve;
using testing::Session;

constexpr int kGoals = 5000;
constexpr const char* kUri = "file:///tmp/big.xml";

// A mission of kGoals leaves, every one after "first": references to
// "first" are on every leaf, on lines 3 + 3k (k from 1).
std::string BigPlan() {
  std::string xml =
      "<plan name=\"big\" format=\"1\" id-bits=\"16\">\n"
      "  <goal name=\"Mission\">\n"
      "    <goal name=\"first\"><operation><surface/></operation></goal>\n";
  for (int i = 0; i < kGoals; ++i) {
    xml += "    <goal name=\"leaf-" + std::to_string(i) +
           "\">\n      <dependency ref=\"first\"/>\n"
           "      <operation><surface/></operation></goal>\n";
  }
  return xml + "  </goal>\n</plan>\n";
}

Json Position(uint32_t line, uint32_t character) {
  return {{"textDocument", {{"uri", kUri}}},
          {"position", {{"line", line}, {"character", character}}}};
}

TEST(CancelTest, EveryDocumentWalkStopsAtACancelledToken) {
  const std::string text = BigPlan();
  Document document(kUri, text, 1);
  Analysis analysis = Analyze(document.text(), "big.xml");
  std::atomic<bool> flag{false};
  FeatureContext c{document, analysis, PositionEncoding::kUtf16,
                   analysis.diagnostics, CancelToken(&flag)};
  const Json at_first = Position(2, 20);  // name="first"
  Json rename = at_first;
  rename["newName"] = "start";
  // Not cancelled: real answers.
  EXPECT_EQ(References(c, at_first).size(), kGoals + 1u);
  EXPECT_EQ(Rename(c, rename)["changes"][kUri].size(), kGoals + 1u);
  EXPECT_FALSE(DocumentSymbols(c).empty());
  EXPECT_TRUE(Formatting(c, Json::object()).is_array());
  flag = true;
  EXPECT_THROW((void)References(c, at_first), Cancelled);
  EXPECT_THROW((void)Rename(c, rename), Cancelled);
  EXPECT_THROW((void)DocumentSymbols(c), Cancelled);
  EXPECT_THROW((void)Formatting(c, Json::object()), Cancelled);
}

Json References(int id) {
  return At(id, "textDocument/references", kUri, 2, 20);
}

// Waits, bounded, until `cancel` is cancelled.
void AwaitCancel(const CancelToken& cancel) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!cancel.cancelled() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

TEST(CancelTest, ARunningRequestEndsWithRequestCancelled) {
  // The cancellations of requests 3 and 4 are sent only once each has
  // started to run (from the server's own request-start seam), and each
  // waits for its cancellation to be read: they are running when it comes.
  testing::Feed feed;
  ServerOptions options;
  options.deep_check = false;
  options.on_request_start = [&feed](const Json& id,
                                     const CancelToken& cancel) {
    if (id == 3) {
      feed.Add({Notification("$/cancelRequest", {{"id", 3}}),
                Request(4, "textDocument/formatting",
                        {{"textDocument", {{"uri", kUri}}}})});
      AwaitCancel(cancel);
    } else if (id == 4) {
      feed.Add({Notification("$/cancelRequest", {{"id", 4}}), References(5),
                Request(99, "shutdown"), Notification("exit")});
      feed.Close();
      AwaitCancel(cancel);
    }
  };
  feed.Add({Initialize(), Open(kUri, BigPlan()), References(2), References(3)});
  const Session s = testing::ServeFeed(feed, options);
  EXPECT_EQ(s.Response(2)["result"].size(), kGoals + 1u);
  for (int id : {3, 4}) {
    EXPECT_EQ(s.Response(id)["error"]["code"], kRequestCancelled) << id;
    EXPECT_EQ(s.Response(id)["error"]["message"], "cancelled while running");
    EXPECT_FALSE(s.Response(id).contains("result")) << id;
  }
  // The next request is not cancelled by the one before.
  EXPECT_EQ(s.Response(5)["result"].size(), kGoals + 1u);
  EXPECT_EQ(s.exit_code, 0);
}

TEST(CancelTest, AQueuedRequestIsNotRun) {
  // The cancellation is read before the request is: it never starts.
  int started = 0;
  ServerOptions options;
  options.on_request_start = [&](const Json& id, const CancelToken&) {
    if (id == 3) ++started;
  };
  Session s =
      Serve({Initialize(), Open(kUri, BigPlan()),
             Notification("$/cancelRequest", {{"id", 3}}), References(3),
             References(4), Request(99, "shutdown"), Notification("exit")},
            options);
  EXPECT_EQ(s.Response(3)["error"]["code"], kRequestCancelled);
  EXPECT_EQ(s.Response(3)["error"]["message"], "cancelled");
  EXPECT_EQ(started, 0);
  EXPECT_EQ(s.Response(4)["result"].size(), kGoals + 1u);
}

}  // namespace
}  // namespace biimaps::lsp
