// SPDX-License-Identifier: Apache-2.0
// `biimaps lsp`: the language server (lsp/server.h) on stdin and stdout,
// for editors (docs/editors.md). The protocol owns both streams, so this
// command reads std::cin; its log goes to io.err.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "cli/command.h"
#include "lsp/server.h"

namespace biimaps::cli {

namespace {
struct LspCommandOptions {
  std::string docs_url =
      std::string("file://") + BIIMAPS_DOCS_DIR + "/diagnostics.md";
  unsigned deep_delay_ms = 400;
  bool no_deep = false;
  bool validate_every_edit = false;
  bool no_incremental = false;
  bool no_config = false;
};
}  // namespace

RunFn SetupLsp(CLI::App& sub) {
  auto options = std::make_shared<LspCommandOptions>();
  sub.add_option("--docs-url", options->docs_url,
                 "the address of docs/diagnostics.md that diagnostics link "
                 "to (default: this build's source tree)")
      ->type_name("URL");
  sub.add_option("--deep-delay", options->deep_delay_ms,
                 "milliseconds edits must pause before the deep check "
                 "(BIM305) runs (default 400)")
      ->check(CLI::Range(0u, 60000u))
      ->type_name("MS");
  sub.add_flag("--no-deep", options->no_deep,
               "do not run the deep check (BIM305)");
  sub.add_flag("--validate-every-edit", options->validate_every_edit,
               "run the schema check on every version, also after an edit "
               "inside one attribute value that the server can prove valid "
               "(for benchmarks)");
  sub.add_flag("--no-incremental", options->no_incremental,
               "analyse every version from scratch, without carrying the "
               "last version's outline over (for benchmarks)");
  sub.add_flag("--no-config", options->no_config,
               "do not apply biimaps.toml files (docs/configuration.md)");
  return [options](const Io& io) {
    lsp::ServerOptions server_options;
    server_options.diagnostics_doc_url = options->docs_url;
    server_options.deep_delay =
        std::chrono::milliseconds(options->deep_delay_ms);
    server_options.deep_check = !options->no_deep;
    server_options.schema_shortcut = !options->validate_every_edit;
    server_options.incremental = !options->no_incremental;
    server_options.project_config = !options->no_config;
    lsp::Server server(io.out, server_options);
    return server.Run(std::cin);
  };
}

}  // namespace biimaps::cli
