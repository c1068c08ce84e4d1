// SPDX-License-Identifier: Apache-2.0
#include "compiler/xml_frontend.h"

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include "compiler/file_io.h"
#include "compiler/input_screen.h"
#include "compiler/memory_hint.h"
#include "compiler/plan_builder.h"
#include "compiler/position_map.h"
#include "compiler/schema_hints.h"
#include "compiler/xerces_reader.h"
#include "compiler/xml_document.h"
#include "compiler/xml_scan.h"

namespace biimaps {
namespace {

// Feeds the builder from ScanXml, ending the scan once *cancel is set.
class ScanFeeder : public XmlScanHandler {
 public:
  ScanFeeder(PositionMap& positions, PlanBuilder& builder,
             const std::atomic<bool>* cancel)
      : positions_(positions), builder_(builder), cancel_(cancel) {}

  bool StartElement(std::string_view name,
                    std::span<const XmlAttribute> attributes, size_t tag_begin,
                    size_t tag_end) override {
    if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) {
      return false;
    }
    TagSite site(positions_, tag_begin, tag_end);
    return builder_.StartElement(name, attributes, site) !=
           PlanBuilder::Status::kStop;
  }
  void EndElement() override { builder_.EndElement(); }

 private:
  PositionMap& positions_;
  PlanBuilder& builder_;
  const std::atomic<bool>* cancel_;
};

bool HasCode(const DiagnosticList& list, Code code) {
  return std::any_of(list.items().begin(), list.items().end(),
                     [code](const Diagnostic& d) { return d.code == code; });
}

// Forwards what a sink held once it is known to stand.
void Replay(DiagnosticList& held, DiagnosticSink& sink) {
  for (Diagnostic& d : held.Take()) sink.Report(std::move(d));
}

// Counts errors that the builder reports directly (limits, format).
class CountingSink : public DiagnosticSink {
 public:
  explicit CountingSink(XercesReader*& reader) : reader_(reader) {}
  void Report(Diagnostic d) override { reader_->Report(std::move(d)); }

 private:
  XercesReader*& reader_;
};

// A plan's elements, to the plan builder.
class PlanContent : public XmlContentHandler {
 public:
  explicit PlanContent(PlanBuilder& builder) : builder_(builder) {}
  bool StartElement(std::string_view name,
                    std::span<const XmlAttribute> attributes,
                    const ElementSite& site) override {
    return builder_.StartElement(name, attributes, site) !=
           PlanBuilder::Status::kStop;
  }
  void EndElement() override { builder_.EndElement(); }
  [[nodiscard]] bool DropsEarlierErrors() const override {
    return builder_.unsupported_format();
  }

 private:
  PlanBuilder& builder_;
};

// ParseCancellable below, reporting everything it finds.
std::optional<Plan> ParseUncapped(std::string_view xml, std::string file,
                                  const FrontEndOptions& options,
                                  DiagnosticSink& sink,
                                  const std::atomic<bool>* cancel,
                                  bool accepted) {
  if (!PrecheckDocument(xml, file, options.limits.max_file_bytes,
                        "a plan starts with a <plan> element", sink)) {
    return std::nullopt;
  }
  EnsureXercesInitialized();
  // UTF-16 is parsed as its UTF-8 equivalent, the encoding forced so the
  // declaration's "UTF-16" is not believed.
  std::optional<std::string> utf8 = Utf16ToUtf8(xml);
  if (utf8) xml = *utf8;
  PositionMap positions(xml);
  if (!CheckUtf8(xml, utf8.has_value(), positions, file, sink)) {
    return std::nullopt;
  }
  const bool validate = !options.schema_xsd.empty();
  if (accepted && !validate && !utf8 && positions.usable()) {
    // Held until the scan is known to have read the whole document: what
    // it does not read, xerces reads from the start.
    DiagnosticList held;
    PlanBuilder builder(file, options.limits, held);
    builder.ReserveFor(xml.size());
    ScanFeeder feeder(positions, builder, cancel);
    if (ScanXml(xml, feeder) != ScanStatus::kNotRead) {
      std::optional<Plan> plan = builder.Finish(!held.HasErrors());
      Replay(held, sink);
      return plan;
    }
  }
  XercesReader* reader_ptr = nullptr;
  CountingSink builder_sink(reader_ptr);
  PlanBuilder builder(file, options.limits, builder_sink);
  builder.ReserveFor(xml.size());
  PlanContent content(builder);
  // The schema's names as "did you mean" help on BIM002 (schema_hints.h).
  SchemaHintSink hinted(options.schema_xsd, sink);
  XercesReader reader(std::move(file), positions, content, hinted, validate,
                      cancel);
  // Read through builder_sink's reference; the analyzer misses that.
  reader_ptr = &reader;  // NOLINT(clang-analyzer-deadcode.DeadStores)
  if (!reader.Run(xml, utf8.has_value(), options.schema_xsd)) {
    return std::nullopt;
  }
  return builder.Finish(reader.errors() == 0);
}

// ParsePlan, ended early (with a meaningless result) once *cancel is set.
// `accepted`: the caller has (or will have, and will otherwise discard the
// result) the schema's word that the document is valid, so a document
// without the schema may be read with ScanXml. At most
// limits.max_diagnostics are reported, the last with a note of the rest.
std::optional<Plan> ParseCancellable(std::string_view xml, std::string file,
                                     const FrontEndOptions& options,
                                     DiagnosticSink& sink,
                                     const std::atomic<bool>* cancel,
                                     bool accepted) {
  CappedSink capped(sink, std::max<size_t>(options.limits.max_diagnostics, 1));
  std::optional<Plan> plan =
      ParseUncapped(xml, std::move(file), options, capped, cancel, accepted);
  capped.Finish();
  return plan;
}

}  // namespace

std::optional<Plan> ParsePlan(std::string_view xml, std::string file,
                              const FrontEndOptions& options,
                              DiagnosticSink& sink) {
  return ParseCancellable(xml, std::move(file), options, sink, nullptr,
                          /*accepted=*/false);
}

std::optional<Plan> BuildAccepted(std::string_view xml, std::string file,
                                  const FrontEndOptions& options,
                                  DiagnosticSink& sink) {
  FrontEndOptions build_options = options;
  build_options.schema_xsd = {};
  return ParseCancellable(xml, std::move(file), build_options, sink, nullptr,
                          /*accepted=*/true);
}

bool ParseValidatedXml(std::string_view xml, const std::string& file,
                       std::string_view xsd, const FrontEndLimits& limits,
                       std::string_view what, XmlContentHandler& content,
                       DiagnosticSink& sink) {
  if (xsd.empty() ||
      !PrecheckDocument(xml, file, limits.max_file_bytes, what, sink)) {
    return false;
  }
  EnsureXercesInitialized();
  std::optional<std::string> utf8 = Utf16ToUtf8(xml);
  if (utf8) xml = *utf8;
  PositionMap positions(xml);
  if (!CheckUtf8(xml, utf8.has_value(), positions, file, sink)) return false;
  XercesReader reader(file, positions, content, sink, /*validating=*/true,
                      /*cancel=*/nullptr);
  return reader.Run(xml, utf8.has_value(), xsd) && reader.errors() == 0;
}

bool SchemaAccepts(std::string_view xml, const FrontEndOptions& options) {
  return ValidateOnly(xml, options.schema_xsd, options.limits.max_file_bytes,
                      nullptr) == SchemaVerdict::kValid;
}

namespace {

// Reads `path` for LoadPlanFile and LoadPlanFileThen: the bytes, or the
// result to return (a failed read, or nothing after a size BIM004).
std::optional<LoadResult> ReadPlanBytes(const std::string& path,
                                        const FrontEndOptions& options,
                                        DiagnosticSink& sink,
                                        std::string& bytes) {
  LoadResult result;
  bool too_large = false;
  result.status =
      ReadFileBytes(path, options.limits.max_file_bytes, bytes, too_large);
  if (!result.status.ok()) return result;
  if (too_large) {
    sink.Report(MakeDiagnostic<Code::kLimitExceeded>(
        path, SourceLoc{}, "file size",
        fmt::format("{} bytes", options.limits.max_file_bytes)));
    return result;
  }
  return std::nullopt;
}

}  // namespace

namespace {

using Then = std::function<void(const Plan&, DiagnosticSink&)>;

bool IsRegularFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// LoadPlanFileThen's reference: one validating parse, then `then` on a
// clean plan.
LoadResult ReferenceLoad(const std::string& bytes, const std::string& path,
                         const FrontEndOptions& options, DiagnosticSink& sink,
                         const Then& then) {
  LoadResult result;
  ErrorCounter counter(sink);
  result.plan = ParsePlan(bytes, path, options, counter);
  if (result.plan && counter.errors() == 0) {
    then(*result.plan, sink);
    result.then_ran = true;
  }
  return result;
}

// What of the file's bytes neither reader needs any more, given back to
// the system as the validator reads on: nothing while the build beside it
// may still read them, then (Allow) every whole 2 MiB block the
// validator has read past (compiler/memory_hint.h). The validator lags
// the build, so the file then costs only what it has still to read
// (docs/performance.md, "Memory").
class PageReleaser : public ReadProgress {
 public:
  explicit PageReleaser(const std::string& bytes) : bytes_(bytes) {}
  void Allow() { allowed_.store(true, std::memory_order_release); }
  void ReadUpTo(size_t offset) override {
    if (offset < released_ + kStep ||
        !allowed_.load(std::memory_order_acquire)) {
      return;
    }
    const size_t done =
        ReleaseWholeBlocks(bytes_.data() + released_, offset - released_);
    if (done > 0) {
      released_ += done;
      released_any_.store(true, std::memory_order_relaxed);
    }
  }
  // Whether some bytes are gone: the buffer must be read again to be
  // read at all.
  [[nodiscard]] bool released_any() const {
    return released_any_.load(std::memory_order_relaxed);
  }

 private:
  static constexpr size_t kStep = size_t{2} << 20;
  const std::string& bytes_;
  std::atomic<bool> allowed_{false};
  std::atomic<bool> released_any_{false};
  size_t released_ = 0;  // the validator thread's own
};

// SchemaAccepts on a thread of its own from construction; on every way
// out (an exception from the build, say memory, too) the thread is told to
// stop first and then joined, so nothing waits for a validation whose
// answer is no longer needed.
class BackgroundValidator {
 public:
  BackgroundValidator(const std::string& bytes, const FrontEndOptions& options)
      : releaser_(bytes), thread_([this, &bytes, &options] {
          try {
            SchemaVerdict verdict = ValidateOnly(bytes, options.schema_xsd,
                                                 options.limits.max_file_bytes,
                                                 &cancel_, &releaser_);
            if (verdict == SchemaVerdict::kInvalid) invalid_ = true;
            if (verdict == SchemaVerdict::kCancelled) cancelled_ = true;
          } catch (...) {
            invalid_ = true;
          }
        }) {}
  ~BackgroundValidator() {
    if (thread_.joinable()) {
      cancel_ = true;
      thread_.join();
    }
  }
  BackgroundValidator(const BackgroundValidator&) = delete;
  BackgroundValidator& operator=(const BackgroundValidator&) = delete;

  // Set as soon as the document is known to be invalid: the build beside
  // it watches this and stops.
  [[nodiscard]] const std::atomic<bool>& invalid() const { return invalid_; }
  void Cancel() { cancel_ = true; }
  void Join() { thread_.join(); }
  // After Join: whether Cancel stopped it before it finished.
  [[nodiscard]] bool cancelled() const { return cancelled_; }
  // The build is done with the bytes: the validator may give back what
  // it has read past.
  void ReleaseBehind() { releaser_.Allow(); }
  // After Join: whether it did (the bytes must then be read again).
  [[nodiscard]] bool released() const { return releaser_.released_any(); }

 private:
  std::atomic<bool> invalid_{false};
  std::atomic<bool> cancel_{false};
  bool cancelled_ = false;
  PageReleaser releaser_;
  std::jthread thread_;  // last: it starts once the flags exist
};

// LoadPlanFileThen's fast way: validate on a second thread while this one
// builds the plan without the schema and runs `then` on it. When the
// document is valid, that build reports what the validating parse reports
// and builds its plan: the builder applies the schema's defaults and reads
// values as the schema normalizes them (tests/compiler/
// overlapped_load_test.cc and the front-end fuzzer hold the two to it),
// and the schema has nothing to add. When it is not, the work is thrown
// away (the build stops as soon as the validator knows) and nullopt tells
// the caller to run the reference from the start; validator_cancelled
// then says whether the validator was stopped before it finished, and
// bytes_released whether `bytes` lost pages behind the validator, so the
// reference must read the file again. Only a `rereadable` file (a regular
// one: a pipe read again is empty) has its pages given back.
std::optional<LoadResult> BuildBesideValidation(
    const std::string& bytes, const std::string& path,
    const FrontEndOptions& options, DiagnosticSink& sink, const Then& then,
    bool rereadable, bool& validator_cancelled, bool& bytes_released) {
  BackgroundValidator validator(bytes, options);
  FrontEndOptions build_options = options;
  build_options.schema_xsd = {};
  DiagnosticList built_report;
  DiagnosticList then_report;
  std::optional<Plan> plan =
      ParseCancellable(bytes, path, build_options, built_report,
                       &validator.invalid(), /*accepted=*/true);
  // A build that stopped at a limit is not kept whatever the schema says
  // (the reference stops there too, having reported what comes before
  // it): the validator's answer is not worth waiting for, and on a
  // hostile document (100,000 levels deep) it would take minutes.
  const bool stopped = !plan || HasCode(built_report, Code::kLimitExceeded);
  const bool clean = plan && !built_report.HasErrors();
  // From here on this thread reads the plan, never the bytes.
  if (clean && !validator.invalid()) {
    if (rereadable) validator.ReleaseBehind();
    then(*plan, then_report);
  }
  if (stopped) validator.Cancel();
  validator.Join();
  validator_cancelled = validator.cancelled();
  bytes_released = validator.released();
  if (stopped || validator.invalid()) return std::nullopt;
  Replay(built_report, sink);
  Replay(then_report, sink);
  LoadResult result;
  result.plan = std::move(plan);
  result.then_ran = clean;
  return result;
}

}  // namespace

LoadResult LoadPlanFileThen(const std::string& path,
                            const FrontEndOptions& options,
                            DiagnosticSink& sink, const Then& then) {
  std::string bytes;
  if (auto early = ReadPlanBytes(path, options, sink, bytes))
    return std::move(*early);
  if (options.schema_xsd.empty() || bytes.size() < options.overlap_min_bytes) {
    return ReferenceLoad(bytes, path, options, sink, then);
  }
  bool validator_cancelled = false;
  bool bytes_released = false;
  if (std::optional<LoadResult> built = BuildBesideValidation(
          bytes, path, options, sink, then, IsRegularFile(path),
          validator_cancelled, bytes_released)) {
    return std::move(*built);
  }
  // The validator gave back what it had read of a document it then
  // rejected: the reference reads the file again, and so reports on the
  // file as it is at this second read, as a load started now would. The
  // header's "the sequence above runs from the start" includes the read.
  if (bytes_released) {
    if (auto early = ReadPlanBytes(path, options, sink, bytes))
      return std::move(*early);
  }
  LoadResult result = ReferenceLoad(bytes, path, options, sink, then);
  result.validator_cancelled = validator_cancelled;
  return result;
}

LoadResult LoadPlanFile(const std::string& path, const FrontEndOptions& options,
                        DiagnosticSink& sink) {
  std::string bytes;
  if (auto early = ReadPlanBytes(path, options, sink, bytes))
    return std::move(*early);
  LoadResult result;
  result.plan = ParsePlan(bytes, path, options, sink);
  return result;
}

}  // namespace biimaps
