// SPDX-License-Identifier: Apache-2.0
// The checks the front end makes on a document's bytes before any parser
// sees them, and the re-encoding of UTF-16 documents. Each refusal is a
// located diagnostic: too large or empty, a DOCTYPE anywhere in the
// prolog, UTF-8 that does not decode. Internal to the front end
// (compiler/xml_frontend.cc, compiler/xerces_reader.cc).
#ifndef BIIMAPS_COMPILER_INPUT_SCREEN_H_
#define BIIMAPS_COMPILER_INPUT_SCREEN_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "compiler/diagnostic.h"
#include "compiler/position_map.h"
#include "compiler/source_loc.h"

namespace biimaps {

// Whether the document starts with a UTF-16 byte order mark.
[[nodiscard]] bool HasUtf16Bom(std::string_view xml);

// A UTF-16 document (by its BOM) as UTF-8, so that one byte-based
// position map serves every document; nullopt for other documents, and
// for UTF-16 that does not decode (xerces then reports it).
[[nodiscard]] std::optional<std::string> Utf16ToUtf8(std::string_view xml);

// Appends the UTF-8 form of the UTF-16 string [s, s + n) to `out`; a
// surrogate pair is one code point.
void AppendUtf16AsUtf8(const char16_t* s, size_t n, std::string& out);

// xerces calls startDTD only for some DOCTYPEs (not for a bare
// `<!DOCTYPE plan>`), so the prolog is also scanned before parsing, in
// whatever encoding the first bytes say, to its end however long it is
// (comments and processing instructions may fill megabytes); the xerces
// handler asks xerces as well (compiler/xerces_reader.cc). Returns where a
// DOCTYPE starts, if there is one.
[[nodiscard]] std::optional<SourceLoc> FindDoctype(std::string_view xml);

// Skips the part of a byte-oriented (UTF-8 or narrowed) prolog that can
// come before a DOCTYPE or the root: a UTF-8 BOM, white space, comments
// and processing instructions (the XML declaration among them). Returns
// the offset of what follows them (a DOCTYPE, the root, anything else),
// or npos when the text ends first or a comment or processing instruction
// is not closed. FindDoctype and plan discovery (compiler/plan_files.h)
// both read the prolog with it.
[[nodiscard]] size_t SkipXmlProlog(std::string_view xml);

// What a validator that reads a file itself (ValidateFile, compiler/
// xerces_reader.h) makes of the file's first bytes, `head`, before xerces
// reads any of them; `whole`: `head` is all of the file. kReads when they
// show a prolog that ends within them, read a byte at a time (the layout
// FindDoctype detects), UTF-8 by its declaration or for want of one, and
// followed by '<' and anything but '!': then every document that starts
// with `head` has no UTF-16 byte order mark, is not blank and has no
// DOCTYPE (ValidatorReads, size aside), and xerces reads its prolog as
// SkipXmlProlog does. kMore when `head` ends before it shows as much.
// kRefuses otherwise: a UTF-16 or UTF-32 layout (with a byte order mark
// or without), another encoding declared, a blank document, a DOCTYPE,
// or anything else after the prolog that starts with "<!".
enum class HeadScreen : uint8_t { kReads, kMore, kRefuses };
[[nodiscard]] HeadScreen ScreenHead(std::string_view head, bool whole);

// What is refused before any parse: too large, empty, a DOCTYPE. False
// when it reported one of them.
// `what` completes "the document is empty: ".
[[nodiscard]] bool PrecheckDocument(std::string_view xml,
                                    const std::string& file,
                                    uint64_t max_file_bytes,
                                    std::string_view what,
                                    DiagnosticSink& sink);

// xerces reports broken UTF-8 where its decode buffer ends, often lines
// away; this finds it first and reports it where it is. False when it
// reported. `transcoded`: the document was UTF-16, now UTF-8. One pass
// over the text; the location of a bad byte (as PositionMap::LocOf gives
// it) is found by a second walk up to it, so no line table is needed.
[[nodiscard]] bool CheckUtf8(std::string_view xml, bool transcoded,
                             const std::string& file, DiagnosticSink& sink);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_INPUT_SCREEN_H_
