// SPDX-License-Identifier: Apache-2.0
// A reader of well-formed XML for the one caller that has a validator's
// word for the document: the plan build that runs beside schema
// validation (LoadPlanFileThen, through BuildAccepted in xml_frontend.h).
//
// It reports elements and their attributes as xerces-c SAX2 does without
// a schema (namespaces on, xmlns and prefixed attributes left out,
// attribute values normalized as XML 1.0 §3.3.3 normalizes CDATA
// attributes), and nothing else: text, comments and processing
// instructions are skipped. It reads only the common case, UTF-8 XML 1.0
// without a DOCTYPE, byte order mark or CDATA section, and element names
// without a prefix; for anything else, and for anything it finds
// malformed, it answers kNotRead and the caller reads the document with
// xerces instead. It checks well-formedness only as far as it must to
// stay safe: on any input it ends, never reads outside the buffer, and
// never reports more ends than starts. What it reports for a malformed
// document that it does not notice is meaningless, which is why only a
// document that the schema accepts may depend on it.
//
// It reads the document front to back and never looks back: once it has
// reported a start tag, it reads nothing before that tag's '<' again (it
// keeps copies of the open elements' names), so a handler may give back
// the bytes before it (compiler/xml_frontend.cc does, and
// tests/compiler/xml_scan_test.cc overwrites them to show it).
#ifndef BIIMAPS_COMPILER_XML_SCAN_H_
#define BIIMAPS_COMPILER_XML_SCAN_H_

#include <cstddef>
#include <span>
#include <string_view>

#include "compiler/plan_builder.h"

namespace biimaps {

class XmlScanHandler {
 public:
  virtual ~XmlScanHandler() = default;
  // An element starts. Its start tag is xml[tag_begin, tag_end): from its
  // '<' to just past its '>'. The views live until the call returns.
  // Returns false to end the scan (ScanStatus::kStopped).
  virtual bool StartElement(std::string_view name,
                            std::span<const XmlAttribute> attributes,
                            size_t tag_begin, size_t tag_end) = 0;
  virtual void EndElement() = 0;
};

enum class ScanStatus : uint8_t {
  kDone,     // the whole document was read
  kStopped,  // the handler ended it
  kNotRead,  // a construct this scanner leaves to xerces, or malformed
};

[[nodiscard]] ScanStatus ScanXml(std::string_view xml, XmlScanHandler& handler);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_XML_SCAN_H_
