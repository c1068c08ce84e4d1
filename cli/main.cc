// SPDX-License-Identifier: Apache-2.0
// The biimaps executables. Built three times: `biimaps`, and with
// BIIMAPS_FIXED_COMMAND as `biimaps-lint` (= `biimaps lint`) and
// `biimaps-compile` (= `biimaps compile`).
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "report/terminal.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
#ifdef BIIMAPS_FIXED_COMMAND
  args.insert(args.begin(), BIIMAPS_FIXED_COMMAND);
#endif
  biimaps::cli::Io io{
      std::cout, std::cerr,
      biimaps::report::WantColor(isatty(STDOUT_FILENO) != 0,
                                 std::getenv("NO_COLOR"), std::getenv("TERM")),
      isatty(STDERR_FILENO) != 0, &std::cin};
  int code = biimaps::cli::RunCli(args, io);
  std::cout.flush();
  return code;
}
