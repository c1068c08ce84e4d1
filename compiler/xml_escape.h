// SPDX-License-Identifier: Apache-2.0
// Escaping text for XML and SVG output. Every writer that builds markup by
// hand (the stoplight script writer, the plan-family generator, the sweep
// charts) escapes through this one function, so they agree on what is safe.
#pragma once

#include <string>
#include <string_view>

namespace biimaps {

// `text` made safe for an XML attribute value in double quotes or for
// character data: & < > " become entity references and other C0 control
// characters numeric references (&#x9;), so a tab or newline in an
// attribute survives attribute-value normalisation. Bytes from 0x20 up,
// including UTF-8 sequences, pass through unchanged.
std::string EscapeXml(std::string_view text);

}  // namespace biimaps
