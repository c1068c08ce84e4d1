// SPDX-License-Identifier: Apache-2.0
// One schema-validated XML document other than a plan, read with the plan
// front end's xerces-c setup (compiler/xml_frontend.h): the same checks
// before the parse (size, empty, DOCTYPE, broken UTF-8), the same refusal
// of DTDs, entities and external resources, the same located BIM001-BIM004
// diagnostics, and the same grammar cache. Elements go to a handler, which
// knows the document's language; the stoplight script reader
// (compiler/stoplight_script_file.h) is one.
#ifndef BIIMAPS_COMPILER_XML_DOCUMENT_H_
#define BIIMAPS_COMPILER_XML_DOCUMENT_H_

#include <span>
#include <string>
#include <string_view>

#include "compiler/diagnostic.h"
#include "compiler/plan_builder.h"
#include "compiler/xml_frontend.h"

namespace biimaps {

// Receives a document's elements in order, as xerces-c SAX2 reports them
// (attribute values as the schema normalizes them, defaults filled in).
class XmlContentHandler {
 public:
  virtual ~XmlContentHandler() = default;
  // Returns false to end the parse (the handler has reported why).
  virtual bool StartElement(std::string_view name,
                            std::span<const XmlAttribute> attributes,
                            const ElementSite& site) = 0;
  virtual void EndElement() = 0;
  // True once the root's start tag named a format this reader does not
  // read (and the handler reported it): schema errors found before it are
  // moot then and are dropped.
  [[nodiscard]] virtual bool DropsEarlierErrors() const { return false; }
};

// Parses `xml` (named `file` in diagnostics) against the XSD `xsd`, which
// must not be empty, feeding `content`. `what` completes the message about
// an empty document: "the document is empty: " + what (e.g. "a stoplight
// script starts with a <stoplight-script> element"). Returns true when
// neither these checks nor the parser reported an error to `sink`: the
// document is well-formed and valid and `content` saw all of it, unless it
// ended the parse itself. What `content` reports is its own business.
[[nodiscard]] bool ParseValidatedXml(
    std::string_view xml, const std::string& file, std::string_view xsd,
    const FrontEndLimits& limits, std::string_view what,
    XmlContentHandler& content, DiagnosticSink& sink);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_XML_DOCUMENT_H_
