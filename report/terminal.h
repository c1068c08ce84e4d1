// SPDX-License-Identifier: Apache-2.0
// Whether to colour output, decided once in main from the environment.
#ifndef BIIMAPS_REPORT_TERMINAL_H_
#define BIIMAPS_REPORT_TERMINAL_H_

#include <string>
#include <string_view>

namespace biimaps::report {

// Colour by default only on a terminal, and never when NO_COLOR is set to
// a non-empty value (https://no-color.org) or TERM is "dumb". The getenv
// results are passed in (nullptr: unset) so this is testable.
bool WantColor(bool stdout_is_tty, const char* no_color, const char* term);

// The --color option: "always", "never" or "auto" (keep `automatic`).
// REQUIRES: choice is one of the three.
bool ResolveColorChoice(std::string_view choice, bool automatic);

// `text` with every control character escaped, for any text that comes
// from a plan and goes to a terminal (a diagnostic's message, notes and
// help, a plan or goal name): a C0 control or DEL as \xHH (tab too: a
// message is one line), a C1 control U+0080..U+009F as \u00HH, a byte
// that is not UTF-8 as \xHH. Everything else is copied (a backslash
// too: an escape spelled out in a plan is harmless text). With or without
// colour, ESC, BEL or CSI from a plan never reaches the terminal.
std::string EscapeControls(std::string_view text);
// EscapeControls line by line: the line breaks of a multi-line text (a
// timeline, a report) are kept, every other control character escaped.
std::string EscapeControlsByLine(std::string_view text);

}  // namespace biimaps::report

#endif  // BIIMAPS_REPORT_TERMINAL_H_
