// SPDX-License-Identifier: Apache-2.0
// `biimaps compile PLAN [-o OUT.bpl] [--strip-names] [--sign NAME.key]`
// (installed also as biimaps-compile): front end and linter first; a plan
// with errors is refused (diagnostics on stderr, exit 1, nothing written).
// Otherwise the binary plan (docs/binary-format.md), signed when --sign
// names a key (compiler/plan_signature.h), is written atomically and one
// line on stdout gives its size, goal count and fingerprint.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "cli/binary_plan_io.h"
#include "cli/command.h"
#include "cli/exit_keep.h"
#include "cli/output_paths.h"
#include "cli/plan_input.h"
#include "compiler/atomic_file.h"
#include "compiler/binary_writer.h"
#include "compiler/fingerprint.h"
#include "compiler/plan_signature.h"
#include "compiler/xml_frontend.h"
#include "lint/linter.h"
#include "report/terminal.h"
#include "schema/plan_schema.h"

namespace biimaps::cli {
namespace {

struct CompileCommandOptions {
  std::string file;
  std::string stdin_name;  // --stdin-filename
  std::string output;      // default: the plan's path with extension .bpl
  bool strip_names = false;
  std::string sign;  // secret key file; empty: unsigned
};

// PLAN.xml -> PLAN.bpl, beside it.
std::string DefaultOutput(const std::string& plan) {
  return std::filesystem::path(plan).replace_extension(".bpl").string();
}

// The summary line: "out.bpl: 312 bytes, 9 goals (1 in the target
// template), names stripped, fingerprint 0x...".
std::string Summary(const std::string& out, const Plan& plan,
                    const BinaryWriteResult& written, bool stripped,
                    const std::optional<SecretKey>& key) {
  size_t template_goals = plan.goals.size() - plan.static_goal_count;
  std::string goals = fmt::format("{} goal{}", plan.goals.size(),
                                  plan.goals.size() == 1 ? "" : "s");
  if (template_goals > 0) {
    goals += fmt::format(" ({} in the target template)", template_goals);
  }
  return fmt::format(
      "{}: {} bytes, {}, {}{}fingerprint {}\n", out, written->bytes.size(),
      goals, stripped ? "names stripped, " : "",
      key ? fmt::format("signed by key {}, ", KeyId(key->public_key())) : "",
      FingerprintHex(written->fingerprint));
}

// The --sign key, read before any work. nullopt after printing why not.
std::optional<std::optional<SecretKey>> ReadSigningKey(const std::string& path,
                                                       const Io& io) {
  if (path.empty()) return std::optional<SecretKey>();
  StatusOr<SecretKey> key = LoadSecretKeyFile(path);
  if (!key.ok()) {
    io.err << "error: " << report::EscapeControls(key.status().message())
           << '\n';
    return std::nullopt;
  }
  return std::optional<SecretKey>(std::move(key).value());
}

// LoadPlanFileThen for a plan read from standard input: the same
// diagnostics, without the second thread (the text is in memory).
LoadResult LoadTextThen(
    const PlanSource& source, DiagnosticSink& sink,
    const std::function<void(const Plan&, DiagnosticSink&)>& then) {
  LoadResult loaded;
  ErrorCounter errors(sink);
  loaded.plan =
      ParsePlan(*source.text, source.name, schema::ValidatingOptions(), errors);
  if (loaded.plan && errors.errors() == 0) {
    then(*loaded.plan, errors);
    loaded.then_ran = true;
  }
  return loaded;
}

// Lints `plan` and encodes it meanwhile (into memory: the bytes are kept
// only when the linter finds no error).
std::optional<BinaryWriteResult> LintAndEncode(const Plan& plan,
                                               DiagnosticSink& sink,
                                               bool strip_names) {
  std::optional<BinaryWriteResult> bytes;
  std::exception_ptr failure;
  ErrorCounter lint_errors(sink);
  {
    std::jthread encoder([&] {
      try {
        bytes = WriteBinaryPlan(plan, {.strip_names = strip_names});
      } catch (...) {
        failure = std::current_exception();
      }
    });
    (void)lint::Lint(plan, lint::LintOptions{}, lint_errors);
  }
  if (failure) std::rethrow_exception(failure);
  if (lint_errors.errors() > 0) return std::nullopt;
  return bytes;
}

int RunCompile(const CompileCommandOptions& options, const Io& io) {
  std::optional<std::optional<SecretKey>> key =
      ReadSigningKey(options.sign, io);
  if (!key) return kExitUsage;
  std::optional<PlanSource> source =
      OpenPlanArgument(options.file, options.stdin_name, io);
  if (!source) return kExitUsage;
  if (source->text && options.output.empty()) {
    io.err << "error: a plan read from standard input needs -o OUT.bpl "
              "(there is no path to put it beside)\n";
    return kExitUsage;
  }
  const std::string& name = source->name;
  DiagnosticList list;
  ErrorCounter counter(list);
  // On a big plan the linter and the encoder run while the schema
  // validation is still going (LoadPlanFileThen).
  std::optional<BinaryWriteResult> encoded;
  auto then = [&](const Plan& plan, DiagnosticSink& sink) {
    encoded = LintAndEncode(plan, sink, options.strip_names);
  };
  LoadResult loaded =
      source->text
          ? LoadTextThen(*source, counter, then)
          : LoadPlanFileThen(name, schema::ValidatingOptions(), counter, then);
  if (!loaded.status.ok()) {
    io.err << "error: " << loaded.status.message() << '\n';
    return kExitUsage;
  }
  std::vector<Diagnostic> diagnostics = list.Take();
  if (!diagnostics.empty()) {
    PrintFileDiagnostics(name, diagnostics, io,
                         source->text ? &*source->text : nullptr);
  }
  if (!loaded.then_ran) encoded.reset();
  if (!loaded.plan || counter.errors() > 0 || !encoded) {
    io.err << "error: '" << name << "' has errors; nothing written\n";
    if (loaded.plan) KeepUntilExit(std::move(*loaded.plan));
    return kExitFindings;
  }
  BinaryWriteResult& written = *encoded;
  if (!written.ok()) {
    io.err << "error: cannot encode '" << name
           << "': " << written.status().message() << "; nothing written\n";
    return kExitFindings;
  }
  std::string out =
      options.output.empty() ? DefaultOutput(options.file) : options.output;
  // The default too (a plan named plan.bpl would be its own default).
  if (*key) written->bytes = SignBinaryPlan(written->bytes, **key);
  std::vector<std::string> inputs = {options.file};
  if (!options.sign.empty()) inputs.push_back(options.sign);
  if (auto problem = OutputPathProblem("-o", out, inputs)) {
    io.err << "error: " << *problem << '\n';
    return kExitUsage;
  }
  if (Status error = WriteFileAtomically(out, written->bytes); !error.ok()) {
    io.err << "error: " << error.message() << '\n';
    return kExitUsage;
  }
  io.out << Summary(out, *loaded.plan, written, options.strip_names, *key);
  // Not freed here but at exit, with the process (cli/exit_keep.h).
  KeepUntilExit(std::move(*loaded.plan));
  return kExitOk;
}

}  // namespace

RunFn SetupCompile(CLI::App& sub) {
  auto options = std::make_shared<CompileCommandOptions>();
  sub.add_option("plan", options->file,
                 "plan file (XML) to compile; - reads it from standard input")
      ->required()
      ->type_name("PLAN");
  sub.add_option("-o,--output", options->output,
                 "binary plan to write (replaced atomically); default: PLAN "
                 "with extension .bpl")
      ->type_name("OUT.bpl");
  sub.add_flag("--strip-names", options->strip_names,
               "leave out goal, definition, vehicle and plan names (the "
               "fingerprint does not change)");
  sub.add_option("--sign", options->sign,
                 "sign the binary with this Ed25519 secret key (from "
                 "`biimaps keygen`); vehicles then load it only if they "
                 "trust the key")
      ->type_name("NAME.key");
  AddStdinFilenameOption(sub, options->stdin_name);
  return [options](const Io& io) { return RunCompile(*options, io); };
}

}  // namespace biimaps::cli
