// SPDX-License-Identifier: Apache-2.0
#include "cli/stoplight_script_io.h"

#include <fmt/format.h>

#include <map>
#include <ostream>

#include "cli/binary_plan_io.h"
#include "compiler/stoplight_script_file.h"
#include "schema/stoplight_schema.h"

namespace biimaps::cli {

LoadedScripts LoadStoplightScripts(const std::vector<std::string>& paths,
                                   const Plan& plan, uint32_t vehicles,
                                   const Io& io) {
  LoadedScripts loaded;
  std::map<size_t, std::string> by_size;
  for (const std::string& path : paths) {
    DiagnosticList list;
    ErrorCounter counter(list);
    StoplightScriptLoad file = schema::LoadStoplightScript(path, counter);
    if (!file.status.ok()) {
      io.err << "error: " << file.status.message() << '\n';
      loaded.exit_code = kExitUsage;
      return loaded;
    }
    std::optional<executor::sim::StoplightScript> script;
    if (file.script) {
      script = executor::sim::ResolveStoplightScript(plan, *file.script,
                                                     vehicles, counter);
    }
    if (!list.items().empty()) PrintFileDiagnostics(path, list.Take(), io);
    if (!script || counter.errors() > 0) {
      io.err << "error: '" << path << "' has errors; not simulated\n";
      loaded.exit_code = kExitFindings;
      return loaded;
    }
    const size_t size = script->vehicles.size();
    if (auto [it, fresh] = by_size.emplace(size, path); !fresh) {
      io.err << fmt::format(
          "error: '{}' and '{}' both script {} vehicles: give one script per "
          "fleet size\n",
          it->second, path, size);
      loaded.exit_code = kExitUsage;
      return loaded;
    }
    loaded.scripts.push_back(std::move(*script));
  }
  return loaded;
}

std::vector<Diagnostic> CheckStoplightScript(const Plan& plan,
                                             std::string_view xml,
                                             const std::string& file) {
  DiagnosticList list;
  std::optional<StoplightScriptFile> parsed =
      ParseStoplightScript(xml, file, schema::StoplightScriptSchema(), list);
  if (parsed)
    (void)executor::sim::ResolveStoplightScript(plan, *parsed, 0, list);
  return list.Take();
}

}  // namespace biimaps::cli
