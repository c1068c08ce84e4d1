// Whether to colour output, decided once in main from the environment.
#ifndef BIIMAPS_CLI_TERMINAL_H_
#define BIIMAPS_CLI_TERMINAL_H_

#include <string_view>

namespace biimaps::cli {

// Colour by default only on a terminal, and never when NO_COLOR is set to
// a non-empty value (https://no-color.org) or TERM is "dumb". The getenv
// results are passed in (nullptr: unset) so this is testable.
bool WantColor(bool stdout_is_tty, const char* no_color, const char* term);

// The --color option: "always", "never" or "auto" (keep `automatic`).
// REQUIRES: choice is one of the three.
bool ResolveColorChoice(std::string_view choice, bool automatic);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_TERMINAL_H_
