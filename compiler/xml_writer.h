// SPDX-License-Identifier: Apache-2.0
// Writing a plan back as XML (`biimaps decompile`): canonical XML that the
// front end reads back into a plan with the same binary encoding, so
// XML -> bpl -> XML -> bpl gives identical bytes.
//
// Canonical means: sections in schema order (definitions only when there
// are some; world and fleet when the plan had them, even empty), one
// attribute order per element, every number in its shortest round-trip
// form (INF, -INF, NaN as xs:double spells them), x/y/z always written,
// defaults the IR cannot tell apart from written values (priority 5,
// false flags) left out, default conditions left implicit, refs kept as
// refs, two-space indentation. Written with tinyxml2's XMLPrinter.
#ifndef BIIMAPS_COMPILER_XML_WRITER_H_
#define BIIMAPS_COMPILER_XML_WRITER_H_

#include <functional>
#include <string>
#include <string_view>

#include "compiler/plan.h"

namespace biimaps {

// The plan as an XML document. `comment`, when not empty, is written as
// an XML comment after the declaration. Never fails: a plan with
// unresolved references (kNone) writes them as empty refs, which the
// front end will then report.
std::string WritePlanXml(const Plan& plan, std::string_view comment = {});

// The same bytes handed to `sink` in order, in pieces of a few hundred
// kilobytes (the last may be shorter; none is empty), so that a large
// plan's XML is never held whole: `decompile` streams it to its output.
void WritePlanXml(const Plan& plan, std::string_view comment,
                  const std::function<void(std::string_view)>& sink);

// A double as xs:double text: shortest round-trip form, or INF/-INF/NaN.
std::string XmlNumber(double value);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_XML_WRITER_H_
