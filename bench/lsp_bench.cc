// SPDX-License-Identifier: Apache-2.0
// lsp_bench: a scripted client for `biimaps lsp` (docs/performance.md,
// "Language server"). It opens PLAN, then times, over real pipes:
//  - one-character edits (incremental didChange, one every --gap ms, as a
//    typist would) until the publishDiagnostics of that version arrives,
//    each edit toggling the text between two versions (even edits make
//    the change, odd ones undo it). --edit KIND says where:
//      priority   (the default) a goal's one-digit priority typed over
//                 (5 <-> 6), which the server patches into the last plan
//                 (lsp/plan_patch.h);
//      coordinate the first digit of an operation's x coordinate typed
//                 over with the next digit;
//      name       the first character of a goal name that a
//                 <completed ref="..."> names (plangen's "G0.0") typed
//                 over with X: that reference is then unknown (BIM103);
//      ref        the last character of the first <completed ref="...">
//                 typed over (G0.0 -> G0.1, another goal);
//      space      a space inserted between a goal's name and its next
//                 attribute, then removed;
//      newline    a line break inserted into the indentation before a
//                 goal (between elements), then removed;
//      comment    a character inside the first comment typed over (a
//                 comment line is added at open when the plan has none);
//      break      the '>' of a goal's start tag deleted (the document is
//                 malformed), then typed again;
//    (docs/editors.md, "Edit speed", says what path each takes);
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
//             [--a FLAG] [--a-binary PATH] [--edit KIND]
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
const char* kKinds = "priority|coordinate|name|ref|space|newline|comment|break";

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

// One incremental change: the range [start, end) of the text becomes
// `text` (0-based lines and columns, ASCII plans).
struct Change {
  uint32_t line = 0;
  uint32_t column = 0;
  uint32_t end_line = 0;
  uint32_t end_column = 0;
  std::string text;
};

// Sends `change` as `version`; the time until that version's diagnostics
// arrive.
double EditOnce(Server& server, int version, const Change& c) {
  auto start = Clock::now();
  Json range = {{"start", Position(c.line, c.column)},
                {"end", Position(c.end_line, c.end_column)}};
  Json change = {{"range", range}, {"text", c.text}};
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

// Where the edits type: the change of even edits, then the one of odd
// edits, which puts the text back as it was.
struct EditSpot {
  Change first;
  Change second;
  [[nodiscard]] const Change& For(int k) const {
    return k % 2 == 0 ? first : second;
  }
};

// The paired A/B run of --ab (see the top of the file).
int PairedEdits(const char* binary, const std::string& a_binary,
                const std::string& a_flag, const std::string& text, int edits,
                int gap_ms, const EditSpot& spot) {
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
    double ta = 0;
    double tb = 0;
    if (k % 2 == 0) {
      ta = EditOnce(a, version, spot.For(k));
      tb = EditOnce(b, version, spot.For(k));
    } else {
      tb = EditOnce(b, version, spot.For(k));
      ta = EditOnce(a, version, spot.For(k));
    }
    a_ms.push_back(ta);
    b_ms.push_back(tb);
    diff_ms.push_back(ta - tb);
  }
  Report(("A " + a_binary + " " + a_flag).c_str(), a_ms);
  Report("B default", b_ms);
  Report("A - B, per edit", diff_ms);
  // Each direction alone (an edit and its undo may take different paths).
  for (int parity : {0, 1}) {
    std::vector<double> a_part, b_part;
    for (size_t k = parity; k < a_ms.size(); k += 2) {
      a_part.push_back(a_ms[k]);
      b_part.push_back(b_ms[k]);
    }
    if (a_part.empty()) continue;
    Report(parity == 0 ? "  A, the edit (even)" : "  A, and back (odd)",
           a_part);
    Report(parity == 0 ? "  B, the edit (even)" : "  B, and back (odd)",
           b_part);
  }
  Stop(a);
  Stop(b);
  std::printf("load average after: %s\n", LoadAverage().c_str());
  return 0;
}

// A change of the one character at `line`, `column` into `text`.
Change Replace(uint32_t line, uint32_t column, std::string text) {
  return {line, column, line, column + 1, std::move(text)};
}

// The same character typed over with `other` and back.
EditSpot Toggle(const std::vector<std::string>& lines, uint32_t line,
                uint32_t column, std::string other) {
  return {Replace(line, column, std::move(other)),
          Replace(line, column, std::string(1, lines[line][column]))};
}

// `text` (one line's worth, or "\n") inserted at line, column, then
// removed.
EditSpot Insert(uint32_t line, uint32_t column, const std::string& text) {
  Change insert{line, column, line, column, text};
  Change remove = text == "\n"
                      ? Change{line, column, line + 1, 0, ""}
                      : Change{line, column, line,
                               column + static_cast<uint32_t>(text.size()), ""};
  return {insert, remove};
}

// The first line holding `needle` whose character `skip` bytes after it
// passes `ok`: its line and the column of that character.
template <typename Pred>
bool FindAfter(const std::vector<std::string>& lines, const char* needle,
               uint32_t skip, Pred ok, uint32_t& line, uint32_t& column) {
  for (size_t from = 0; Find(lines, needle, from, line, column);
       from = line + 1) {
    const std::string& l = lines[line];
    const size_t at = column + skip;
    if (at < l.size() && ok(l, at)) {
      column = static_cast<uint32_t>(at);
      return true;
    }
  }
  return false;
}

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// A goal whose name a <completed ref="..."> elsewhere names (plangen's
// leaves "G<section>.<n>"): the line, and the column of the name's first
// character.
bool FindReferencedGoal(const std::vector<std::string>& lines, uint32_t& line,
                        uint32_t& column) {
  uint32_t ref_line = 0;
  uint32_t ref_column = 0;
  if (!Find(lines, "<completed ref=\"", 0, ref_line, ref_column)) {
    return false;
  }
  const std::string& l = lines[ref_line];
  const size_t begin = ref_column + 16;
  const size_t end = l.find('"', begin);
  if (end == std::string::npos || end == begin) return false;
  const std::string needle =
      "<goal name=\"" + l.substr(begin, end - begin) + "\"";
  if (!Find(lines, needle, 0, line, column)) return false;
  column += 12;
  return true;
}

// The spot of --edit KIND (see the top of the file); false when the plan
// has none.
bool FindEditSpot(const std::vector<std::string>& lines,
                  const std::string& kind, EditSpot& spot) {
  uint32_t line = 0;
  uint32_t column = 0;
  if (kind == "priority") {
    // A one-digit priority, so that 5 <-> 6 keeps the plan valid (the
    // template's priority="10" would become an invalid 60).
    auto one_digit = [](const std::string& l, size_t at) {
      return IsDigit(l[at]) && at + 1 < l.size() && l[at + 1] == '"';
    };
    if (!FindAfter(lines, "priority=\"", 10, one_digit, line, column)) {
      return false;
    }
    spot = Toggle(lines, line, column, lines[line][column] == '6' ? "5" : "6");
    return true;
  }
  if (kind == "coordinate") {
    auto digit = [](const std::string& l, size_t at) { return IsDigit(l[at]); };
    if (!FindAfter(lines, "<coordinate x=\"", 15, digit, line, column)) {
      return false;
    }
    const char c = lines[line][column];
    spot = Toggle(lines, line, column,
                  std::string(1, static_cast<char>(c == '9' ? '8' : c + 1)));
    return true;
  }
  if (kind == "name") {
    // The name's first character typed over: every reference to it is
    // then unknown (BIM103), and back.
    if (!FindReferencedGoal(lines, line, column)) return false;
    spot = Toggle(lines, line, column, lines[line][column] == 'X' ? "Y" : "X");
    return true;
  }
  if (kind == "ref") {
    // The last character of the first <completed ref="...">'s name.
    auto last = [](const std::string& l, size_t at) {
      return l.find('"', at) != std::string::npos;
    };
    if (!FindAfter(lines, "<completed ref=\"", 16, last, line, column)) {
      return false;
    }
    column = static_cast<uint32_t>(lines[line].find('"', column) - 1);
    const char c = lines[line][column];
    spot =
        Toggle(lines, line, column,
               std::string(
                   1, static_cast<char>(IsDigit(c) && c != '9' ? c + 1 : '0')));
    return true;
  }
  if (kind == "space" || kind == "break") {
    // Between a goal's name and its next attribute: a space inserted
    // after the name's closing quote and removed; or (break) the start
    // tag's '>' deleted and typed again.
    if (!Find(lines, "<goal name=\"", 0, line, column)) return false;
    const std::string& l = lines[line];
    if (kind == "space") {
      const size_t quote = l.find('"', column + 12);
      if (quote == std::string::npos) return false;
      spot = Insert(line, static_cast<uint32_t>(quote + 1), " ");
      return true;
    }
    const size_t close = l.find('>', column);
    if (close == std::string::npos) return false;
    const auto at = static_cast<uint32_t>(close);
    spot = {Change{line, at, line, at + 1, ""},
            Change{line, at, line, at, ">"}};
    return true;
  }
  if (kind == "newline") {
    // A line break in the indentation before a goal (between elements).
    if (!Find(lines, "<goal name=\"", 0, line, column) || column == 0) {
      return false;
    }
    spot = Insert(line, column - 1, "\n");
    return true;
  }
  if (kind == "comment") {
    // A character inside the first comment (Run adds one when the plan
    // has none) typed over and back.
    auto inside = [](const std::string& l, size_t at) {
      return l[at] != '-' && l[at] != ' ';
    };
    if (!FindAfter(lines, "<!-- ", 5, inside, line, column)) return false;
    spot = Toggle(lines, line, column, lines[line][column] == 'X' ? "Y" : "X");
    return true;
  }
  return false;
}

int Run(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: lsp_bench BIIMAPS PLAN [--edits N] "
                 "[--requests N] [--gap MS] [--ab 1] [--a FLAG] "
                 "[--a-binary PATH] [--edit %s]\n",
                 kKinds);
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
  std::string text = slurp.str();
  std::vector<std::string> lines;
  std::istringstream split(text);
  for (std::string l; std::getline(split, l);) lines.push_back(l);
  if (text.find("<!--") == std::string::npos && lines.size() > 1) {
    // --edit comment types in a comment: give a plan without one a line
    // of comment after its first line.
    text.insert(lines[0].size() + 1, "<!-- added by lsp_bench -->\n");
    lines.insert(lines.begin() + 1, "<!-- added by lsp_bench -->");
  }
  EditSpot spot;
  if (!FindEditSpot(lines, edit_kind, spot)) {
    std::fprintf(stderr,
                 "lsp_bench: --edit takes %s, and the plan needs a spot for "
                 "it (see the top of bench/lsp_bench.cc)\n",
                 kKinds);
    return 2;
  }
  std::printf("--edit %s: line %u, column %u, \"%s\" and back\n",
              edit_kind.c_str(), spot.first.line + 1, spot.first.column + 1,
              spot.first.text == "\n" ? "\\n" : spot.first.text.c_str());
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
  std::printf("load average before: %s\n", LoadAverage().c_str());
  Server server(argv[1]);
  auto t0 = Clock::now();
  OpenPlan(server, text);
  std::printf("open and first diagnostics: %.1f ms (%zu bytes, %zu lines)\n",
              Ms(Clock::now() - t0), text.size(), lines.size());
  std::vector<double> edit_ms, even_ms, odd_ms;
  for (int k = 0; k < edits; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(gap_ms));
    edit_ms.push_back(EditOnce(server, k + 2, spot.For(k)));
    (k % 2 == 0 ? even_ms : odd_ms).push_back(edit_ms.back());
  }
  // Hover and definition on the text as opened: an odd number of edits
  // is put back first, untimed.
  if (edits % 2 == 1) EditOnce(server, edits + 2, spot.second);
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
  if (!even_ms.empty()) Report("  the edit (even)", even_ms);
  if (!odd_ms.empty()) Report("  and back (odd)", odd_ms);
  Report("hover", hover_ms);
  Report("definition", definition_ms);
  Stop(server);
  std::printf("load average after: %s\n", LoadAverage().c_str());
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
