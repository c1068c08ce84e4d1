// SPDX-License-Identifier: Apache-2.0
// Shared by `compile`, `decompile` and `inspect`: reading a binary plan
// file and printing what went wrong with a file.
#ifndef BIIMAPS_CLI_BINARY_PLAN_IO_H_
#define BIIMAPS_CLI_BINARY_PLAN_IO_H_

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cli/command.h"
#include "compiler/binary_reader.h"
#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "compiler/plan_signature.h"

namespace biimaps::cli {

// Prints `diagnostics` (sorted here) about `path` and the summary line to
// io.err, as `biimaps lint` prints them. `text`, when given, is the
// file's content (a plan read from standard input); else it is read again.
void PrintFileDiagnostics(const std::string& path,
                          std::vector<Diagnostic> diagnostics, const Io& io,
                          const std::string* text = nullptr);

// A binary plan file, read and checked (compiler/plan_signature.h's
// LoadBinaryPlanFile), with what the reader reported.
struct BinaryFile : BinaryPlanFile {
  std::vector<Diagnostic> diagnostics;
};

// LoadBinaryPlanFile on `path`, signed or not. nullopt after
// printing an I/O failure ("error: cannot open ..."), for exit code 2;
// otherwise whatever could be read, with the reader's diagnostic
// (BIM601-608) when something could not. With `trusted` keys the plan must
// carry a signature one of them verifies.
std::optional<BinaryFile> ReadBinaryFile(
    const std::string& path, const Io& io,
    std::span<const PublicKey> trusted = {});

// Reads each public key file (`keygen`'s NAME.pub). nullopt after printing
// what is wrong with one ("error: 'k.pub': line 1: expected ..."), for
// exit code 2.
std::optional<std::vector<PublicKey>> ReadPublicKeyFiles(
    const std::vector<std::string>& paths, const Io& io);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_BINARY_PLAN_IO_H_
