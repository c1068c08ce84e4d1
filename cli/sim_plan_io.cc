#include "cli/sim_plan_io.h"

#include <fmt/format.h>

#include <ostream>
#include <vector>

#include "cli/binary_plan_io.h"
#include "compiler/binary_reader.h"
#include "compiler/diagnostic.h"
#include "compiler/xml_frontend.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"

namespace biimaps::cli {
namespace {

SimPlan Refuse(const std::string& path, std::vector<Diagnostic> diagnostics,
               const Io& io) {
  if (!diagnostics.empty())
    PrintFileDiagnostics(path, std::move(diagnostics), io);
  io.err << "error: '" << path << "' has errors; not simulated\n";
  return SimPlan{std::nullopt, kExitFindings};
}

}  // namespace

SimPlan LoadSimPlan(const std::string& path, const Io& io) {
  std::string bytes;
  bool too_large = false;
  if (auto error = ReadFileBytes(path, kMaxBinaryPlanBytes, bytes, too_large);
      error && !too_large) {
    io.err << "error: " << error->message << '\n';
    return SimPlan{std::nullopt, kExitUsage};
  }
  DiagnosticList list;
  ErrorCounter counter(list);
  std::optional<Plan> plan;
  if (!too_large && LooksLikeBinaryPlan(bytes)) {
    plan = ReadBinaryPlan(bytes, path, counter);
  } else {
    LoadResult loaded = schema::LoadPlan(path, counter);
    if (loaded.io_error) {
      io.err << "error: " << loaded.io_error->message << '\n';
      return SimPlan{std::nullopt, kExitUsage};
    }
    plan = std::move(loaded.plan);
  }
  if (plan && counter.errors() == 0) {
    (void)lint::Lint(*plan, lint::LintOptions{}, counter);
  }
  if (!plan || counter.errors() > 0) return Refuse(path, list.Take(), io);
  return SimPlan{std::move(plan), kExitOk};
}

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          out += fmt::format("\\u{:04x}", c);
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

}  // namespace biimaps::cli
