// SPDX-License-Identifier: Apache-2.0
#include "report/sarif_output.h"

#include <fmt/format.h>

#include <cctype>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>

#include "compiler/rule_help.h"
#include "report/rule_docs.h"

namespace biimaps::report {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kSchemaUri =
    "https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/"
    "sarif-schema-2.1.0.json";

std::string_view SarifLevel(Severity severity) {
  switch (severity) {
    case Severity::kError:
      return "error";
    case Severity::kWarning:
      return "warning";
    case Severity::kNote:
      return "note";
  }
  return "error";
}

bool IsUnreserved(unsigned char c) {
  return std::isalnum(c) != 0 || c == '-' || c == '.' || c == '_' || c == '~';
}

std::string PercentEncode(std::string_view text, bool keep_colon) {
  std::string out;
  for (char ch : text) {
    auto c = static_cast<unsigned char>(ch);
    if (IsUnreserved(c) || c == '/' || (keep_colon && c == ':')) {
      out += ch;
    } else {
      out += fmt::format("%{:02X}", c);
    }
  }
  return out;
}

std::string_view Trim(std::string_view text) {
  constexpr std::string_view kSpace = " \t\r\n\v\f";
  size_t begin = text.find_first_not_of(kSpace);
  if (begin == std::string_view::npos) return {};
  size_t end = text.find_last_not_of(kSpace);
  return text.substr(begin, end - begin + 1);
}

Json ArtifactLocation(const std::string& path) {
  bool relative = false;
  Json location;
  location["uri"] = ArtifactUri(path, relative);
  if (relative) location["uriBaseId"] = "SRCROOT";
  return location;
}

Json PhysicalLocation(const std::string& path, SourceLoc loc) {
  Json physical;
  physical["artifactLocation"] = ArtifactLocation(path);
  if (loc.valid()) {
    Json region;
    region["startLine"] = loc.line;
    if (loc.column > 0) region["startColumn"] = loc.column;
    physical["region"] = std::move(region);
  }
  return physical;
}

Json RuleJson(const Rule& rule) {
  Json json;
  json["id"] = CodeName(rule.code);
  json["name"] = rule.slug;
  json["shortDescription"] = Json{{"text", rule.summary}};
  json["fullDescription"] = Json{{"text", RuleDescription(rule)}};
  json["help"] =
      Json{{"text", RuleHelpText(rule)}, {"markdown", RuleHelpMarkdown(rule)}};
  json["helpUri"] = RuleDocsUri(rule.code);
  json["defaultConfiguration"] = Json{{"level", SarifLevel(rule.severity)}};
  json["properties"] = Json{{"tags", RuleTags(rule)}};
  return json;
}

Json DriverJson(std::string_view tool_version) {
  Json rules = Json::array();
  for (const Rule& rule : AllRules()) rules.push_back(RuleJson(rule));
  Json driver;
  driver["name"] = "biimaps";
  driver["version"] = tool_version;
  driver["rules"] = std::move(rules);
  return driver;
}

size_t RuleIndex(Code code) {
  auto rules = AllRules();
  for (size_t i = 0; i < rules.size(); ++i) {
    if (rules[i].code == code) return i;
  }
  return 0;
}

// Fingerprints with an occurrence suffix (":1", ":2", ...) so equal
// findings on equal lines stay distinct, as GitHub's own hashes do.
class Fingerprints {
 public:
  explicit Fingerprints(SourceCache& sources) : sources_(sources) {}

  std::string Of(const Diagnostic& d) {
    bool relative = false;
    std::string uri = ArtifactUri(d.file, relative);
    std::string_view line;
    if (d.loc.valid()) {
      if (const SourceLines* lines = sources_.Lines(d.file))
        line = lines->Line(d.loc.line);
    }
    std::string hash = LineHash(CodeName(d.code), uri, Trim(line));
    return fmt::format("{}:{}", hash, ++seen_[hash]);
  }

 private:
  SourceCache& sources_;
  std::map<std::string, int> seen_;
};

// The codes whose notes are a path through the plan, step by step (the
// table's summaries say "path in notes" / "trace in notes"): a dependency
// cycle and a lock deadlock's interleaving. SARIF shows those as a code
// flow, which viewers step through; other notes are related locations.
bool NotesAreATrace(Code code) {
  return code == Code::kDeadlockCycle || code == Code::kLockDeadlock;
}

Json NoteLocation(const Diagnostic& d, const Note& note) {
  Json location;
  location["physicalLocation"] =
      PhysicalLocation(note.file.empty() ? d.file : note.file, note.loc);
  location["message"] = Json{{"text", note.message}};
  return location;
}

Json CodeFlows(const Diagnostic& d) {
  Json steps = Json::array();
  for (const Note& note : d.notes) {
    steps.push_back(Json{{"location", NoteLocation(d, note)}});
  }
  Json flow;
  flow["message"] = Json{{"text", d.message}};
  flow["threadFlows"] = Json::array({Json{{"locations", std::move(steps)}}});
  return Json::array({std::move(flow)});
}

Json ResultJson(const Diagnostic& d, Fingerprints& fingerprints) {
  Json result;
  result["ruleId"] = CodeName(d.code);
  result["ruleIndex"] = RuleIndex(d.code);
  result["level"] = SarifLevel(d.severity);
  result["message"] = Json{{"text", d.message}};
  result["locations"] = Json::array(
      {Json{{"physicalLocation", PhysicalLocation(d.file, d.loc)}}});
  if (!d.notes.empty()) {
    Json related = Json::array();
    int id = 0;
    for (const Note& note : d.notes) {
      Json location;
      location["id"] = ++id;
      location.update(NoteLocation(d, note));
      related.push_back(std::move(location));
    }
    result["relatedLocations"] = std::move(related);
    if (NotesAreATrace(d.code)) result["codeFlows"] = CodeFlows(d);
  }
  result["partialFingerprints"] =
      Json{{"primaryLocationLineHash", fingerprints.Of(d)}};
  if (!d.help.empty()) result["properties"] = Json{{"help", d.help}};
  return result;
}

Json InvocationJson(const LintReport& report) {
  Json notifications = Json::array();
  for (const FileEntry& file : report.files) {
    if (!file.io_error) continue;
    Json n;
    n["level"] = "error";
    n["message"] = Json{{"text", *file.io_error}};
    n["locations"] = Json::array(
        {Json{{"physicalLocation",
               Json{{"artifactLocation", ArtifactLocation(file.path)}}}}});
    notifications.push_back(std::move(n));
  }
  const bool successful = notifications.empty();
  // What the deep check did, never silent: a note when it explored
  // everything or was skipped, a warning when the state budget ran out.
  for (const FileEntry& file : report.files) {
    if (!file.deep) continue;
    Json n;
    n["level"] = file.deep->status == DeepCheckSummary::Status::kBudgetExhausted
                     ? "warning"
                     : "note";
    n["message"] = Json{{"text", DeepCheckLine(file)}};
    n["locations"] = Json::array(
        {Json{{"physicalLocation",
               Json{{"artifactLocation", ArtifactLocation(file.path)}}}}});
    n["descriptor"] = Json{{"id", "deep-check"}};
    n["properties"] =
        Json{{"deepCheck", DeepCheckStatusName(file.deep->status)},
             {"states", file.deep->states},
             {"budget", file.deep->budget},
             {"workLimited", file.deep->work_limited},
             {"deadlocks", file.deep->deadlocks},
             {"suppressed", file.deep->suppressed}};
    notifications.push_back(std::move(n));
  }
  Json invocation;
  invocation["executionSuccessful"] = successful;
  if (!notifications.empty()) {
    invocation["toolExecutionNotifications"] = std::move(notifications);
  }
  return invocation;
}

}  // namespace

std::string ArtifactUri(std::string_view path, bool& relative) {
  std::string p(path);
  for (char& c : p) {
    if (c == '\\') c = '/';
  }
  bool drive = p.size() >= 3 &&
               std::isalpha(static_cast<unsigned char>(p[0])) && p[1] == ':' &&
               p[2] == '/';
  if (!p.empty() && p[0] == '/') {
    relative = false;
    return "file://" + PercentEncode(p, false);
  }
  if (drive) {
    relative = false;
    return "file:///" + PercentEncode(p, true);
  }
  relative = true;
  std::string_view rest = p;
  while (rest.size() > 2 && rest.substr(0, 2) == "./") rest.remove_prefix(2);
  return PercentEncode(rest, false);
}

std::string LineHash(std::string_view code, std::string_view uri,
                     std::string_view line) {
  uint64_t hash = 0xcbf29ce484222325ull;
  auto step = [&hash](unsigned char byte) {
    hash ^= byte;
    hash *= 0x100000001b3ull;
  };
  auto mix = [&step](std::string_view text) {
    for (char c : text) step(static_cast<unsigned char>(c));
    step(0);  // separator, so ("ab", "c") and ("a", "bc") differ
  };
  mix(code);
  mix(uri);
  mix(line);
  return fmt::format("{:016x}", hash);
}

void WriteSarifReport(const LintReport& report, SourceCache& sources,
                      std::string_view tool_version, std::ostream& out) {
  Json run;
  run["tool"] = Json{{"driver", DriverJson(tool_version)}};
  run["invocations"] = Json::array({InvocationJson(report)});
  run["originalUriBaseIds"] =
      Json{{"SRCROOT",
            Json{{"description",
                  Json{{"text", "the directory biimaps was run from"}}}}}};
  run["columnKind"] = "utf16CodeUnits";
  Json results = Json::array();
  WantLinesOf(report.diagnostics, sources);
  Fingerprints fingerprints(sources);
  for (const Diagnostic& d : report.diagnostics) {
    results.push_back(ResultJson(d, fingerprints));
  }
  run["results"] = std::move(results);
  Json log;
  log["$schema"] = kSchemaUri;
  log["version"] = "2.1.0";
  log["runs"] = Json::array({std::move(run)});
  out << log.dump(2, ' ', false, Json::error_handler_t::replace) << '\n';
}

}  // namespace biimaps::report
