// SPDX-License-Identifier: Apache-2.0
#include "compiler/xml_frontend.h"

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include "compiler/byte_hash.h"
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
// Locations come from a LineTracker, which, like the scan, reads forward
// only. With `released` set, every whole 2 MiB block of the text before
// the start tag at hand is given back to the system as the scan passes it
// (compiler/memory_hint.h; *released then says whether any was): neither
// the scan nor the builder reads behind that tag (compiler/xml_scan.h;
// the builder copies what it keeps of a tag before the call returns).
class ScanFeeder : public XmlScanHandler {
 public:
  ScanFeeder(std::string_view xml, PlanBuilder& builder,
             const std::atomic<bool>* cancel, bool* released)
      : xml_(xml),
        lines_(xml),
        builder_(builder),
        cancel_(cancel),
        released_(released) {}

  bool StartElement(std::string_view name,
                    std::span<const XmlAttribute> attributes, size_t tag_begin,
                    size_t tag_end) override {
    if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) {
      return false;
    }
    lines_.AdvanceTo(tag_begin);
    if (released_ != nullptr && tag_begin >= given_back_ + kBlock) {
      GiveBack(tag_begin);
    }
    ScannedTagSite site(lines_, xml_, tag_begin, tag_end);
    return builder_.StartElement(name, attributes, site) !=
           PlanBuilder::Status::kStop;
  }
  void EndElement() override { builder_.EndElement(); }

 private:
  static constexpr size_t kBlock = size_t{2} << 20;

  void GiveBack(size_t before) {
    const size_t done =
        ReleaseWholeBlocks(xml_.data() + given_back_, before - given_back_);
    if (done > 0) {
      given_back_ += done;
      *released_ = true;
    }
  }

  std::string_view xml_;
  LineTracker lines_;
  PlanBuilder& builder_;
  const std::atomic<bool>* cancel_;
  bool* released_;
  size_t given_back_ = 0;  // xml_[0, given_back_) may be gone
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
                                  bool accepted, bool* released) {
  if (!PrecheckDocument(xml, file, options.limits.max_file_bytes,
                        "a plan starts with a <plan> element", sink)) {
    return std::nullopt;
  }
  EnsureXercesInitialized();
  // UTF-16 is parsed as its UTF-8 equivalent, the encoding forced so the
  // declaration's "UTF-16" is not believed.
  std::optional<std::string> utf8 = Utf16ToUtf8(xml);
  if (utf8) xml = *utf8;
  if (!CheckUtf8(xml, utf8.has_value(), file, sink)) return std::nullopt;
  const bool validate = !options.schema_xsd.empty();
  if (accepted && !validate && !utf8 && PositionMap::Usable(xml)) {
    // Held until the scan is known to have read the whole document: what
    // it does not read, xerces reads from the start.
    DiagnosticList held;
    PlanBuilder builder(file, options.limits, held);
    builder.ReserveFor(xml.size());
    ScanFeeder feeder(xml, builder, cancel, released);
    if (ScanXml(xml, feeder) != ScanStatus::kNotRead) {
      std::optional<Plan> plan = builder.Finish(!held.HasErrors());
      Replay(held, sink);
      return plan;
    }
    // xerces would read from the start what is partly gone: not built,
    // and the caller reads the file again (LoadPlanFileThen).
    if (released != nullptr && *released) return std::nullopt;
  }
  PositionMap positions(xml);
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
  if (!reader.Run(xml, utf8.has_value(), options.schema_xsd,
                  options.schema_grammar)) {
    return std::nullopt;
  }
  return builder.Finish(reader.errors() == 0);
}

// ParsePlan, ended early (with a meaningless result) once *cancel is set.
// `accepted`: the caller has (or will have, and will otherwise discard the
// result) the schema's word that the document is valid, so a document
// without the schema may be read with ScanXml. At most
// limits.max_diagnostics are reported, the last with a note of the rest.
// `released`, if set: `xml` is the caller's to give back, and the scan of
// an accepted document gives back what it has read (*released then says
// whether it did; if so, and the scan then cannot read the document,
// nullopt and nothing reported: the caller must read it again).
std::optional<Plan> ParseCancellable(std::string_view xml, std::string file,
                                     const FrontEndOptions& options,
                                     DiagnosticSink& sink,
                                     const std::atomic<bool>* cancel,
                                     bool accepted, bool* released = nullptr) {
  CappedSink capped(sink, std::max<size_t>(options.limits.max_diagnostics, 1));
  std::optional<Plan> plan = ParseUncapped(xml, std::move(file), options,
                                           capped, cancel, accepted, released);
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
  build_options.schema_grammar = {};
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
  if (!CheckUtf8(xml, utf8.has_value(), file, sink)) return false;
  PositionMap positions(xml);
  XercesReader reader(file, positions, content, sink, /*validating=*/true,
                      /*cancel=*/nullptr);
  return reader.Run(xml, utf8.has_value(), xsd) && reader.errors() == 0;
}

bool SchemaAccepts(std::string_view xml, const FrontEndOptions& options) {
  return ValidateOnly(xml, options.schema_xsd, options.limits.max_file_bytes,
                      nullptr, options.schema_grammar) == SchemaVerdict::kValid;
}

namespace {

// Reads `path` for LoadPlanFile and LoadPlanFileThen: the bytes, or the
// result to return (a failed read, or nothing after a size BIM004).
// `hash`, if set, hashes what is read (ReadFileBytes).
std::optional<LoadResult> ReadPlanBytes(const std::string& path,
                                        const FrontEndOptions& options,
                                        DiagnosticSink& sink,
                                        std::string& bytes,
                                        ByteHasher* hash = nullptr) {
  LoadResult result;
  bool too_large = false;
  result.status = ReadFileBytes(path, options.limits.max_file_bytes, bytes,
                                too_large, hash);
  if (!result.status.ok()) return result;
  if (too_large) {
    sink.Report(MakeDiagnostic<Code::kLimitExceeded>(
        path, SourceLoc{}, "file size",
        fmt::format("{} bytes", options.limits.max_file_bytes)));
    return result;
  }
  return std::nullopt;
}

using Then = std::function<void(const Plan&, DiagnosticSink&)>;

// The size of `path` by stat when it is a regular file, else nullopt.
std::optional<uint64_t> RegularFileSize(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
    return std::nullopt;
  }
  return static_cast<uint64_t>(st.st_size);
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

// What a BackgroundValidator reads: the file at a path, or bytes in hand.
enum class ValidatorInput : uint8_t { kFile, kBytes };

// SchemaAccepts on a thread of its own from construction: of the file at
// `source` as that thread reads it (kFile: ValidateFile, which screens
// the prolog it reads before xerces sees a byte of it, so the thread may
// start before the load has read anything), or of the bytes `source`
// (kBytes: a pipe's, which cannot be read twice, screened again by
// ValidateOnly). Of a file, the digest of what the thread read then tells
// whether it was the load's bytes. On every way out (an early return, an
// exception from the build, say memory, too) the thread is told to stop
// first and then joined, so nothing waits for a validation whose answer
// is no longer needed.
class BackgroundValidator {
 public:
  BackgroundValidator(ValidatorInput input, const std::string& source,
                      const FrontEndOptions& options)
      : thread_([this, input, &source, &options] {
          try {
            const SchemaVerdict verdict =
                input == ValidatorInput::kFile
                    ? ValidateFile(source, options.schema_xsd,
                                   options.limits.max_file_bytes, &cancel_,
                                   fed_, options.schema_grammar)
                    : ValidateOnly(source, options.schema_xsd,
                                   options.limits.max_file_bytes, &cancel_,
                                   options.schema_grammar);
            if (verdict == SchemaVerdict::kInvalid ||
                verdict == SchemaVerdict::kRefused) {
              invalid_ = true;
            }
            refused_ = verdict == SchemaVerdict::kRefused;
            cancelled_ = verdict == SchemaVerdict::kCancelled;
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
  // Waits for the thread to end; again, it returns at once.
  void Join() {
    if (thread_.joinable()) thread_.join();
  }
  // After Join: whether Cancel stopped it before it finished.
  [[nodiscard]] bool cancelled() const { return cancelled_; }
  // After Join: whether its screen refused what it read (kRefused), so
  // that xerces read none of it.
  [[nodiscard]] bool refused() const { return refused_; }
  // After Join, of a file it read itself: what it read (ValidateFile).
  [[nodiscard]] const ByteDigest& fed() const { return fed_; }

 private:
  std::atomic<bool> invalid_{false};
  std::atomic<bool> cancel_{false};
  bool cancelled_ = false;
  bool refused_ = false;
  ByteDigest fed_;
  std::jthread thread_;  // last: it starts once the flags exist
};

// How BuildBesideValidation went, when its build was not kept.
struct Abandoned {
  bool validator_cancelled = false;
  // The file must be read again for the reference: the build gave back
  // part of `bytes`, or the validator read other bytes than they are, or
  // rejected what it read (which may not be `bytes`).
  bool read_again = false;
  bool given_back = false;
  bool validator_refused = false;
};

// LoadPlanFileThen's fast way: validate on a second thread while this one
// builds the plan without the schema and runs `then` on it. When the
// document is valid, that build reports what the validating parse reports
// and builds its plan: the builder applies the schema's defaults and reads
// values as the schema normalizes them (tests/compiler/
// overlapped_load_test.cc and the front-end fuzzer hold the two to it),
// and the schema has nothing to add. When it is not, the work is thrown
// away (the build stops as soon as the validator knows) and nullopt tells
// the caller to run the reference from the start, `abandoned` saying how.
//
// Of a `regular` file (one that can be read again; a pipe cannot), the
// `validator` reads its own copy and the build gives back `bytes` behind
// its scan, so that by the end of the build the file costs next to
// nothing (docs/performance.md, "The file's bytes"); `loaded` is the
// digest of `bytes`, which the validator's must equal for the build to be
// kept: else the file changed between the two reads. `bytes` passed
// ValidatorReads, so the build may give them back.
std::optional<LoadResult> BuildBesideValidation(
    const std::string& bytes, const ByteDigest& loaded, const std::string& path,
    const FrontEndOptions& options, DiagnosticSink& sink, const Then& then,
    bool regular, BackgroundValidator& validator, Abandoned& abandoned) {
  FrontEndOptions build_options = options;
  build_options.schema_xsd = {};
  build_options.schema_grammar = {};
  DiagnosticList built_report;
  DiagnosticList then_report;
  bool released = false;
  std::optional<Plan> plan = ParseCancellable(
      bytes, path, build_options, built_report, &validator.invalid(),
      /*accepted=*/true, regular ? &released : nullptr);
  // A build that stopped at a limit is not kept whatever the schema says
  // (the reference stops there too, having reported what comes before
  // it): the validator's answer is not worth waiting for, and on a
  // hostile document (100,000 levels deep) it would take minutes.
  const bool stopped = !plan || HasCode(built_report, Code::kLimitExceeded);
  const bool clean = plan && !built_report.HasErrors();
  if (clean && !validator.invalid()) then(*plan, then_report);
  if (stopped) validator.Cancel();
  validator.Join();
  // Compared only when the validator read the whole file (it said kValid).
  const bool changed =
      regular && !stopped && !validator.invalid() && validator.fed() != loaded;
  abandoned.validator_cancelled = validator.cancelled();
  abandoned.validator_refused = validator.refused();
  // A rejection by the validator of a regular file is about the bytes it
  // read itself, which need not be `bytes`: the reference reads the file
  // again, so that it reports on what was rejected, not on an earlier
  // version (its digest, cut short by the rejection, cannot tell).
  abandoned.read_again =
      released || changed || (regular && validator.invalid());
  abandoned.given_back = released;
  if (stopped || validator.invalid() || changed) return std::nullopt;
  Replay(built_report, sink);
  Replay(then_report, sink);
  LoadResult result;
  result.plan = std::move(plan);
  result.then_ran = clean;
  result.bytes_given_back = released;
  return result;
}

// Of a regular file to be validated beside the build (by its size from
// stat), the validator that starts before the load's read, so that the
// validation, the critical path, does not wait for it (docs/
// performance.md, "Validation on a second thread"): it screens what it
// reads itself (ValidateFile). With FrontEndOptions::between_reads set,
// its read comes first for certain: the thread is waited for, and then
// the hook runs, before the load reads.
void StartBeforeTheRead(std::optional<BackgroundValidator>& validator,
                        const std::string& path, const FrontEndOptions& options,
                        std::optional<uint64_t> size) {
  if (size && *size >= options.overlap_min_bytes &&
      *size <= options.limits.max_file_bytes) {
    validator.emplace(ValidatorInput::kFile, path, options);
    if (options.between_reads) {
      validator->Join();
      options.between_reads();
    }
  }
}

}  // namespace

LoadResult LoadPlanFileThen(const std::string& path,
                            const FrontEndOptions& options,
                            DiagnosticSink& sink, const Then& then) {
  // Before the validator, which may read it (kBytes) until it is joined.
  std::string bytes;
  const bool validate = !options.schema_xsd.empty();
  // A regular file validated beside the build is read twice, once by the
  // load and once by the validator: the two are compared by their digests.
  const std::optional<uint64_t> size =
      validate ? RegularFileSize(path) : std::nullopt;
  const bool regular = size.has_value();
  std::optional<BackgroundValidator> validator;
  StartBeforeTheRead(validator, path, options, size);
  // From here on, every return stops and joins a validator that runs
  // (its destructor) before the result leaves.
  ByteHasher hasher;
  if (auto early = ReadPlanBytes(path, options, sink, bytes,
                                 regular ? &hasher : nullptr)) {
    return std::move(*early);
  }
  // What the validator must not read is screened on the load's bytes too:
  // those the build may give back. Refused, the reference reports why.
  if (!validate || bytes.size() < options.overlap_min_bytes ||
      !ValidatorReads(bytes, options.limits.max_file_bytes)) {
    bool refused = false;
    if (validator) {
      validator->Cancel();
      validator->Join();
      refused = validator->refused();
      validator.reset();
    }
    LoadResult result = ReferenceLoad(bytes, path, options, sink, then);
    result.validator_refused = refused;
    return result;
  }
  if (!validator) {
    // A file that grew past overlap_min_bytes after the stat, or a pipe.
    if (regular && options.between_reads) options.between_reads();
    validator.emplace(regular ? ValidatorInput::kFile : ValidatorInput::kBytes,
                      regular ? path : bytes, options);
  }
  Abandoned abandoned;
  if (std::optional<LoadResult> built =
          BuildBesideValidation(bytes, hasher.Digest(), path, options, sink,
                                then, regular, *validator, abandoned)) {
    return std::move(*built);
  }
  validator.reset();
  // The build gave back what it had read of a document it then did not
  // keep, or the file changed under the load: the reference reads the
  // file again, and so reports on the file as it is at this second read,
  // as a load started now would. The header's "the sequence above runs
  // from the start" includes the read.
  if (abandoned.read_again) {
    if (auto early = ReadPlanBytes(path, options, sink, bytes)) {
      early->bytes_given_back = abandoned.given_back;
      early->validator_refused = abandoned.validator_refused;
      return std::move(*early);
    }
  }
  LoadResult result = ReferenceLoad(bytes, path, options, sink, then);
  result.validator_cancelled = abandoned.validator_cancelled;
  result.bytes_given_back = abandoned.given_back;
  result.validator_refused = abandoned.validator_refused;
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
