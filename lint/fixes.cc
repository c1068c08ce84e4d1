// SPDX-License-Identifier: Apache-2.0
#include "lint/fixes.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "compiler/source_loc.h"
#include "compiler/spelling.h"

namespace biimaps::lint {
namespace {

// The quoted name in a message: "reference to unknown goal 'X'" -> X.
std::string_view QuotedName(std::string_view message) {
  const size_t open = message.find('\'');
  const size_t close = message.rfind('\'');
  if (open == std::string_view::npos || close <= open) return {};
  return message.substr(open + 1, close - open - 1);
}

// The end of the start tag that begins at xml[at] ('<'): just past its
// '>', skipping quoted values; npos when it does not end.
size_t TagEnd(std::string_view xml, size_t at) {
  char quote = 0;
  for (size_t i = at + 1; i < xml.size(); ++i) {
    const char c = xml[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      return i + 1;
    }
  }
  return std::string_view::npos;
}

// Where the value of attribute `name` lies in the tag xml[begin, end).
std::optional<std::pair<size_t, size_t>> AttributeValue(std::string_view xml,
                                                        size_t begin,
                                                        size_t end,
                                                        std::string_view name) {
  std::string_view tag = xml.substr(begin, end - begin);
  for (size_t at = tag.find(name); at != std::string_view::npos;
       at = tag.find(name, at + 1)) {
    const bool word_start =
        at > 0 && (tag[at - 1] == ' ' || tag[at - 1] == '\t' ||
                   tag[at - 1] == '\n' || tag[at - 1] == '\r');
    size_t i = at + name.size();
    while (i < tag.size() && (tag[i] == ' ' || tag[i] == '\t')) ++i;
    if (!word_start || i >= tag.size() || tag[i] != '=') continue;
    ++i;
    while (i < tag.size() && (tag[i] == ' ' || tag[i] == '\t')) ++i;
    if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\'')) continue;
    const size_t close = tag.find(tag[i], i + 1);
    if (close == std::string_view::npos) return std::nullopt;
    return std::pair{begin + i + 1, begin + close};
  }
  return std::nullopt;
}

// The name="..." of every <goal> start tag, as written.
std::vector<std::string_view> GoalNames(std::string_view xml) {
  std::vector<std::string_view> names;
  for (size_t at = xml.find("<goal"); at != std::string_view::npos;
       at = xml.find("<goal", at + 1)) {
    const size_t next = at + 5;
    if (next >= xml.size() || std::string_view(" \t\r\n>/").find(xml[next]) ==
                                  std::string_view::npos) {
      continue;
    }
    const size_t end = TagEnd(xml, at);
    if (end == std::string_view::npos) break;
    if (auto value = AttributeValue(xml, at, end, "name")) {
      names.push_back(xml.substr(value->first, value->second - value->first));
    }
  }
  return names;
}

std::optional<Fix> FixUnknownGoal(std::string_view xml, size_t at,
                                  const Diagnostic& d) {
  const std::string_view unknown = QuotedName(d.message);
  const size_t end = TagEnd(xml, at);
  if (unknown.empty() || end == std::string_view::npos) return std::nullopt;
  auto value = AttributeValue(xml, at, end, "ref");
  if (!value ||
      xml.substr(value->first, value->second - value->first) != unknown) {
    return std::nullopt;  // written with entities, or the file changed
  }
  ClosestName closest(unknown);
  for (std::string_view name : GoalNames(xml)) closest.Consider(name);
  if (closest.close() != 1) return std::nullopt;
  return Fix{d.code,
             d.loc,
             fmt::format("'{}' -> '{}'", unknown, closest.best()),
             {{value->first, value->second, closest.best()}}};
}

std::optional<Fix> FixUnusedDefinition(std::string_view xml, size_t at,
                                       const Diagnostic& d) {
  const size_t tag_end = TagEnd(xml, at);
  if (tag_end == std::string_view::npos) return std::nullopt;
  auto value = AttributeValue(xml, at, tag_end, "name");
  if (!value || xml.substr(value->first, value->second - value->first) !=
                    QuotedName(d.message)) {
    return std::nullopt;
  }
  size_t end = tag_end;
  if (xml[tag_end - 2] != '/') {  // <number ...>...</number>
    size_t name_end = at + 1;
    while (name_end < tag_end &&
           std::string_view(" \t\r\n/>").find(xml[name_end]) ==
               std::string_view::npos) {
      ++name_end;
    }
    const std::string close =
        "</" + std::string(xml.substr(at + 1, name_end - at - 1));
    const size_t found = xml.find(close, tag_end);
    if (found == std::string_view::npos) return std::nullopt;
    end = xml.find('>', found);
    if (end == std::string_view::npos) return std::nullopt;
    ++end;
  }
  // Alone on its line: the line goes too.
  size_t begin = at;
  const size_t line_start = xml.rfind('\n', at == 0 ? 0 : at - 1);
  const size_t first =
      line_start == std::string_view::npos ? 0 : line_start + 1;
  const size_t after = xml.find_first_not_of(" \t\r", end);
  if (xml.substr(first, at - first).find_first_not_of(" \t") ==
          std::string_view::npos &&
      (after == std::string_view::npos || xml[after] == '\n')) {
    begin = first;
    end = after == std::string_view::npos ? xml.size() : after + 1;
  }
  return Fix{
      d.code,
      d.loc,
      fmt::format("removed unused definition '{}'", QuotedName(d.message)),
      {{begin, end, ""}}};
}

}  // namespace

std::vector<Fix> FixesFor(std::string_view xml,
                          std::span<const Diagnostic> diagnostics) {
  const LineMap lines(xml);
  std::vector<Fix> fixes;
  for (const Diagnostic& d : diagnostics) {
    if (!d.loc.valid() || d.loc.line > lines.line_count()) continue;
    size_t at = lines.OffsetOf(d.loc);
    // A finding on an attribute (BIM103 is reported at its ref="..."):
    // the fix starts from the tag the attribute is in.
    if (at < xml.size() && xml[at] != '<') {
      const size_t open = xml.rfind('<', at);
      const size_t close = xml.rfind('>', at);
      at = open != std::string_view::npos &&
                   (close == std::string_view::npos || close < open)
               ? open
               : std::string_view::npos;
    }
    if (at >= xml.size() || xml[at] != '<') continue;
    std::optional<Fix> fix;
    if (d.code == Code::kUnknownGoal) fix = FixUnknownGoal(xml, at, d);
    if (d.code == Code::kUnusedDefinition)
      fix = FixUnusedDefinition(xml, at, d);
    if (fix) fixes.push_back(std::move(*fix));
  }
  std::stable_sort(fixes.begin(), fixes.end(), [](const Fix& a, const Fix& b) {
    return a.edits.front().begin < b.edits.front().begin;
  });
  std::vector<Fix> kept;
  for (Fix& fix : fixes) {
    if (!kept.empty() &&
        kept.back().edits.back().end > fix.edits.front().begin) {
      continue;
    }
    kept.push_back(std::move(fix));
  }
  return kept;
}

std::string ApplyFixes(std::string_view xml, std::span<const Fix> fixes) {
  std::string out;
  size_t at = 0;
  for (const Fix& fix : fixes) {
    for (const TextEdit& edit : fix.edits) {
      out.append(xml.substr(at, edit.begin - at));
      out += edit.replacement;
      at = edit.end;
    }
  }
  out.append(xml.substr(at));
  return out;
}

namespace {

// Lines with their terminators, so a last line without one is seen.
std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    end = end == std::string_view::npos ? text.size() : end + 1;
    lines.push_back(text.substr(at, end - at));
    at = end;
  }
  return lines;
}

enum class Op : char { kSame = ' ', kDelete = '-', kInsert = '+' };

// The script that keeps the common first and last lines and replaces the
// rest: for when the shortest one would take too much memory to find.
std::vector<Op> CoarseScript(const std::vector<std::string_view>& a,
                             const std::vector<std::string_view>& b) {
  size_t head = 0;
  while (head < a.size() && head < b.size() && a[head] == b[head]) ++head;
  size_t tail = 0;
  while (tail < a.size() - head && tail < b.size() - head &&
         a[a.size() - 1 - tail] == b[b.size() - 1 - tail]) {
    ++tail;
  }
  std::vector<Op> ops(head, Op::kSame);
  ops.insert(ops.end(), a.size() - head - tail, Op::kDelete);
  ops.insert(ops.end(), b.size() - head - tail, Op::kInsert);
  ops.insert(ops.end(), tail, Op::kSame);
  return ops;
}

// Myers' O((N+M)D) shortest edit script over lines: fast for the few
// edits a fix makes, whatever the file's length.
std::vector<Op> EditScript(const std::vector<std::string_view>& a,
                           const std::vector<std::string_view>& b) {
  const auto n = static_cast<long>(a.size());
  const auto m = static_cast<long>(b.size());
  const long offset = n + m + 1;
  std::vector<long> v(2 * offset + 1, 0);
  std::vector<std::vector<long>> trace;
  constexpr size_t kMaxTraceEntries = size_t{1} << 25;
  for (long d = 0; d <= n + m; ++d) {
    if ((trace.size() + 1) * v.size() > kMaxTraceEntries) {
      return CoarseScript(a, b);
    }
    trace.push_back(v);
    for (long k = -d; k <= d; k += 2) {
      long x = (k == -d || (k != d && v[offset + k - 1] < v[offset + k + 1]))
                   ? v[offset + k + 1]
                   : v[offset + k - 1] + 1;
      long y = x - k;
      while (x < n && y < m && a[x] == b[y]) ++x, ++y;
      v[offset + k] = x;
      if (x >= n && y >= m) {
        trace.push_back(v);
        // Walk back through the saved frontiers.
        std::vector<Op> ops;
        long cx = n;
        long cy = m;
        for (long e = d; e > 0; --e) {
          const std::vector<long>& prev = trace[e];
          const long ck = cx - cy;
          const bool down = ck == -e || (ck != e && prev[offset + ck - 1] <
                                                        prev[offset + ck + 1]);
          const long pk = down ? ck + 1 : ck - 1;
          const long px = prev[offset + pk];
          const long py = px - pk;
          while (cx > px + (down ? 0 : 1) && cy > py + (down ? 1 : 0)) {
            ops.push_back(Op::kSame), --cx, --cy;
          }
          ops.push_back(down ? Op::kInsert : Op::kDelete);
          cx = px;
          cy = py;
        }
        while (cx > 0 && cy > 0) ops.push_back(Op::kSame), --cx, --cy;
        std::reverse(ops.begin(), ops.end());
        return ops;
      }
    }
  }
  return {};
}

void AppendLine(std::string& out, char mark, std::string_view line) {
  out += mark;
  out.append(line);
  if (line.empty() || line.back() != '\n') {
    out += "\n\\ No newline at end of file\n";
  }
}

}  // namespace

std::string UnifiedDiff(std::string_view name, std::string_view before,
                        std::string_view after) {
  if (before == after) return {};
  const std::vector<std::string_view> a = SplitLines(before);
  const std::vector<std::string_view> b = SplitLines(after);
  const std::vector<Op> ops = EditScript(a, b);
  constexpr size_t kContext = 3;
  std::string out = fmt::format("--- a/{}\n+++ b/{}\n", name, name);
  size_t i = 0;
  while (i < ops.size()) {
    if (ops[i] == Op::kSame) {
      ++i;
      continue;
    }
    // A hunk: from kContext before this change to kContext after the
    // last change that is at most 2 * kContext unchanged lines later.
    size_t start = i >= kContext ? i - kContext : 0;
    size_t end = i;
    size_t same_run = 0;
    for (size_t j = i; j < ops.size(); ++j) {
      same_run = ops[j] == Op::kSame ? same_run + 1 : 0;
      if (same_run > 2 * kContext) break;
      if (ops[j] != Op::kSame) end = j + 1;
    }
    end = std::min(ops.size(), end + kContext);
    // Line numbers where the hunk starts in either text.
    size_t la = 0;
    size_t lb = 0;
    for (size_t j = 0; j < start; ++j) {
      if (ops[j] != Op::kInsert) ++la;
      if (ops[j] != Op::kDelete) ++lb;
    }
    size_t ca = 0;
    size_t cb = 0;
    std::string body;
    for (size_t j = start; j < end; ++j) {
      const Op op = ops[j];
      if (op != Op::kInsert)
        AppendLine(body, static_cast<char>(op), a[la + ca++]);
      if (op == Op::kInsert) AppendLine(body, '+', b[lb + cb]);
      if (op != Op::kDelete) ++cb;
    }
    out += fmt::format("@@ -{},{} +{},{} @@\n", ca == 0 ? la : la + 1, ca,
                       cb == 0 ? lb : lb + 1, cb);
    out += body;
    i = end;
  }
  return out;
}

}  // namespace biimaps::lint
