// SPDX-License-Identifier: Apache-2.0
// The xerces-c side of the front end: SAX2 with every DTD, entity and
// external resource refused, errors located at the tag they are about,
// the XSD grammar loaded once per schema text (from its serialised form
// when it comes with one) and shared by every parse (and thread), and the
// validation-only parse that LoadPlanFileThen runs beside the build,
// which can be cancelled between tokens. No xerces type
// crosses this header. Internal to the front end
// (compiler/xml_frontend.cc); documents reach it screened
// (compiler/input_screen.h).
#ifndef BIIMAPS_COMPILER_XERCES_READER_H_
#define BIIMAPS_COMPILER_XERCES_READER_H_

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/byte_hash.h"
#include "compiler/diagnostic.h"
#include "compiler/position_map.h"
#include "compiler/xml_document.h"

namespace biimaps {

// Initializes xerces-c once per process. Every parse calls it first.
void EnsureXercesInitialized();

// The grammar of `xsd`, loaded as every parse loads it, serialised for
// the grammar cache to read instead of parsing `xsd` (schema/ makes one
// of the plan schema at build time: FrontEndOptions::schema_grammar).
// The blob: 8 bytes "biimapsG"; four 64-bit words in the machine's byte
// order, the length and hash (compiler/byte_hash.h) of `xsd`, then of the
// payload; the payload, xerces-c's XMLGrammarPoolImpl::serializeGrammars
// output of the unlocked pool. The same `xsd` and xerces give the same
// bytes. nullopt when `xsd` does not load cleanly.
[[nodiscard]] std::optional<std::vector<unsigned char>> SerializeGrammar(
    std::string_view xsd);

// Where the grammar cache's grammar of a schema text came from.
enum class GrammarOrigin : uint8_t {
  kDeserialized,  // the serialised grammar it was given
  kParsed,        // the XSD text (no usable serialised grammar)
  kUnloaded,      // neither: the XSD does not load, or the cache is full
};

// The grammar cache's entry for `xsd`, made now if there is none: from
// `grammar` when that is SerializeGrammar's blob of this very `xsd` text
// (its digest says so, and its payload is whole) and this xerces-c reads
// it; else by parsing `xsd`. Every parse that validates against `xsd`
// uses this entry, made by whichever call came first; parses report the
// same either way. Thread-safe.
[[nodiscard]] GrammarOrigin CachedGrammarOrigin(
    std::string_view xsd, std::span<const unsigned char> grammar);

class XercesHandler;  // the SAX2 callbacks, compiler/xerces_reader.cc

// One SAX2 pass over a screened document: its elements to `content`, what
// the parser finds to `sink` (held back until the root element is seen,
// so a root whose format is unsupported can drop earlier errors).
// `validating`: schema errors can arrive (their sites are tracked).
// `cancel`, if set, ends the parse at the next element once it is true.
class XercesReader {
 public:
  XercesReader(std::string file, PositionMap& positions,
               XmlContentHandler& content, DiagnosticSink& sink,
               bool validating, const std::atomic<bool>* cancel);
  ~XercesReader();
  XercesReader(const XercesReader&) = delete;
  XercesReader& operator=(const XercesReader&) = delete;

  // A finding of this parse from elsewhere (the plan builder's limits and
  // format): counted, and ordered, with the parser's own.
  void Report(Diagnostic d);
  // Errors reported so far, the parser's and Report's.
  [[nodiscard]] size_t errors() const;

  // Parses `xml`, validating against `xsd` unless it is empty (with the
  // grammar cache's entry: CachedGrammarOrigin, `grammar` its serialised
  // form or empty). `transcoded`: `xml` is a UTF-16 document re-encoded
  // as UTF-8, whose declaration is not to be believed. False when the
  // schema itself did not load (reported): a build defect.
  [[nodiscard]] bool Run(std::string_view xml, bool transcoded,
                         std::string_view xsd,
                         std::span<const unsigned char> grammar = {});

 private:
  std::unique_ptr<XercesHandler> handler_;
};

// kRefused: not valid, and not one byte of it was given to xerces (the
// screen before the parse refused it).
enum class SchemaVerdict : uint8_t { kValid, kInvalid, kCancelled, kRefused };

// Whether `xml` is valid against `xsd`, by a parse that builds nothing and
// ends at the first error. What the reference parse refuses before xerces
// (over max_file_bytes, empty, a DOCTYPE) or reads specially (UTF-16) is
// kRefused (ValidatorReads). Read token by token (xerces' progressive
// parse), so that *cancel, once set, ends it within one token with
// kCancelled: the caller no longer needs the answer. `grammar`: as in
// XercesReader::Run. Thread-safe.
[[nodiscard]] SchemaVerdict ValidateOnly(
    std::string_view xml, std::string_view xsd, uint64_t max_file_bytes,
    const std::atomic<bool>* cancel,
    std::span<const unsigned char> grammar = {});

// Whether ValidateOnly would give xerces `xml` at all: false for what the
// reference parse refuses before xerces or reads specially (over
// max_file_bytes, empty, a DOCTYPE, UTF-16), which ValidateOnly calls
// kRefused without a parse. Reads the prolog only (for a document in
// UTF-16 or UTF-32 without a byte order mark, in a narrowed copy).
[[nodiscard]] bool ValidatorReads(std::string_view xml,
                                  uint64_t max_file_bytes);

// The first bytes that ValidateFile screens before xerces reads any: a
// file's prolog must end within them (ScreenHead, compiler/
// input_screen.h), else it is kRefused. One piece of the file as it is
// read, so the screen needs no buffer or read of its own.
inline constexpr size_t kScreenedHeadBytes = size_t{1} << 20;

// ValidateOnly on the file at `path` as this call reads it: xerces reads
// it through a stream of its own that pread()s it 1 MiB at a time (so the
// file costs this parse no more than that in memory, whatever the
// caller does with a copy it read before), and `fed` gets the count and
// hash (compiler/byte_hash.h) of every byte read, to the end of the file
// when the verdict is kValid. The verdict is about those bytes. Before
// xerces reads any of them, the first kScreenedHeadBytes (the whole
// file, if shorter) are screened (ScreenHead, compiler/input_screen.h):
// kRefused, and xerces never created, unless they show a byte-oriented
// UTF-8 prolog that ends within them and is followed by no DOCTYPE, so
// that what ValidatorReads refuses (blank, a DOCTYPE, UTF-16) never
// reaches xerces whoever holds what bytes. kInvalid also when the file
// cannot be opened or read, is not a regular file, or holds more than
// max_file_bytes (it reads no more than one piece past that). `grammar`:
// as in XercesReader::Run. Thread-safe.
[[nodiscard]] SchemaVerdict ValidateFile(
    const std::string& path, std::string_view xsd, uint64_t max_file_bytes,
    const std::atomic<bool>* cancel, ByteDigest& fed,
    std::span<const unsigned char> grammar = {});

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_XERCES_READER_H_
