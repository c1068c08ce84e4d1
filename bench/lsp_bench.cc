// SPDX-License-Identifier: Apache-2.0
// lsp_bench: a scripted client for `biimaps lsp` (docs/performance.md,
// "Language server"). It opens PLAN, then times, over real pipes:
//  - one-character edits (incremental didChange, one every --gap ms, as a
//    typist would) until the publishDiagnostics of that version arrives.
//    --edit priority (the default) types over a goal's one-digit priority
//    (toggled with 6, or 5 if it is 6), which the server patches into the last
//    plan (lsp/plan_patch.h); --edit coordinate types over the first digit of
//    an operation's x coordinate, which takes the general path: the plan
//    rebuilt and every check run (docs/editors.md, "Edit speed");
//  - hover and definition requests on a goal reference.
// Prints median, min and max of each, and the load average.
//
// With --ab, a paired comparison of edit times instead: two servers, A
// started with the flag --a names (default --no-incremental: every version
// analysed from scratch, lsp/incremental.h off; --validate-every-edit: the
// schema check on every version too) and B as editors start it, get the
// same edits, in alternating order (A first on even edits, B
// first on odd ones), so both see the same load; it prints each one's
// median and min-max, the median and min-max of the per-edit differences
// A - B, and the load average before and after. --a-binary PATH starts A
// from another build of biimaps (the one before a change: old against new
// in one run), and --a none starts A without a flag.
//
//   lsp_bench BIIMAPS PLAN [--edits N] [--requests N] [--gap MS] [--ab 1]
//             [--a FLAG] [--a-binary PATH] [--edit priority|coordinate]
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "lsp/json_rpc.h"

namespace {

using biimaps::lsp::Json;
using Clock = std::chrono::steady_clock;

class Server {
 public:
  explicit Server(const std::string& binary, const char* flag = nullptr) {
    int in[2];
    int out[2];
    if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(in[0], 0);
      ::dup2(out[1], 1);
      ::execl(binary.c_str(), binary.c_str(), "lsp", flag, nullptr);
      ::_exit(127);
    }
    ::close(in[0]);
    ::close(out[1]);
    to_ = in[1];
    from_ = out[0];
  }
  ~Server() {
    ::close(to_);
    ::close(from_);
    ::waitpid(pid_, nullptr, 0);
  }
  void Send(const Json& m) {
    std::ostringstream s;
    biimaps::lsp::WriteFrame(s, m);
    std::string bytes = s.str();
    for (size_t done = 0; done < bytes.size();) {
      ssize_t n = ::write(to_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) return;
      done += static_cast<size_t>(n);
    }
  }
  // The next message; null JSON when the server is gone.
  Json Next() {
    while (true) {
      std::istringstream in(buffer_);
      biimaps::lsp::Frame frame = biimaps::lsp::ReadFrame(in);
      if (frame.status == biimaps::lsp::Frame::Status::kOk) {
        buffer_.erase(0, static_cast<size_t>(std::streamoff(in.tellg())));
        return Json::parse(frame.body);
      }
      char chunk[1 << 16];
      ssize_t n = ::read(from_, chunk, sizeof chunk);
      if (n <= 0) return nullptr;
      buffer_.append(chunk, static_cast<size_t>(n));
    }
  }
  template <typename Pred>
  Json WaitFor(Pred pred) {
    while (true) {
      Json m = Next();
      if (m.is_null() || pred(m)) return m;
    }
  }

 private:
  pid_t pid_ = -1;
  int to_ = -1;
  int from_ = -1;
  std::string buffer_;
};

double Ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

void Report(const char* what, std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  std::printf("%-32s n=%zu  median %.2f ms  min %.2f  max %.2f\n", what,
              ms.size(), ms[ms.size() / 2], ms.front(), ms.back());
}

// Line and column (0-based, ASCII plans) of the first `text` at or after
// line `from`.
bool Find(const std::vector<std::string>& lines, const std::string& text,
          size_t from, uint32_t& line, uint32_t& column) {
  for (size_t i = from; i < lines.size(); ++i) {
    size_t at = lines[i].find(text);
    if (at == std::string::npos) continue;
    line = static_cast<uint32_t>(i);
    column = static_cast<uint32_t>(at);
    return true;
  }
  return false;
}

Json Position(uint32_t line, uint32_t column) {
  return {{"line", line}, {"character", column}};
}

const char* kUri = "file:///bench/plan.xml";

std::string LoadAverage() {
  std::ifstream load("/proc/loadavg");
  std::string loadavg;
  std::getline(load, loadavg);
  return loadavg;
}

auto Published(int version) {
  return [version](const Json& m) {
    return m.value("method", "") == "textDocument/publishDiagnostics" &&
           m["params"].value("version", -1) == version;
  };
}

// Initialize, open `text` as version 1 and wait for its diagnostics.
void OpenPlan(Server& server, const std::string& text) {
  server.Send({{"jsonrpc", "2.0"},
               {"id", 1},
               {"method", "initialize"},
               {"params", {{"capabilities", Json::object()}}}});
  server.WaitFor([](const Json& m) { return m.contains("id"); });
  server.Send({{"jsonrpc", "2.0"},
               {"method", "textDocument/didOpen"},
               {"params",
                {{"textDocument",
                  {{"uri", kUri},
                   {"languageId", "xml"},
                   {"version", 1},
                   {"text", text}}}}}});
  server.WaitFor(Published(1));
}

// One incremental edit (the character at line, column becomes `digit`)
// to `version`; the time until that version's diagnostics arrive.
double EditOnce(Server& server, int version, uint32_t line, uint32_t column,
                const std::string& digit) {
  auto start = Clock::now();
  Json range = {{"start", Position(line, column)},
                {"end", Position(line, column + 1)}};
  Json change = {{"range", range}, {"text", digit}};
  Json params = {{"textDocument", {{"uri", kUri}, {"version", version}}},
                 {"contentChanges", Json::array({change})}};
  server.Send({{"jsonrpc", "2.0"},
               {"method", "textDocument/didChange"},
               {"params", params}});
  server.WaitFor(Published(version));
  return Ms(Clock::now() - start);
}

void Stop(Server& server) {
  server.Send({{"jsonrpc", "2.0"}, {"id", 2}, {"method", "shutdown"}});
  server.WaitFor(
      [](const Json& m) { return m.contains("id") && m["id"] == 2; });
  server.Send({{"jsonrpc", "2.0"}, {"method", "exit"}});
}

// The paired A/B run of --ab (see the top of the file).
// Where the edits type, and the two characters they alternate between.
struct EditSpot {
  uint32_t line = 0;
  uint32_t column = 0;
  std::string first;   // typed on even edits
  std::string second;  // typed on odd edits: the character as written
};

int PairedEdits(const char* binary, const std::string& a_binary,
                const std::string& a_flag, const std::string& text, int edits,
                int gap_ms, const EditSpot& spot) {
  const uint32_t line = spot.line;
  const uint32_t column = spot.column;
  std::printf("load average before: %s\n", LoadAverage().c_str());
  Server a(a_binary.empty() ? binary : a_binary,
           a_flag == "none" ? nullptr : a_flag.c_str());
  Server b(binary);
  OpenPlan(a, text);
  OpenPlan(b, text);
  std::vector<double> a_ms, b_ms, diff_ms;
  for (int k = 0; k < edits; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(gap_ms));
    const int version = k + 2;
    const std::string& digit = (k % 2 == 0) ? spot.first : spot.second;
    double ta = 0;
    double tb = 0;
    if (k % 2 == 0) {
      ta = EditOnce(a, version, line, column, digit);
      tb = EditOnce(b, version, line, column, digit);
    } else {
      tb = EditOnce(b, version, line, column, digit);
      ta = EditOnce(a, version, line, column, digit);
    }
    a_ms.push_back(ta);
    b_ms.push_back(tb);
    diff_ms.push_back(ta - tb);
  }
  Report(("A " + a_binary + " " + a_flag).c_str(), a_ms);
  Report("B default", b_ms);
  Report("A - B, per edit", diff_ms);
  Stop(a);
  Stop(b);
  std::printf("load average after: %s\n", LoadAverage().c_str());
  return 0;
}

// The edit spot of --edit: a one-digit priority, so that toggling it
// between 5 and 6 keeps the plan valid (the template's priority="10" would
// become an invalid 60); or the first digit of an inline coordinate's x,
// toggled with its neighbour digit (any digit keeps the number valid).
bool FindEditSpot(const std::vector<std::string>& lines, bool priority,
                  EditSpot& spot) {
  const char* needle = priority ? "priority=\"" : "<coordinate x=\"";
  const uint32_t skip = priority ? 10 : 15;
  for (size_t from = 0; Find(lines, needle, from, spot.line, spot.column);
       from = spot.line + 1) {
    const std::string& l = lines[spot.line];
    const size_t at = spot.column + skip;
    if (at + 1 >= l.size() || l[at] < '0' || l[at] > '9') continue;
    if (priority && l[at + 1] != '"') continue;
    spot.column = static_cast<uint32_t>(at);
    spot.second = std::string(1, l[at]);
    spot.first =
        priority
            ? (l[at] == '6' ? "5" : "6")
            : std::string(1, static_cast<char>(l[at] == '9' ? '8' : l[at] + 1));
    return true;
  }
  return false;
}

int Run(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: lsp_bench BIIMAPS PLAN [--edits N] "
                 "[--requests N] [--gap MS] [--ab 1] [--a FLAG] "
                 "[--a-binary PATH] [--edit priority|coordinate]\n");
    return 2;
  }
  int edits = 30;
  int requests = 100;
  int gap_ms = 150;
  bool ab = false;
  std::string a_flag = "--no-incremental";
  std::string a_binary;
  std::string edit_kind = "priority";
  for (int i = 3; i + 1 < argc; i += 2) {
    std::string flag = argv[i];
    if (flag == "--a") a_flag = argv[i + 1];
    if (flag == "--a-binary") a_binary = argv[i + 1];
    if (flag == "--edit") edit_kind = argv[i + 1];
    int value = std::atoi(argv[i + 1]);
    if (flag == "--edits") edits = value;
    if (flag == "--requests") requests = value;
    if (flag == "--gap") gap_ms = value;
    if (flag == "--ab") ab = value != 0;
  }
  std::ifstream file(argv[2]);
  std::stringstream slurp;
  slurp << file.rdbuf();
  const std::string text = slurp.str();
  std::vector<std::string> lines;
  std::istringstream split(text);
  for (std::string l; std::getline(split, l);) lines.push_back(l);
  EditSpot spot;
  if (edit_kind != "priority" && edit_kind != "coordinate") {
    std::fprintf(stderr, "lsp_bench: --edit takes priority or coordinate\n");
    return 2;
  }
  if (!FindEditSpot(lines, edit_kind == "priority", spot)) {
    std::fprintf(stderr,
                 "lsp_bench: the plan needs a one-digit priority attribute "
                 "(--edit priority) or a <coordinate x=\"D...\"> with a "
                 "digit first (--edit coordinate)\n");
    return 2;
  }
  uint32_t rline = 0, rcol = 0;
  if (!Find(lines, "<dependency ref=\"", 0, rline, rcol)) {
    std::fprintf(stderr,
                 "lsp_bench: the plan needs a <dependency ref=\"...\">\n");
    return 2;
  }
  rcol += 18;  // inside the name
  if (ab) {
    return PairedEdits(argv[1], a_binary, a_flag, text, edits, gap_ms, spot);
  }
  const std::string uri = kUri;
  Server server(argv[1]);
  auto t0 = Clock::now();
  OpenPlan(server, text);
  std::printf("open and first diagnostics: %.1f ms (%zu bytes, %zu lines)\n",
              Ms(Clock::now() - t0), text.size(), lines.size());
  std::vector<double> edit_ms;
  for (int k = 0; k < edits; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(gap_ms));
    edit_ms.push_back(EditOnce(server, k + 2, spot.line, spot.column,
                               k % 2 == 0 ? spot.first : spot.second));
  }
  std::vector<double> hover_ms, definition_ms;
  int id = 10;
  for (int k = 0; k < requests; ++k) {
    for (const char* method :
         {"textDocument/hover", "textDocument/definition"}) {
      const int this_id = ++id;
      auto start = Clock::now();
      server.Send({{"jsonrpc", "2.0"},
                   {"id", this_id},
                   {"method", method},
                   {"params",
                    {{"textDocument", {{"uri", uri}}},
                     {"position", Position(rline, rcol)}}}});
      Json r = server.WaitFor([this_id](const Json& m) {
        return m.contains("id") && m["id"] == this_id;
      });
      if (r.is_null() || r.contains("error") || r["result"].is_null()) {
        std::fprintf(stderr, "lsp_bench: %s failed\n", method);
        return 1;
      }
      (std::string(method) == "textDocument/hover" ? hover_ms : definition_ms)
          .push_back(Ms(Clock::now() - start));
    }
  }
  Report("one-character edit -> diagnostics", edit_ms);
  Report("hover", hover_ms);
  Report("definition", definition_ms);
  Stop(server);
  std::printf("load average: %s\n", LoadAverage().c_str());
  return 0;
}

}  // namespace

// What throws (a bad number in an option, a failed pipe) ends the run
// with its message and exit 1.
int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lsp_bench: %s\n", e.what());
    return 1;
  }
}
