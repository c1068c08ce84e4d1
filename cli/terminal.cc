#include "cli/terminal.h"

namespace biimaps::cli {

bool WantColor(bool stdout_is_tty, const char* no_color, const char* term) {
  if (!stdout_is_tty) return false;
  if (no_color != nullptr && no_color[0] != '\0') return false;
  if (term != nullptr && std::string_view(term) == "dumb") return false;
  return true;
}

bool ResolveColorChoice(std::string_view choice, bool automatic) {
  if (choice == "always") return true;
  if (choice == "never") return false;
  return automatic;
}

}  // namespace biimaps::cli
