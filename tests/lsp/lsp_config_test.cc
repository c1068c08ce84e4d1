// SPDX-License-Identifier: Apache-2.0
// The language server applies the nearest biimaps.toml above each plan
// (lsp/project_config.h, docs/editors.md "Project configuration"): its
// disable list, werror and overrides; reads it again when it changes; and
// publishes a broken one's BIM801-803 on the file's own URI.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lsp/server.h"
#include "lsp/uri.h"
#include "tests/lsp/lsp_test_util.h"

namespace biimaps::lsp {
namespace {

namespace fs = std::filesystem;
using testing::Initialize;
using testing::Notification;
using testing::Open;
using testing::Request;
using testing::Serve;
using testing::Session;

// A plan whose only finding is BIM107 (a warning): "unused" is unused.
constexpr const char* kPlan = R"(<plan name="t" format="1">
  <definitions>
    <number name="unused" value="3"/>
  </definitions>
  <goal name="Mission">
    <operation><surface/></operation>
  </goal>
</plan>
)";

class ConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lsp-config-XXXXXX");
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    fs::create_directories(dir_ / "sub");
    plan_uri_ = UriOfPath((dir_ / "sub" / "plan.xml").string());
    toml_uri_ = UriOfPath((dir_ / "biimaps.toml").string());
  }
  void TearDown() override { fs::remove_all(dir_); }

  void WriteToml(const std::string& text) {
    std::ofstream(dir_ / "biimaps.toml") << text;
  }
  Json Symbols(int id) {
    return Request(id, "textDocument/documentSymbol",
                   {{"textDocument", {{"uri", plan_uri_}}}});
  }
  // The plan's diagnostics as the server last published them, as
  // "code severity" strings.
  std::vector<std::string> Published(const Session& s, size_t nth = 0) const {
    std::vector<Json> all;
    for (const Json& m : s.messages) {
      if (m.value("method", "") == "textDocument/publishDiagnostics" &&
          m["params"]["uri"] == plan_uri_) {
        all.push_back(m["params"]);
      }
    }
    std::vector<std::string> out;
    if (nth >= all.size()) return {"(none)"};
    for (const Json& d : all[nth]["diagnostics"]) {
      out.push_back(d["code"].get<std::string>() + " " +
                    std::to_string(d["severity"].get<int>()));
    }
    return out;
  }
  std::vector<Json> TomlPublished(const Session& s) const {
    std::vector<Json> out;
    for (const Json& m : s.messages) {
      if (m.value("method", "") == "textDocument/publishDiagnostics" &&
          m["params"]["uri"] == toml_uri_) {
        out.push_back(m["params"]);
      }
    }
    return out;
  }
  Session Run(ServerOptions options = {}) {
    options.deep_check = false;
    return Serve({Initialize(), Open(plan_uri_, kPlan), Symbols(2),
                  Request(99, "shutdown"), Notification("exit")},
                 options);
  }

  fs::path dir_;
  std::string plan_uri_;
  std::string toml_uri_;
};

using Codes = std::vector<std::string>;

TEST_F(ConfigTest, WithoutAFileTheDefaultsApply) {
  EXPECT_EQ(Published(Run()), Codes{"BIM107 2"});
}

TEST_F(ConfigTest, DisableWerrorAndOverridesApply) {
  WriteToml("disable = [\"BIM107\"]\n");
  EXPECT_EQ(Published(Run()), Codes{});
  ServerOptions no_config;
  no_config.project_config = false;
  EXPECT_EQ(Published(Run(no_config)), Codes{"BIM107 2"});
  WriteToml("werror = true\n");
  EXPECT_EQ(Published(Run()), Codes{"BIM107 1"});  // published as an error
  WriteToml(
      "[[override]]\nfiles = [\"sub/*.xml\"]\ndisable = [\"unused-definition\"]"
      "\n[[override]]\nfiles = [\"other/*.xml\"]\nwerror = true\n");
  EXPECT_EQ(Published(Run()), Codes{});
}

TEST_F(ConfigTest, ABrokenFileIsReportedOnItsOwnUri) {
  WriteToml("disable = [\"BIM107\"\nwerror = tru\n");
  Session s = Run();
  EXPECT_EQ(Published(s), Codes{"BIM107 2"});  // the defaults
  std::vector<Json> toml = TomlPublished(s);
  ASSERT_EQ(toml.size(), 1u);
  ASSERT_FALSE(toml[0]["diagnostics"].empty());
  EXPECT_EQ(toml[0]["diagnostics"][0]["code"], "BIM801");
  WriteToml("deep-budget = 0\nfrobnicate = 1\n");
  toml = TomlPublished(Run());
  ASSERT_EQ(toml.size(), 1u);
  std::string codes;
  for (const Json& d : toml[0]["diagnostics"]) {
    codes += d["code"].get<std::string>() + " ";
  }
  EXPECT_NE(codes.find("BIM802"), std::string::npos) << codes;
  EXPECT_NE(codes.find("BIM803"), std::string::npos) << codes;
}

TEST_F(ConfigTest, AnOpenConfigFileGetsItsOwnFindings) {
  // And every request on it gets an answer (nothing there, or an error for
  // formatting), not a plan's.
  const Json at = {{"textDocument", {{"uri", toml_uri_}}},
                   {"position", {{"line", 0}, {"character", 2}}}};
  Json action = {{"textDocument", {{"uri", toml_uri_}}},
                 {"range",
                  {{"start", {{"line", 0}, {"character", 0}}},
                   {"end", {{"line", 1}, {"character", 0}}}}},
                 {"context", {{"diagnostics", Json::array()}}}};
  Session s = Serve({Initialize(), Open(toml_uri_, "werror = 3\n", 4),
                     Request(2, "textDocument/documentSymbol",
                             {{"textDocument", {{"uri", toml_uri_}}}}),
                     Request(3, "textDocument/hover", at),
                     Request(4, "textDocument/completion", at),
                     Request(5, "textDocument/definition", at),
                     Request(6, "textDocument/codeAction", action),
                     Request(7, "textDocument/formatting",
                             {{"textDocument", {{"uri", toml_uri_}}}}),
                     Request(99, "shutdown"), Notification("exit")});
  std::vector<Json> toml = TomlPublished(s);
  ASSERT_EQ(toml.size(), 1u);
  EXPECT_EQ(toml[0]["version"], 4);
  ASSERT_EQ(toml[0]["diagnostics"].size(), 1u);
  EXPECT_EQ(toml[0]["diagnostics"][0]["code"], "BIM803");
  for (int id = 2; id <= 7; ++id) {
    const Json r = s.Response(id);
    EXPECT_TRUE(r.contains("result") || r.contains("error")) << id;
    if (r.contains("error")) {
      EXPECT_NE(r["error"]["code"], kInternalError) << id;
    }
  }
  EXPECT_EQ(s.exit_code, 0);
}

TEST_F(ConfigTest, TheFileIsReadAgainWhenItChanges) {
  // The file changes while the server runs (from the request-start seam):
  // before request 3, announced by didChangeWatchedFiles; before request 5,
  // noticed by its size at the next analysis (an edit of the plan).
  WriteToml("disable = [\"BIM107\"]\n");
  ServerOptions options;
  options.deep_check = false;
  options.on_request_start = [this](const Json& id, const CancelToken&) {
    if (id == 3) WriteToml("werror = true\n");
    if (id == 5) WriteToml("werror = false\nwerror = true\n");  // BIM801
  };
  Json edit = {
      {"textDocument", {{"uri", plan_uri_}, {"version", 2}}},
      {"contentChanges", Json::array({{{"text", std::string(kPlan) + "\n"}}})}};
  Session s = Serve(
      {Initialize(), Open(plan_uri_, kPlan), Symbols(2), Symbols(3),
       Notification(
           "workspace/didChangeWatchedFiles",
           {{"changes", Json::array({{{"uri", toml_uri_}, {"type", 2}}})}}),
       Symbols(4), Symbols(5), Notification("textDocument/didChange", edit),
       Symbols(6), Request(99, "shutdown"), Notification("exit")},
      options);
  EXPECT_EQ(Published(s, 0), Codes{});
  EXPECT_EQ(Published(s, 1), Codes{"BIM107 1"});
  EXPECT_EQ(Published(s, 2), Codes{"BIM107 2"});  // broken: the defaults
  std::vector<Json> toml = TomlPublished(s);
  ASSERT_EQ(toml.size(), 1u);
  EXPECT_EQ(toml[0]["diagnostics"][0]["code"], "BIM801");
}

TEST_F(ConfigTest, AClientThatWatchesFilesIsAskedToWatchTheConfig) {
  Json caps = {{"workspace",
                {{"didChangeWatchedFiles", {{"dynamicRegistration", true}}}}}};
  Session s = Serve({Initialize(1, caps), Notification("initialized"),
                     Request(99, "shutdown"), Notification("exit")});
  bool asked = false;
  for (const Json& m : s.messages) {
    if (m.value("method", "") == "client/registerCapability") {
      asked = m["params"]["registrations"][0]["method"] ==
              "workspace/didChangeWatchedFiles";
    }
  }
  EXPECT_TRUE(asked);
}

}  // namespace
}  // namespace biimaps::lsp
