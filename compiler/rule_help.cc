// SPDX-License-Identifier: Apache-2.0
#include "compiler/rule_help.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>

namespace biimaps {
namespace {

// Raw-string examples start and end with a newline so the .def reads well;
// the table holds them without.
constexpr std::string_view TrimNewlines(std::string_view text) {
  while (!text.empty() && (text.front() == '\n' || text.front() == '\r')) {
    text.remove_prefix(1);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) {
    text.remove_suffix(1);
  }
  return text;
}

constexpr bool IsCode(int number) {
  switch (number) {
#define BIIMAPS_DIAG(number, name, severity, phase, slug, summary, format) \
  case number:                                                             \
    return true;
#include "compiler/diagnostics.def"
#undef BIIMAPS_DIAG
    default:
      return false;
  }
}

#define BIIMAPS_RULE_HELP(number, explanation, fix, bad, good)               \
  static_assert(IsCode(number), "rule_help.def: " #number " is not a code"); \
  constexpr RuleHelp kHelp##number{static_cast<Code>(number), explanation,   \
                                   fix, TrimNewlines(bad),                   \
                                   TrimNewlines(good)};
#include "compiler/rule_help.def"
#undef BIIMAPS_RULE_HELP

constexpr std::array kRuleHelp = {
#define BIIMAPS_RULE_HELP(number, explanation, fix, bad, good) kHelp##number,
#include "compiler/rule_help.def"
#undef BIIMAPS_RULE_HELP
};

constexpr bool HelpIsSorted() {
  for (size_t i = 1; i < kRuleHelp.size(); ++i) {
    if (kRuleHelp[i - 1].code >= kRuleHelp[i].code) return false;
  }
  return true;
}
static_assert(HelpIsSorted(),
              "rule_help.def rows must be in code order, one per code");

}  // namespace

std::span<const RuleHelp> AllRuleHelp() { return kRuleHelp; }

const RuleHelp* FindRuleHelp(Code code) {
  const auto* it = std::lower_bound(
      kRuleHelp.begin(), kRuleHelp.end(), code,
      [](const RuleHelp& row, Code c) { return row.code < c; });
  if (it == kRuleHelp.end() || it->code != code) return nullptr;
  return &*it;
}

std::string RuleDocsUri(Code code) {
  std::string anchor = CodeName(code);
  for (char& c : anchor) c = static_cast<char>(std::tolower(c));
  return fmt::format("{}/diagnostics.md#{}-{}", BIIMAPS_DOCS_URL, anchor,
                     RuleOf(code).slug);
}

}  // namespace biimaps
