// SPDX-License-Identifier: Apache-2.0
#include "report/json_output.h"

#include <nlohmann/json.hpp>
#include <ostream>

namespace biimaps::report {
namespace {

using Json = nlohmann::ordered_json;

// line/column are null for a diagnostic without a location, so every
// object has the same keys.
void AddLocation(Json& object, const std::string& file, SourceLoc loc) {
  object["file"] = file;
  object["line"] = loc.valid() ? Json(loc.line) : Json(nullptr);
  object["column"] =
      loc.valid() && loc.column > 0 ? Json(loc.column) : Json(nullptr);
}

Json DiagnosticJson(const Diagnostic& d) {
  Json object;
  object["code"] = CodeName(d.code);
  object["severity"] = SeverityName(d.severity);
  AddLocation(object, d.file, d.loc);
  object["message"] = d.message;
  Json notes = Json::array();
  for (const Note& note : d.notes) {
    Json n;
    AddLocation(n, note.file.empty() ? d.file : note.file, note.loc);
    n["message"] = note.message;
    notes.push_back(std::move(n));
  }
  object["notes"] = std::move(notes);
  object["help"] = d.help.empty() ? Json(nullptr) : Json(d.help);
  return object;
}

}  // namespace

void WriteJsonReport(const LintReport& report, std::ostream& out) {
  Json doc;
  doc["version"] = 1;
  Json files = Json::array();
  for (const FileEntry& file : report.files) {
    Json f;
    f["path"] = file.path;
    if (file.io_error) f["io_error"] = *file.io_error;
    if (file.deep) {
      const DeepCheckSummary& deep = *file.deep;
      Json d;
      d["status"] = DeepCheckStatusName(deep.status);
      if (deep.status == DeepCheckSummary::Status::kSkipped) {
        d["reason"] = deep.too_large ? "too-large" : "errors";
      } else {
        d["states"] = deep.states;
        d["budget"] = deep.budget;
        if (deep.status == DeepCheckSummary::Status::kBudgetExhausted) {
          d["limit"] = deep.work_limited ? "work" : "states";
        }
        d["deadlocks"] = deep.deadlocks;
        d["suppressed"] = deep.suppressed;
        if (deep.seconds) {
          d["transitions"] = deep.transitions;
          d["depth"] = deep.depth;
          d["seconds"] = *deep.seconds;
        }
      }
      d["message"] = DeepCheckLine(file);
      f["deep"] = std::move(d);
    }
    files.push_back(std::move(f));
  }
  doc["files"] = std::move(files);
  Json diagnostics = Json::array();
  for (const Diagnostic& d : report.diagnostics) {
    diagnostics.push_back(DiagnosticJson(d));
  }
  doc["diagnostics"] = std::move(diagnostics);
  Tally tally = CountDiagnostics(report);
  doc["summary"] = Json{{"errors", tally.errors},
                        {"warnings", tally.warnings},
                        {"notes", tally.notes},
                        {"suppressed", tally.suppressed}};
  out << doc.dump(2, ' ', false, Json::error_handler_t::replace) << '\n';
}

}  // namespace biimaps::report
