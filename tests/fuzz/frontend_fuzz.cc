// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the XML front end and, for documents it accepts, the
// whole lint pipeline. A plan that lints without errors then goes on
// through every later stage, which must accept it: the binary encoder
// (compile), the decoder (its output must re-encode to the same bytes and
// keep the fingerprint), the XML writer (decompile) and the DOT writer
// (render). The front end's builds without the schema (LoadPlanFileThen's
// fast path: BuildAccepted, and xerces without the schema where its
// scanner does not read the document) run on every document too and
// must agree with the validating parse whenever they would be used. Any crash,
// hang, sanitizer report, leak or abort is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/diagnostic.h"
#include "compiler/fingerprint.h"
#include "compiler/xml_writer.h"
#include "lint/linter.h"
#include "render/dot_writer.h"
#include "schema/plan_schema.h"

namespace {

// Every diagnostic, for comparing two parses' reports.
std::string Report(const std::vector<biimaps::Diagnostic>& diagnostics) {
  std::string out;
  for (const biimaps::Diagnostic& d : diagnostics) {
    out += std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) +
           biimaps::CodeName(d.code) + d.message + "\n";
    for (const biimaps::Note& n : d.notes) {
      out += std::to_string(n.loc.line) + ":" + std::to_string(n.loc.column) +
             n.message + "\n";
    }
  }
  return out;
}

std::string Loc(biimaps::SourceLoc loc) {
  return std::to_string(loc.line) + ":" + std::to_string(loc.column) + " ";
}

// What a plan holds, for comparing two builds of it: every name and
// value, and where each goal and expression is.
std::string Content(const biimaps::Plan& plan) {
  // A plan the format cannot hold (an encode error) compares by the
  // error: the bytes are there only when the encoding succeeded.
  const biimaps::BinaryWriteResult encoded = biimaps::WriteBinaryPlan(plan);
  std::string out =
      biimaps::WritePlanXml(plan) +
      (encoded.ok() ? encoded->bytes : encoded.status().message());
  for (const biimaps::Goal& g : plan.goals) {
    out += Loc(g.loc) + Loc(g.id_loc) + Loc(g.suppress_loc);
  }
  for (const biimaps::Expr& e : plan.exprs) out += Loc(e.loc);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view xml(reinterpret_cast<const char*>(data), size);
  biimaps::DiagnosticList list;
  auto plan = biimaps::ParsePlan(xml, "fuzz.xml",
                                 biimaps::schema::ValidatingOptions(), list);
  if (!plan && !list.HasErrors()) std::abort();  // a refusal always says why

  // LoadPlanFileThen's fast path (big files): the plan built without the
  // schema, kept with its diagnostics when the schema accepts the
  // document. It sees every document first, so it must survive them all,
  // and when the schema accepts, it must report and build what the
  // validating parse does.
  // It reads the document with ScanXml, or with xerces without the
  // schema where ScanXml does not; both are held to it.
  biimaps::DiagnosticList built_report;
  auto built = biimaps::ParsePlan(xml, "fuzz.xml", biimaps::FrontEndOptions{},
                                  built_report);
  biimaps::DiagnosticList scanned_report;
  auto scanned = biimaps::BuildAccepted(
      xml, "fuzz.xml", biimaps::FrontEndOptions{}, scanned_report);
  if (biimaps::SchemaAccepts(xml, biimaps::schema::ValidatingOptions())) {
    if (Report(built_report.items()) != Report(list.items())) std::abort();
    if (built.has_value() != plan.has_value()) std::abort();
    if (built && Content(*built) != Content(*plan)) std::abort();
    if (Report(scanned_report.items()) != Report(list.items())) std::abort();
    if (scanned.has_value() != plan.has_value()) std::abort();
    if (scanned && Content(*scanned) != Content(*plan)) std::abort();
  }
  if (!plan || list.HasErrors()) return 0;
  biimaps::lint::Lint(*plan, biimaps::lint::LintOptions{}, list);
  if (list.HasErrors()) return 0;

  // What `compile` writes for a clean plan, `decompile` and `render` read.
  biimaps::BinaryWriteResult written = biimaps::WriteBinaryPlan(*plan, {});
  if (!written.ok()) std::abort();
  if (written->fingerprint != biimaps::PlanFingerprint(*plan)) std::abort();
  biimaps::DiagnosticList again;
  auto read = biimaps::ReadBinaryPlan(written->bytes, "fuzz.bpl", again);
  if (!read || again.HasErrors()) std::abort();
  const biimaps::BinaryWriteResult rewritten =
      biimaps::WriteBinaryPlan(*read, {});
  if (!rewritten.ok() || rewritten->bytes != written->bytes) std::abort();
  if (biimaps::WritePlanXml(*read).empty()) std::abort();
  std::ostringstream dot;
  biimaps::render::WriteDot(*plan, biimaps::render::RenderOptions{}, dot);
  if (dot.str().empty()) std::abort();
  return 0;
}
