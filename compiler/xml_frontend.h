// SPDX-License-Identifier: Apache-2.0
// The XML front end: one xerces-c SAX2 pass that validates a plan against
// the schema and builds the IR, then resolves names and allocates ids.
// This header is its whole public interface; behind it, in the order a
// document passes through: compiler/file_io.h (reading),
// compiler/input_screen.h (checks before any parser), compiler/
// xerces_reader.h (xerces-c, validation, the grammar cache) or
// compiler/xml_scan.h, compiler/position_map.h (locations),
// compiler/plan_builder.h (elements to IR, names and ids).
//
// Phases, each reporting everything it finds:
//   1. document (BIM001-BIM005): well-formedness, forbidden constructs,
//      limits, format version, schema validity;
//   2. names and ids (BIM101-BIM109), only when phase 1 found no error.
// Hostile input is expected: no DTD, no entity is ever resolved, nothing
// is fetched, depth and size are capped (BIM004).
//
// Big plans may instead be validated by a second parse on another thread
// while the first builds without the schema (LoadPlanFileThen): a
// document the schema accepts builds the same plan and the same
// diagnostics either way.
#ifndef BIIMAPS_COMPILER_XML_FRONTEND_H_
#define BIIMAPS_COMPILER_XML_FRONTEND_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "compiler/diagnostic.h"
#include "compiler/file_io.h"
#include "compiler/plan.h"

namespace biimaps {

// Default limits; every one is documented in docs/limits.md.
struct FrontEndLimits {
  uint64_t max_file_bytes = 512ull << 20;  // 512 MiB
  uint32_t max_depth = 256;                // element nesting, all elements
  uint32_t max_goals = 2'000'000;
  uint32_t max_name_length = 1024;
  uint32_t max_expr_nodes = 100'000;  // nodes in one goal's expressions
  // Diagnostics one parse reports; the last one kept then carries a note
  // saying how many more were found ("80000 more diagnostics ...").
  uint32_t max_diagnostics = 100;
};

struct FrontEndOptions {
  // The XSD to validate against, e.g. schema::PlanSchema(). Empty: no
  // schema validation (the builder's tests, and the build that
  // LoadPlanFileThen overlaps with validation).
  std::string_view schema_xsd;
  // schema_xsd's grammar as serialised at build time (SerializeGrammar in
  // compiler/xerces_reader.h), which the first validating parse of the
  // process reads instead of parsing schema_xsd: schema::
  // ValidatingOptions() sets it. Optional, and never trusted: empty, made
  // from another XSD text, damaged, or unreadable by this xerces-c, it is
  // ignored and schema_xsd parsed. Either way every parse reports the same.
  std::span<const unsigned char> schema_grammar;
  FrontEndLimits limits;
  // LoadPlanFileThen validates files of at least this many bytes on a
  // second thread (0: every file; UINT64_MAX: none).
  uint64_t overlap_min_bytes = 1 << 20;
  // A seam for tests, empty otherwise: LoadPlanFileThen calls it on a
  // regular file that it validates on a second thread, between the two
  // reads of the file, so that a test can change the file in between
  // (tests/compiler/overlapped_load_test.cc). Of a file whose size by
  // stat is at least overlap_min_bytes (and within the size limit), the
  // validator's read comes first: the validating thread starts before the
  // load's read, and when this is set the load waits for that thread to
  // end (its read, its screen and its verdict), calls this, and only then
  // reads. Of a file that reaches overlap_min_bytes only by the load's
  // read, the load's read comes first: this runs after it, before the
  // validating thread starts.
  std::function<void()> between_reads;
};

// Parses `xml`, reporting to `sink` with `file` as the path. Returns the
// plan when phase 1 found no error (phase 2 errors are reported but the
// plan is still returned; callers check the sink before going on).
std::optional<Plan> ParsePlan(std::string_view xml, std::string file,
                              const FrontEndOptions& options,
                              DiagnosticSink& sink);

// Reads `path` (refusing files over the size limit with BIM004, no read)
// and parses it. `status` is kIoError when the file cannot be read;
// otherwise `plan` is what ParsePlan returns.
struct LoadResult {
  Status status;
  std::optional<Plan> plan;
  // LoadPlanFileThen: `then` ran on `plan` and that run stands. When
  // false, whatever `then` left behind is from a run that was thrown away.
  bool then_ran = false;
  // LoadPlanFileThen: the validating thread was told to stop before it
  // finished, because the build beside it stopped at a limit (BIM004) or
  // failed, so its answer was not needed. The reference parse ran.
  bool validator_cancelled = false;
  // LoadPlanFileThen: the build beside the validator gave back blocks of
  // its copy of the file behind its scan (docs/performance.md, "The
  // file's bytes"). Whenever that build was then not kept, the reference
  // read the file again.
  bool bytes_given_back = false;
  // LoadPlanFileThen: the validating thread's own screen of the prolog it
  // read refused the file (a DOCTYPE, UTF-16, a prolog past its first
  // MiB, ...: ValidateFile, compiler/xerces_reader.h), so that xerces read
  // none of it there. The reference parse ran.
  bool validator_refused = false;
};
[[nodiscard]] LoadResult LoadPlanFile(const std::string& path,
                                      const FrontEndOptions& options,
                                      DiagnosticSink& sink);

// LoadPlanFile, then `then` on the plan when the front end reported no
// error: the same diagnostics, in the same order, as
//
//   result = LoadPlanFile(path, options, sink);
//   if (result.plan && no error was reported) then(*result.plan, sink);
//
// but on files of options.overlap_min_bytes or more, faster when the
// plan is valid: a second thread validates against the schema while this
// one builds the plan without it and runs `then` on that. When the
// document turns out invalid, that work is thrown away and the sequence
// above runs from the start, so `then` may run twice, or once and be
// thrown away: it must report only to the sink it is given, and its
// caller keeps what else it did only when the result says then_ran.
//
// Of a regular file, the validating thread reads a copy of its own (and
// starts before this thread's read of the file, when stat shows it to be
// of overlap_min_bytes or more) and the build gives back its buffer
// behind its scan; the two reads are compared by their digests
// (compiler/byte_hash.h), and a file that changed between them is loaded
// by the sequence above from a new read. `then` must not need the file's
// bytes.
[[nodiscard]] LoadResult LoadPlanFileThen(
    const std::string& path, const FrontEndOptions& options,
    DiagnosticSink& sink,
    const std::function<void(const Plan&, DiagnosticSink&)>& then);

// The build that LoadPlanFileThen runs beside validation: for a document
// that SchemaAccepts, what ParsePlan with the schema reports and returns,
// found without validating (options.schema_xsd is not used). It reads the
// document with ScanXml (compiler/xml_scan.h), or with xerces-c without
// the schema where that scanner does not read it. Any input is safe, but
// on a document that the schema rejects the result means nothing.
[[nodiscard]] std::optional<Plan> BuildAccepted(std::string_view xml,
                                                std::string file,
                                                const FrontEndOptions& options,
                                                DiagnosticSink& sink);

// Whether `xml` is valid against options.schema_xsd, by a parse that
// builds nothing and ends at the first error. False also for what
// ParsePlan refuses before it parses (size, empty, DOCTYPE) and for
// UTF-16 documents, which only ParsePlan reads. Thread-safe.
[[nodiscard]] bool SchemaAccepts(std::string_view xml,
                                 const FrontEndOptions& options);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_XML_FRONTEND_H_
