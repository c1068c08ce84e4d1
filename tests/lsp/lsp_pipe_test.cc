// SPDX-License-Identifier: Apache-2.0
// The `biimaps lsp` executable through real pipes: a session with the deep
// check (BIM305 arrives after the fast diagnostics), and a client that
// disconnects.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/lsp/lsp_test_util.h"

namespace biimaps::lsp {
namespace {

using testing::Initialize;
using testing::Notification;
using testing::Open;
using testing::Request;

// `biimaps lsp ARGS` with its stdin and stdout on pipes.
class LspProcess {
 public:
  explicit LspProcess(std::vector<std::string> args) {
    int in[2];
    int out[2];
    if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0) return;
    args.insert(args.begin(),
                {std::string(BIIMAPS_BINARY_DIR) + "/cli/biimaps", "lsp"});
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(in[0], 0);
      ::dup2(out[1], 1);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(in[0]);
    ::close(out[1]);
    to_ = in[1];
    from_ = out[0];
  }
  ~LspProcess() {
    CloseInput();
    if (from_ >= 0) ::close(from_);
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }

  void Send(const Json& message) { SendRaw(testing::Framed({message})); }
  void SendRaw(const std::string& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
      ssize_t n = ::write(to_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) return;
      done += static_cast<size_t>(n);
    }
  }
  void CloseInput() {
    if (to_ >= 0) ::close(to_);
    to_ = -1;
  }

  // The next message, or null JSON after `seconds`.
  Json Next(double seconds) {
    auto deadline = std::chrono::steady_clock::now() +
                    std::chrono::milliseconds(static_cast<int>(seconds * 1000));
    while (true) {
      std::istringstream in(buffer_);
      Frame frame = ReadFrame(in);
      if (frame.status == Frame::Status::kOk) {
        const std::streamoff used = in.tellg();
        buffer_.erase(0, used < 0 ? buffer_.size() : static_cast<size_t>(used));
        return Json::parse(frame.body);
      }
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                      deadline - std::chrono::steady_clock::now())
                      .count();
      if (left <= 0) return nullptr;
      pollfd p{from_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
      char chunk[65536];
      ssize_t n = ::read(from_, chunk, sizeof chunk);
      if (n <= 0) return nullptr;
      buffer_.append(chunk, static_cast<size_t>(n));
    }
  }

  // The next message matching `pred` within `seconds` (others skipped).
  template <typename Pred>
  Json Wait(double seconds, Pred pred) {
    auto deadline = std::chrono::steady_clock::now() +
                    std::chrono::milliseconds(static_cast<int>(seconds * 1000));
    while (std::chrono::steady_clock::now() < deadline) {
      Json m = Next(std::chrono::duration<double>(
                        deadline - std::chrono::steady_clock::now())
                        .count());
      if (m.is_null()) return m;
      if (pred(m)) return m;
    }
    return nullptr;
  }

  // The exit code, or -1 when it does not exit within `seconds`.
  int WaitExit(double seconds) {
    auto deadline = std::chrono::steady_clock::now() +
                    std::chrono::milliseconds(static_cast<int>(seconds * 1000));
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      ::usleep(10000);
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  int to_ = -1;
  int from_ = -1;
  bool reaped_ = false;
  std::string buffer_;
};

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool IsDiagnostics(const Json& m) {
  return m.value("method", "") == "textDocument/publishDiagnostics";
}

TEST(PipeTest, DeepCheckArrivesAfterTheFastDiagnostics) {
  LspProcess server({"--deep-delay", "50"});
  const std::string uri = "file:///tmp/bim305-cross-locked.xml";
  server.Send(Initialize());
  Json init = server.Wait(30, [](const Json& m) { return m.contains("id"); });
  ASSERT_FALSE(init.is_null());
  EXPECT_EQ(init["result"]["capabilities"]["positionEncoding"], "utf-16");
  server.Send(Notification("initialized", Json::object()));
  server.Send(Open(uri, Slurp(std::string(BIIMAPS_SOURCE_DIR) +
                              "/tests/data/lint/bim305-cross-locked.xml")));
  Json fast = server.Wait(30, IsDiagnostics);
  ASSERT_FALSE(fast.is_null());
  for (const Json& d : fast["params"]["diagnostics"]) {
    EXPECT_NE(d["code"], "BIM305");
  }
  Json deep = server.Wait(60, IsDiagnostics);
  ASSERT_FALSE(deep.is_null()) << "no deep-check diagnostics";
  // What `biimaps lint` reports: one deadlock per box (lines 13 and 22).
  std::vector<int> lines;
  for (const Json& d : deep["params"]["diagnostics"]) {
    if (d["code"] != "BIM305") continue;
    lines.push_back(d["range"]["start"]["line"]);
    EXPECT_GE(d["relatedInformation"].size(), 2u);  // the trace
  }
  EXPECT_EQ(lines, (std::vector<int>{12, 21})) << deep.dump();
  server.Send(Request(2, "shutdown"));
  Json down = server.Wait(30, [](const Json& m) { return m.contains("id"); });
  EXPECT_TRUE(down["result"].is_null());
  server.Send(Notification("exit"));
  EXPECT_EQ(server.WaitExit(30), 0);
}

TEST(PipeTest, AnEditSupersedesAPendingDeepCheck) {
  LspProcess server({"--deep-delay", "300"});
  const std::string uri = "file:///tmp/x.xml";
  std::string text = Slurp(std::string(BIIMAPS_SOURCE_DIR) +
                           "/tests/data/lint/bim305-cross-locked.xml");
  server.Send(Initialize());
  server.Send(Open(uri, text));
  // A full change at once: the first version's deep check never reports.
  server.Send(Notification(
      "textDocument/didChange",
      {{"textDocument", {{"uri", uri}, {"version", 2}}},
       {"contentChanges",
        Json::array({Json{{"text", text + "<!-- edited -->\n"}}})}}));
  // Every publication until version 2's BIM305, within a bound (not a
  // count of messages or a pause between them, which depend on the load).
  std::vector<Json> published;
  auto deep_of_2 = [](const Json& p) {
    return p["version"] == 2 && p.dump().find("BIM305") != std::string::npos;
  };
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (published.empty() || !deep_of_2(published.back())) {
    const double left = std::chrono::duration<double>(
                            deadline - std::chrono::steady_clock::now())
                            .count();
    Json m = left > 0 ? server.Wait(left, IsDiagnostics) : Json();
    if (m.is_null()) break;
    published.push_back(m["params"]);
  }
  // Version 2's fast diagnostics, then its BIM305 (version 1's may have
  // been analysed too, if the edit was read after it; never its BIM305).
  ASSERT_FALSE(published.empty());
  ASSERT_TRUE(deep_of_2(published.back())) << published.back().dump();
  ASSERT_GE(published.size(), 2u);
  EXPECT_EQ(published[published.size() - 2]["version"], 2);
  for (const Json& p : published) {
    if (p["version"] == 1) {
      EXPECT_EQ(p.dump().find("BIM305"), std::string::npos);
    }
  }
  server.Send(Request(2, "shutdown"));
  server.Send(Notification("exit"));
  EXPECT_EQ(server.WaitExit(30), 0);
}

TEST(PipeTest, EveryRequestIsAnsweredExactlyOnce) {
  // The server's stdin is tied to its stdout by default; a read on the
  // reader's thread must not flush (and so repeat) what the main thread
  // writes.
  LspProcess server({"--no-deep"});
  const std::string uri = "file:///tmp/loch-earn.xml";
  server.Send(Initialize());
  server.Send(Open(
      uri, Slurp(std::string(BIIMAPS_SOURCE_DIR) + "/plans/loch-earn.xml")));
  for (int id = 2; id < 60; ++id) {
    server.Send(testing::At(id, "textDocument/hover", uri, 42, 20));
  }
  server.Send(Request(60, "shutdown"));
  std::map<int, int> answers;
  while (answers[60] == 0) {
    Json m = server.Next(30);
    ASSERT_FALSE(m.is_null()) << "no answer";
    if (m.contains("id") && m["id"].is_number_integer()) {
      ++answers[m["id"].get<int>()];
    }
  }
  server.Send(Notification("exit"));
  EXPECT_EQ(server.WaitExit(30), 0);
  Json rest = server.Next(1);
  EXPECT_TRUE(rest.is_null()) << rest.dump();
  for (int id = 1; id <= 60; ++id) EXPECT_EQ(answers[id], 1) << id;
}

TEST(PipeTest, ADisconnectedClientEndsTheServer) {
  LspProcess server({});
  server.Send(Initialize());
  ASSERT_FALSE(server.Next(30).is_null());
  server.CloseInput();
  EXPECT_EQ(server.WaitExit(30), 1);
}

TEST(PipeTest, GarbageOnTheWireEndsTheServer) {
  LspProcess server({});
  server.Send(Initialize());
  ASSERT_FALSE(server.Next(30).is_null());
  // Not a header: the stream cannot be resynchronised, so the server
  // stops, even though the client keeps the pipe open.
  server.SendRaw("hello\r\n\r\n");
  EXPECT_EQ(server.WaitExit(30), 1);
}

}  // namespace
}  // namespace biimaps::lsp
