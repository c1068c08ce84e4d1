// SPDX-License-Identifier: Apache-2.0
// `biimaps decompile IN.bpl [-o OUT.xml]`: a binary plan back as
// canonical XML (compiler/xml_writer.h) that lints clean and compiles
// back to the same bytes. A binary that does not check out is refused
// with its BIM6xx code (exit 1).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>

#include "cli/binary_plan_io.h"
#include "cli/command.h"
#include "compiler/atomic_file.h"
#include "compiler/fingerprint.h"
#include "compiler/xml_writer.h"

namespace biimaps::cli {
namespace {

struct DecompileCommandOptions {
  std::string file;
  std::string output;  // empty: stdout
};

int RunDecompile(const DecompileCommandOptions& options, const Io& io) {
  std::optional<BinaryFile> file = ReadBinaryFile(options.file, io);
  if (!file) return kExitUsage;
  if (!file->plan) {
    PrintFileDiagnostics(options.file, std::move(file->diagnostics), io);
    return kExitFindings;
  }
  std::string comment = fmt::format(
      "decompiled by biimaps; plan fingerprint {}{}",
      FingerprintHex(file->info->fingerprint),
      file->info->has_names ? ""
                            : "; names were stripped, these are generated");
  // The XML is streamed in pieces, never held whole (compiler/xml_writer.h):
  // at a million goals it is 370 MB (docs/performance.md, "Against the
  // targets", on decompile's growth).
  if (options.output.empty()) {
    WritePlanXml(*file->plan, comment, [&io](std::string_view piece) {
      io.out.write(piece.data(), static_cast<std::streamsize>(piece.size()));
    });
    return kExitOk;
  }
  StatusOr<AtomicFileWriter> out = AtomicFileWriter::Open(options.output);
  Status error = out.ok() ? Status() : out.status();
  if (out.ok()) {
    WritePlanXml(*file->plan, comment,
                 [&out](std::string_view piece) { out->Append(piece); });
    error = out->Commit();
  }
  if (!error.ok()) {
    io.err << "error: " << error.message() << '\n';
    return kExitUsage;
  }
  return kExitOk;
}

}  // namespace

RunFn SetupDecompile(CLI::App& sub) {
  auto options = std::make_shared<DecompileCommandOptions>();
  sub.add_option("binary", options->file, "binary plan (.bpl) to read")
      ->required()
      ->type_name("IN.bpl");
  sub.add_option(
         "-o,--output", options->output,
         "write the XML to FILE (replaced atomically) instead of stdout")
      ->type_name("OUT.xml");
  return [options](const Io& io) { return RunDecompile(*options, io); };
}

}  // namespace biimaps::cli
