#include "cli/binary_plan_io.h"

#include <fmt/format.h>

#include <ostream>

#include "cli/diagnostic_printer.h"
#include "cli/lint_report.h"
#include "cli/source_cache.h"
#include "compiler/xml_frontend.h"

namespace biimaps::cli {

void PrintFileDiagnostics(const std::string& path,
                          std::vector<Diagnostic> diagnostics, const Io& io,
                          const std::string* text) {
  LintReport report;
  report.files.push_back({path, std::nullopt});
  report.diagnostics = std::move(diagnostics);
  SortDiagnostics(report.diagnostics);
  SourceCache sources;
  if (text != nullptr) sources.Add(path, *text);
  PrintTextReport(report, sources, /*color=*/false, io.err);
}

std::optional<BinaryFile> ReadBinaryFile(const std::string& path,
                                         const Io& io) {
  BinaryFile file;
  bool too_large = false;
  if (auto error =
          ReadFileBytes(path, kMaxBinaryPlanBytes, file.bytes, too_large)) {
    io.err << "error: " << error->message << '\n';
    return std::nullopt;
  }
  DiagnosticList list;
  if (too_large) {
    list.Report(MakeDiagnostic<Code::kBinaryMalformed>(
        path, SourceLoc{}, kMaxBinaryPlanBytes,
        fmt::format("the file is over the limit of {} bytes",
                    kMaxBinaryPlanBytes)));
  } else {
    // The header alone first, so `inspect` can show it even when the body
    // is malformed; ReadBinaryPlan then checks it again, quietly passing.
    file.info = ReadBinaryInfo(file.bytes, path, list);
    if (file.info) file.plan = ReadBinaryPlan(file.bytes, path, list);
  }
  file.diagnostics = list.Take();
  return file;
}

}  // namespace biimaps::cli
