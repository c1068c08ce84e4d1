// SPDX-License-Identifier: Apache-2.0
// Turning user strings into DOT text. Every string from a plan goes
// through one of these: names, messages and values may hold quotes,
// backslashes, line breaks, markup characters or (in hand-built plans)
// invalid UTF-8 and control characters, none of which may break the DOT
// or the SVG that Graphviz makes from it.
#ifndef BIIMAPS_RENDER_DOT_TEXT_H_
#define BIIMAPS_RENDER_DOT_TEXT_H_

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace biimaps::render {

// Valid UTF-8 without control characters: tabs become spaces, "\r\n" and
// '\r' become '\n', invalid bytes and other control characters U+FFFD.
std::string CleanText(std::string_view text);

// Text for an HTML-like label: & < > " ' as entities, line breaks as
// <BR/>, and a backslash doubled (Graphviz expands \N, \G, ... in label
// text, after decoding entities). Cleans the text first.
std::string HtmlText(std::string_view text);

// A DOT double-quoted string for a tooltip, quotes included, that Graphviz
// shows exactly as `text`: quotes as \", line breaks as \n, & as &amp;,
// and a backslash as four, because Graphviz unescapes a tooltip twice
// (once when it reads the string, once when it expands \N, \G, ...).
// Cleans the text first.
std::string TooltipString(std::string_view text);

// Breaks clean text into lines of at most `width` code points, at spaces
// where it can and inside words longer than a line. Existing line breaks
// are kept. Never returns an empty vector.
std::vector<std::string> WrapText(std::string_view text, size_t width);

// At most `max` code points of clean text, with "…" appended when cut.
std::string Truncate(std::string_view text, size_t max);

}  // namespace biimaps::render

#endif  // BIIMAPS_RENDER_DOT_TEXT_H_
