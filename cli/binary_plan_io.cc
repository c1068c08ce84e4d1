// SPDX-License-Identifier: Apache-2.0
#include "cli/binary_plan_io.h"

#include <ostream>

#include "compiler/xml_frontend.h"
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
  BinaryFile file;
  bool too_large = false;
  if (auto error =
          ReadFileBytes(path, kMaxBinaryPlanBytes + kSignatureTrailerBytes,
                        file.bytes, too_large)) {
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
    // is malformed or the signature refused. Its diagnostics are dropped:
    // the plan's reader reports the first problem itself, and with trusted
    // keys that is the signature's, checked before anything else.
    DiagnosticList header_list;
    file.info = ReadBinaryInfo(UnsignedPart(file.bytes), path, header_list);
    file.plan = ReadTrustedBinaryPlan(file.bytes, path, trusted, list, nullptr,
                                      &file.signature);
  }
  file.diagnostics = list.Take();
  return file;
}

std::optional<std::vector<PublicKey>> ReadPublicKeyFiles(
    const std::vector<std::string>& paths, const Io& io) {
  std::vector<PublicKey> keys;
  for (const std::string& path : paths) {
    std::string text;
    bool too_large = false;
    std::string why;
    std::optional<PublicKey> key;
    if (auto error = ReadFileBytes(path, 4096, text, too_large)) {
      why = error->message;
    } else if (too_large) {
      why = fmt::format("'{}' is not a public key file: over 4096 bytes", path);
    } else if (!(key = ParsePublicKeyFile(text, &why))) {
      why = fmt::format("'{}' is not a public key file: {}", path, why);
    }
    if (!key) {
      io.err << "error: " << report::EscapeControls(why) << '\n';
      return std::nullopt;
    }
    keys.push_back(*key);
  }
  return keys;
}

}  // namespace biimaps::cli
