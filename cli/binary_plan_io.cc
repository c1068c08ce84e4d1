// SPDX-License-Identifier: Apache-2.0
#include "cli/binary_plan_io.h"

#include <ostream>

#include "report/diagnostic_printer.h"
#include "report/lint_report.h"
#include "report/source_cache.h"
#include "report/terminal.h"

namespace biimaps::cli {

void PrintFileDiagnostics(const std::string& path,
                          std::vector<Diagnostic> diagnostics, const Io& io,
                          const std::string* text) {
  report::LintReport report;
  report.files.push_back({path, std::nullopt});
  report.diagnostics = std::move(diagnostics);
  SortDiagnostics(report.diagnostics);
  report::SourceCache sources;
  if (text != nullptr) sources.Add(path, *text);
  report::PrintTextReport(report, sources, /*color=*/false, io.err);
}

std::optional<BinaryFile> ReadBinaryFile(const std::string& path, const Io& io,
                                         std::span<const PublicKey> trusted) {
  DiagnosticList list;
  BinaryFile file{LoadBinaryPlanFile(path, trusted, list), {}};
  if (!file.status.ok()) {
    io.err << "error: " << file.status.message() << '\n';
    return std::nullopt;
  }
  file.diagnostics = list.Take();
  return file;
}

std::optional<std::vector<PublicKey>> ReadPublicKeyFiles(
    const std::vector<std::string>& paths, const Io& io) {
  std::vector<PublicKey> keys;
  for (const std::string& path : paths) {
    StatusOr<PublicKey> key = LoadPublicKeyFile(path);
    if (!key.ok()) {
      io.err << "error: " << report::EscapeControls(key.status().message())
             << '\n';
      return std::nullopt;
    }
    keys.push_back(*key);
  }
  return keys;
}

}  // namespace biimaps::cli
