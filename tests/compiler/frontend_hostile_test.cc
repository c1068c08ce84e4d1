// SPDX-License-Identifier: Apache-2.0
// The front end against hostile and broken documents (docs/design.md, "Hostile
// input"): each fails with its code at its exact location, quickly, without a
// crash, and without touching the network. And the paper's Figure 2 excerpt,
// inside plans/figure2-waypoint.xml, is verbatim and lints clean.
#include <arpa/inet.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "compiler/xml_frontend.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"
#include "tests/schema/schema_test_util.h"
#include "tests/test_files.h"
#include "tests/test_plan_parse.h"

using ::testing::HasSubstr;
using ::testing::Not;

namespace biimaps {
namespace {

using ::biimaps::testing::ReadFile;
using ::biimaps::testing::SourcePath;

// Generous: an expanding billion laughs or a recursive walk of 100,000
// levels takes far longer (or crashes); a healthy refusal takes
// milliseconds.
constexpr double kQuickSeconds = 10.0;

// ParseText's result and how long it took.
struct Parsed : testing::Parsed {
  double seconds = 0;
};

Parsed Parse(std::string_view xml) {
  auto start = std::chrono::steady_clock::now();
  Parsed parsed{testing::ParseText(xml, "hostile.xml")};
  parsed.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return parsed;
}

// "line:col: BIMnnn: message" per diagnostic, one per line, notes indented.
std::string Summary(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) {
    out += std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) +
           ": " + CodeName(d.code) + ": " + d.message + "\n";
    for (const Note& n : d.notes) {
      out += "  " + std::to_string(n.loc.line) + ":" +
             std::to_string(n.loc.column) + ": note: " + n.message + "\n";
    }
  }
  return out;
}

// ----------------------------------------------------------- Figure 2

// The paper's Figure 2, character for character.
constexpr std::string_view kFigure2 = R"xml(<goal name="Waypoint 1">
  <dependency ref="Clear Area of Mines"/>
  <condition>
    <completed ref="this"/>
  </condition>
  <operation>
    <waypoint enable="111000" absolute="true" local="true" mode="10">
      <request>
        <coordinate x="0" y="20" z="0"/>
        <heading ref="stdSpeed"/>
      </request>
      <tolerance>
        <coordinate ref="stdPTol"/>
        <heading ref="stdHTol"/>
      </tolerance>
    </waypoint>
  </operation>
</goal>)xml";

std::vector<std::string> Lines(std::string_view text) {
  std::vector<std::string> lines;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Figure2Test, PlanHoldsTheExcerptVerbatim) {
  std::vector<std::string> file =
      Lines(ReadFile(SourcePath("plans/figure2-waypoint.xml")));
  std::vector<std::string> figure = Lines(kFigure2);
  size_t start = 0;
  while (start < file.size() &&
         file[start].find(figure[0]) == std::string::npos) {
    ++start;
  }
  ASSERT_LT(start, file.size()) << "no '" << figure[0] << "' line";
  // The excerpt may be indented as a whole, and only that.
  std::string indent = file[start].substr(0, file[start].find('<'));
  ASSERT_EQ(indent.find_first_not_of(' '), std::string::npos);
  ASSERT_LE(start + figure.size(), file.size());
  for (size_t i = 0; i < figure.size(); ++i) {
    EXPECT_EQ(file[start + i], indent + figure[i]) << "excerpt line " << i + 1;
  }
}

TEST(Figure2Test, PlanDefinesTheExcerptsRefsAndLintsClean) {
  DiagnosticList list;
  LoadResult loaded =
      schema::LoadPlan(SourcePath("plans/figure2-waypoint.xml"), list);
  ASSERT_TRUE(loaded.status.ok());
  ASSERT_TRUE(loaded.plan.has_value()) << Summary(list.items());
  const Plan& plan = *loaded.plan;
  EXPECT_EQ(Summary(list.items()), "");

  ASSERT_NE(FindDefinition(plan, "stdSpeed"), kNone);
  ASSERT_NE(FindDefinition(plan, "stdPTol"), kNone);
  ASSERT_NE(FindDefinition(plan, "stdHTol"), kNone);
  EXPECT_EQ(plan.definitions[FindDefinition(plan, "stdSpeed")].kind,
            Definition::Kind::kNumber);
  EXPECT_EQ(plan.definitions[FindDefinition(plan, "stdPTol")].kind,
            Definition::Kind::kCoordinate);
  EXPECT_EQ(plan.definitions[FindDefinition(plan, "stdHTol")].kind,
            Definition::Kind::kNumber);
  GoalIndex clear = FindGoal(plan, "Clear Area of Mines");
  GoalIndex waypoint = FindGoal(plan, "Waypoint 1");
  ASSERT_NE(clear, kNone);
  ASSERT_NE(waypoint, kNone);
  ASSERT_EQ(plan.goals[waypoint].dependencies.size(), 1u);
  EXPECT_EQ(plan.exprs[plan.goals[waypoint].dependencies[0]].goal, clear);

  DiagnosticList lint_findings;
  lint::LintSummary summary = lint::Lint(plan, {}, lint_findings);
  EXPECT_EQ(Summary(lint_findings.items()), "");
  EXPECT_EQ(summary.suppressed, 0u);
}

// ------------------------------------------------- hostile data files

struct HostileFile {
  std::string_view path;
  std::string_view expected;  // Summary() of the diagnostics
  // A plan comes back unless the document itself (BIM001-BIM005) failed.
  bool plan = false;
};

void PrintTo(const HostileFile& file, std::ostream* out) { *out << file.path; }

constexpr std::string_view kDoctype =
    "2:1: BIM003: a DOCTYPE declaration is not allowed in a plan\n";

const HostileFile kHostileFiles[] = {
    {"tests/data/hostile/billion-laughs.xml", kDoctype},
    {"tests/data/hostile/billion-laughs-in-content.xml", kDoctype},
    {"tests/data/hostile/quadratic-blowup.xml", kDoctype},
    {"tests/data/hostile/xxe-file.xml", kDoctype},
    {"tests/data/hostile/xxe-in-attribute.xml", kDoctype},
    {"tests/data/hostile/xxe-parameter-entity.xml", kDoctype},
    {"tests/data/frontend/bim003-doctype-only.xml", kDoctype},
    {"tests/data/frontend/bim003-external-dtd.xml", kDoctype},
    {"tests/data/hostile/schema-location-hint.xml", "", true},
    {"tests/data/hostile/processing-instruction-stylesheet.xml", "", true},
    {"tests/data/hostile/random-bytes.xml",
     "1:5: BIM001: invalid UTF-8: 0xC0 does not encode a character\n"},
    {"tests/data/hostile/long-name.xml",
     "3:9: BIM004: the length of 'name' (2000 characters) exceeds the limit "
     "of 1024 characters\n"},
    {"tests/data/hostile/not-xml.xml",
     "1:1: BIM001: invalid document structure\n"},
    {"tests/data/hostile/nul-byte.xml",
     "2:17: BIM001: unexpected end of input\n"},
    {"tests/data/hostile/non-ascii-column.xml",
     "3:64: BIM103: reference to unknown goal 'N\xC3\xA4re'\n", true},
    {"tests/data/hostile/crlf.xml",
     "4:5: BIM002: value '0' must be greater than or equal to minInclusive "
     "facet value '1'\n"},
    {"tests/data/hostile/utf16-bom.xml",
     "3:3: BIM002: value '0' must be greater than or equal to minInclusive "
     "facet value '1'\n"},
};

class HostileFileTest : public ::testing::TestWithParam<HostileFile> {};

TEST_P(HostileFileTest, RefusedWithItsCodeAtItsLocation) {
  const HostileFile& file = GetParam();
  DiagnosticList list;
  auto start = std::chrono::steady_clock::now();
  LoadResult loaded = schema::LoadPlan(SourcePath(file.path), list);
  double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  ASSERT_TRUE(loaded.status.ok()) << loaded.status.message();
  std::vector<Diagnostic> diagnostics = list.Take();
  SortDiagnostics(diagnostics);
  EXPECT_EQ(Summary(diagnostics), file.expected) << file.path;
  EXPECT_EQ(loaded.plan.has_value(), file.plan) << file.path;
  EXPECT_LT(seconds, kQuickSeconds) << file.path;
}

std::string HostileName(const ::testing::TestParamInfo<HostileFile>& info) {
  return testing::TestNameFromPath(info.param.path);
}

INSTANTIATE_TEST_SUITE_P(DataFiles, HostileFileTest,
                         ::testing::ValuesIn(kHostileFiles), HostileName);

TEST(HostileFileTest, XxeDiagnosticLeaksNoFileContent) {
  DiagnosticList list;
  LoadResult loaded =
      schema::LoadPlan(SourcePath("tests/data/hostile/xxe-file.xml"), list);
  for (const Diagnostic& d : list.items()) {
    EXPECT_THAT(d.message, Not(HasSubstr("root:"))) << d.message;
  }
  EXPECT_FALSE(loaded.plan.has_value());
}

TEST(HostileFileTest, XIncludeIsNotProcessed) {
  DiagnosticList list;
  LoadResult loaded =
      schema::LoadPlan(SourcePath("tests/data/hostile/xinclude.xml"), list);
  EXPECT_FALSE(loaded.plan.has_value());
  std::vector<Diagnostic> diagnostics = list.Take();
  SortDiagnostics(diagnostics);
  ASSERT_FALSE(diagnostics.empty());
  EXPECT_EQ(diagnostics[0].loc, (SourceLoc{6, 5}));
  EXPECT_EQ(diagnostics[0].message,
            "no declaration found for element 'xi:include'");
  for (const Diagnostic& d : diagnostics) {
    EXPECT_EQ(d.code, Code::kSchemaViolation) << Summary({d});
    EXPECT_THAT(d.message, Not(HasSubstr("root:"))) << d.message;
  }
}

// ------------------------------------------- generated in memory

std::string NestedGoals(int depth) {
  std::string xml = "<plan name=\"deep\" format=\"1\">\n";
  for (int i = 0; i < depth; ++i) {
    xml += "<goal name=\"g" + std::to_string(i) + "\">";
  }
  for (int i = 0; i < depth; ++i) xml += "</goal>";
  return xml + "\n</plan>\n";
}

TEST(GeneratedHostileTest, HundredThousandNestedGoals) {
  Parsed parsed = Parse(NestedGoals(100'000));
  // <goal name="gN"> is 16 characters for N < 10, 17 below 100, 18 below
  // 1000; the goal at nesting depth 257 (plan is depth 1) is g255, at
  // column 10*16 + 90*17 + 155*18 + 1.
  EXPECT_EQ(Summary(parsed.diagnostics),
            "2:4481: BIM004: element nesting depth exceeds the limit of 256\n");
  EXPECT_FALSE(parsed.plan.has_value());
  EXPECT_LT(parsed.seconds, kQuickSeconds);
}

TEST(GeneratedHostileTest, HundredThousandNestedAnds) {
  const int depth = 100'000;
  std::string xml = "<plan name=\"deep\" format=\"1\">\n<goal name=\"M\">";
  xml += "<condition>";
  for (int i = 0; i < depth; ++i) xml += "<and>";
  for (int i = 0; i < depth; ++i) xml += "</and>";
  xml += "</condition></goal>\n</plan>\n";
  Parsed parsed = Parse(xml);
  // plan, goal and condition are depths 1-3; the <and> at depth 257 is
  // the 254th, at column 27 + 253*5.
  EXPECT_EQ(Summary(parsed.diagnostics),
            "2:1292: BIM004: element nesting depth exceeds the limit of 256\n");
  EXPECT_FALSE(parsed.plan.has_value());
  EXPECT_LT(parsed.seconds, kQuickSeconds);
}

// Name length counts characters, not bytes: 1024 two-byte characters are
// within the limit, 1025 are not, and a reference is a name too.
TEST(GeneratedHostileTest, NameLengthIsCountedInCharacters) {
  auto plan = [](size_t characters) {
    std::string name;
    for (size_t i = 0; i < characters; ++i) name += "\xC3\xA9";  // é
    return "<plan name=\"P\" format=\"1\">\n<goal name=\"M\">\n"
           "<goal name=\"" +
           name +
           "\"><operation><surface/></operation></goal>\n"
           "<goal name=\"B\"><dependency ref=\"" +
           name +
           "\"/><operation><surface/></operation></goal>\n"
           "</goal>\n</plan>\n";
  };
  Parsed within = Parse(plan(1024));
  EXPECT_EQ(Summary(within.diagnostics), "");
  EXPECT_TRUE(within.plan.has_value());
  Parsed beyond = Parse(plan(1025));
  EXPECT_EQ(Summary(beyond.diagnostics),
            "3:7: BIM004: the length of 'name' (1025 characters) exceeds the "
            "limit of 1024 characters\n"
            "4:28: BIM004: the length of 'ref' (1025 characters) exceeds the "
            "limit of 1024 characters\n");
  EXPECT_FALSE(beyond.plan.has_value());
}

TEST(GeneratedHostileTest, TwoRootElements) {
  Parsed parsed = Parse(
      "<plan name=\"a\" format=\"1\"><goal name=\"M\"><operation><surface/>"
      "</operation></goal></plan>\n<plan name=\"b\" format=\"1\"/>\n");
  EXPECT_EQ(Summary(parsed.diagnostics),
            "2:1: BIM001: comment or processing instruction expected\n");
  EXPECT_FALSE(parsed.plan.has_value());
}

TEST(GeneratedHostileTest, EmptyDocument) {
  const std::string expected =
      "1:1: BIM001: the document is empty: a plan starts with a <plan> "
      "element\n";
  EXPECT_EQ(Summary(Parse("").diagnostics), expected);
  EXPECT_EQ(Summary(Parse(" \n\t\r\n").diagnostics), expected);

  DiagnosticList list;
  LoadResult loaded = schema::LoadPlan(
      SourcePath("tests/data/frontend/bim001-empty-file.xml"), list);
  ASSERT_TRUE(loaded.status.ok());
  EXPECT_EQ(Summary(list.items()), expected);
  EXPECT_FALSE(loaded.plan.has_value());
}

TEST(GeneratedHostileTest, FormatTwoIsBim005AndNoSchemaError) {
  // Unknown element, out-of-range id-bits and priority: none reported.
  Parsed parsed = Parse(
      "<plan name=\"future\" format=\"2\" id-bits=\"64\">\n"
      "  <goal name=\"M\" priority=\"99\"><rendezvous/></goal>\n"
      "</plan>\n");
  EXPECT_EQ(Summary(parsed.diagnostics),
            "1:21: BIM005: unsupported plan format '2' (this biimaps reads "
            "format 1)\n");
  EXPECT_FALSE(parsed.plan.has_value());
}

TEST(GeneratedHostileTest, RandomBytesAreNotWellFormed) {
  std::mt19937 rng(1234);
  for (int round = 0; round < 200; ++round) {
    std::string bytes(1 + rng() % 2048, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() & 0xFF);
    Parsed parsed = Parse(bytes);
    ASSERT_EQ(parsed.diagnostics.size(), 1u) << "round " << round << "\n"
                                             << Summary(parsed.diagnostics);
    EXPECT_EQ(parsed.diagnostics[0].code, Code::kXmlNotWellFormed)
        << "round " << round;
    EXPECT_FALSE(parsed.plan.has_value());
    EXPECT_LT(parsed.seconds, kQuickSeconds);
  }
}

// ------------------------------------------------------- no network

// A TCP listener on 127.0.0.1 at a free port: any fetch the parser tried
// would show up as a connection.
class LoopbackListener {
 public:
  LoopbackListener() {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;
    socklen_t len = sizeof addr;
    if (fd_ < 0 ||
        ::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        ::listen(fd_, 16) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
      return;
    }
    port_ = ntohs(addr.sin_port);
  }
  ~LoopbackListener() {
    if (fd_ >= 0) ::close(fd_);
  }
  LoopbackListener(const LoopbackListener&) = delete;
  LoopbackListener& operator=(const LoopbackListener&) = delete;

  [[nodiscard]] uint16_t port() const { return port_; }

  // Accepts and drops pending connections (so a client that did connect
  // fails instead of waiting for an answer); returns how many there were.
  int DropPending() {
    int count = 0;
    for (;;) {
      int c = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
      if (c < 0) return count;
      ::close(c);
      ++count;
    }
  }
  [[nodiscard]] bool Readable(int timeout_ms) const {
    pollfd p{fd_, POLLIN, 0};
    return ::poll(&p, 1, timeout_ms) > 0;
  }

 private:
  int fd_ = -1;
  uint16_t port_ = 0;
};

// Parses `xml` on another thread while watching the listener.
Parsed ParseWatching(const std::string& xml, LoopbackListener& listener,
                     int& connections) {
  std::atomic<bool> done{false};
  Parsed parsed;
  std::thread parser([&] {
    parsed = Parse(xml);
    done = true;
  });
  connections = 0;
  while (!done) {
    if (listener.Readable(10)) connections += listener.DropPending();
  }
  parser.join();
  connections += listener.DropPending();
  return parsed;
}

struct NetworkCase {
  std::string_view name;
  std::string_view xml;  // "PORT" is replaced by the listener's port
  std::string_view expected;
};

const NetworkCase kNetworkCases[] = {
    {"general external entity",
     "<?xml version=\"1.0\"?>\n"
     "<!DOCTYPE plan [<!ENTITY ext SYSTEM \"http://127.0.0.1:PORT/e\">]>\n"
     "<plan name=\"x\" format=\"1\"><goal name=\"M\">&ext;<operation>"
     "<surface/></operation></goal></plan>\n",
     kDoctype},
    {"external DTD",
     "<?xml version=\"1.0\"?>\n"
     "<!DOCTYPE plan SYSTEM \"http://127.0.0.1:PORT/plan.dtd\">\n"
     "<plan name=\"x\" format=\"1\"><goal name=\"M\"><operation><surface/>"
     "</operation></goal></plan>\n",
     kDoctype},
    {"parameter entity",
     "<?xml version=\"1.0\"?>\n"
     "<!DOCTYPE plan [<!ENTITY % p SYSTEM \"http://127.0.0.1:PORT/p\"> %p;]>\n"
     "<plan name=\"x\" format=\"1\"><goal name=\"M\"><operation><surface/>"
     "</operation></goal></plan>\n",
     kDoctype},
    {"entity in attribute",
     "<?xml version=\"1.0\"?>\n"
     "<!DOCTYPE plan [<!ENTITY n SYSTEM \"http://127.0.0.1:PORT/n\">]>\n"
     "<plan name=\"&n;\" format=\"1\"><goal name=\"M\"><operation>"
     "<surface/></operation></goal></plan>\n",
     kDoctype},
    {"schemaLocation hint",
     "<?xml version=\"1.0\"?>\n"
     "<plan xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
     "      xsi:noNamespaceSchemaLocation=\"http://127.0.0.1:PORT/s.xsd\"\n"
     "      name=\"x\" format=\"1\"><goal name=\"M\"><operation><surface/>"
     "</operation></goal></plan>\n",
     ""},
    {"stylesheet processing instruction",
     "<?xml version=\"1.0\"?>\n"
     "<?xml-stylesheet type=\"text/xsl\" href=\"http://127.0.0.1:PORT/x\"?>\n"
     "<plan name=\"x\" format=\"1\"><goal name=\"M\"><operation><surface/>"
     "</operation></goal></plan>\n",
     ""},
};

std::string WithPort(std::string_view xml, uint16_t port) {
  std::string out(xml);
  const std::string port_text = std::to_string(port);
  for (size_t at = out.find("PORT"); at != std::string::npos;
       at = out.find("PORT", at)) {
    out.replace(at, 4, port_text);
  }
  return out;
}

TEST(NetworkTest, NothingIsFetched) {
  // A fetch through a proxy would never reach the listener: go direct.
  for (const char* proxy : {"http_proxy", "HTTP_PROXY", "https_proxy",
                            "HTTPS_PROXY", "all_proxy", "ALL_PROXY"}) {
    ::unsetenv(proxy);
  }
  LoopbackListener listener;
  ASSERT_NE(listener.port(), 0) << "cannot listen on 127.0.0.1";
  for (const NetworkCase& c : kNetworkCases) {
    int connections = -1;
    Parsed parsed =
        ParseWatching(WithPort(c.xml, listener.port()), listener, connections);
    EXPECT_EQ(connections, 0) << c.name << ": the parser connected";
    EXPECT_EQ(Summary(parsed.diagnostics), c.expected) << c.name;
    EXPECT_EQ(parsed.plan.has_value(), c.expected.empty()) << c.name;
  }
}

// The listener itself works: a real connection is seen, so the test
// above cannot pass just because nothing was listening.
TEST(NetworkTest, ListenerSeesARealConnection) {
  LoopbackListener listener;
  ASSERT_NE(listener.port(), 0);
  int client = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  ASSERT_GE(client, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(listener.port());
  ASSERT_EQ(::connect(client, reinterpret_cast<sockaddr*>(&addr), sizeof addr),
            0);
  EXPECT_TRUE(listener.Readable(1000));
  EXPECT_EQ(listener.DropPending(), 1);
  ::close(client);
}

}  // namespace
}  // namespace biimaps
