// SPDX-License-Identifier: Apache-2.0
// The stoplight script file (docs/stoplight.md): what a user plans in
// advance for the stoplight baseline of the dry-run experiment, one
// <vehicle> per vehicle taking part with its role and its ordered steps
// (goals and stoplight points). This reads the file as written, schema
// checked and located; it knows no plan. executor/sim/stoplight_script.h
// resolves it against a plan and reports the BIM7xx findings.
#ifndef BIIMAPS_COMPILER_STOPLIGHT_SCRIPT_FILE_H_
#define BIIMAPS_COMPILER_STOPLIGHT_SCRIPT_FILE_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/source_loc.h"
#include "compiler/xml_frontend.h"

namespace biimaps {

enum class ScriptRole : uint8_t {
  kSurvey,   // its steps only
  kInspect,  // targets as they come, its steps when no target is open
  kBoth,     // its steps, then targets as they come
};

// "survey", "inspect", "both".
std::string_view ScriptRoleName(ScriptRole role);

struct ScriptStepEntry {
  bool stoplight = false;  // a <stoplight/> point; else a <goal ref>
  std::string ref;         // the goal's name
  SourceLoc loc;           // the element
  SourceLoc ref_loc;       // its ref attribute
};

struct ScriptVehicleEntry {
  std::string name;
  ScriptRole role = ScriptRole::kSurvey;
  SourceLoc loc;
  SourceLoc name_loc;
  SourceLoc role_loc;
  std::vector<ScriptStepEntry> steps;  // in order
};

struct StoplightScriptFile {
  std::string file;                          // the path diagnostics name
  SourceLoc loc;                             // the root element
  std::vector<ScriptVehicleEntry> vehicles;  // in document order
};

// Scripts are small; this limit keeps a hostile one from costing much.
inline constexpr uint64_t kMaxStoplightScriptBytes = 16u << 20;  // 16 MiB

// Parses `xml` against `xsd` (schema/stoplight-script.xsd, as
// schema::StoplightScriptSchema() gives it). nullopt when the document is
// not well-formed or not valid (reported, BIM001-BIM004, located).
std::optional<StoplightScriptFile> ParseStoplightScript(std::string_view xml,
                                                        std::string file,
                                                        std::string_view xsd,
                                                        DiagnosticSink& sink);

struct StoplightScriptLoad {
  Status status;  // not ok: the file could not be read
  std::optional<StoplightScriptFile> script;
};

// Reads `path` (refusing more than kMaxStoplightScriptBytes with BIM004)
// and parses it.
[[nodiscard]] StoplightScriptLoad LoadStoplightScriptFile(
    const std::string& path, std::string_view xsd, DiagnosticSink& sink);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_STOPLIGHT_SCRIPT_FILE_H_
