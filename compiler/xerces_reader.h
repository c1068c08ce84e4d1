// SPDX-License-Identifier: Apache-2.0
// The xerces-c side of the front end: SAX2 with every DTD, entity and
// external resource refused, errors located at the tag they are about,
// the XSD grammar loaded once per schema text and shared by every parse
// (and thread), and the validation-only parse that LoadPlanFileThen runs
// beside the build, which can be cancelled between tokens. No xerces type
// crosses this header. Internal to the front end
// (compiler/xml_frontend.cc); documents reach it screened
// (compiler/input_screen.h).
#ifndef BIIMAPS_COMPILER_XERCES_READER_H_
#define BIIMAPS_COMPILER_XERCES_READER_H_

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "compiler/diagnostic.h"
#include "compiler/position_map.h"
#include "compiler/xml_document.h"

namespace biimaps {

// Initializes xerces-c once per process. Every parse calls it first.
void EnsureXercesInitialized();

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

  // Parses `xml`, validating against `xsd` unless it is empty.
  // `transcoded`: `xml` is a UTF-16 document re-encoded as UTF-8, whose
  // declaration is not to be believed. False when the schema itself did
  // not load (reported): a build defect.
  [[nodiscard]] bool Run(std::string_view xml, bool transcoded,
                         std::string_view xsd);

 private:
  std::unique_ptr<XercesHandler> handler_;
};

enum class SchemaVerdict : uint8_t { kValid, kInvalid, kCancelled };

// Told, as a validating parse goes, how far into its document xerces has
// read: the bytes before `offset` are in xerces' own buffers by then, and
// the parse never reads them from the document again. Called on the
// validating thread, with offsets that only grow.
class ReadProgress {
 public:
  virtual ~ReadProgress() = default;
  virtual void ReadUpTo(size_t offset) = 0;
};

// Whether `xml` is valid against `xsd`, by a parse that builds nothing and
// ends at the first error. What the reference parse refuses before xerces
// (over max_file_bytes, empty, a DOCTYPE) or reads specially (UTF-16) is
// kInvalid. Read token by token (xerces' progressive parse), so that
// *cancel, once set, ends it within one token with kCancelled: the caller
// no longer needs the answer. `progress`, if set, hears how far xerces
// has read. Thread-safe.
[[nodiscard]] SchemaVerdict ValidateOnly(std::string_view xml,
                                         std::string_view xsd,
                                         uint64_t max_file_bytes,
                                         const std::atomic<bool>* cancel,
                                         ReadProgress* progress = nullptr);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_XERCES_READER_H_
