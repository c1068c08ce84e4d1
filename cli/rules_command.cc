// SPDX-License-Identifier: Apache-2.0
// `biimaps rules`: the diagnostics table, as text, markdown (the page
// docs/diagnostics.md) or JSON.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "cli/command.h"
#include "report/rule_docs.h"

namespace biimaps::cli {

RunFn SetupRules(CLI::App& sub) {
  auto format = std::make_shared<std::string>("text");
  sub.add_option("--format", *format,
                 "text, markdown (docs/diagnostics.md) or json")
      ->check(CLI::IsMember({"text", "markdown", "json"}))
      ->type_name("FORMAT");
  return [format](const Io& io) {
    if (*format == "markdown") {
      report::WriteRulesMarkdown(io.out);
    } else if (*format == "json") {
      report::WriteRulesJson(io.out);
    } else {
      report::WriteRulesText(io.out);
    }
    return kExitOk;
  };
}

}  // namespace biimaps::cli
