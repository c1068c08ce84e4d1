// SPDX-License-Identifier: Apache-2.0
#include "cli/plan_input.h"

#include <CLI/CLI.hpp>
#include <istream>
#include <ostream>

#include "compiler/xml_frontend.h"

namespace biimaps::cli {

std::optional<PlanSource> OpenPlanArgument(const std::string& arg,
                                           const std::string& stdin_name,
                                           const Io& io) {
  if (!IsStdinArgument(arg)) return PlanSource{arg, std::nullopt};
  if (io.in == nullptr) {
    io.err << "error: '-' reads the plan from standard input, and there is "
              "none\n";
    return std::nullopt;
  }
  // One byte past the limit is enough for the front end to say BIM004;
  // reading on would only fill memory.
  const uint64_t limit = FrontEndLimits{}.max_file_bytes + 1;
  std::string text;
  char buffer[1 << 16];
  while (text.size() < limit && io.in->good()) {
    const uint64_t want =
        std::min<uint64_t>(sizeof buffer, limit - text.size());
    io.in->read(buffer, static_cast<std::streamsize>(want));
    text.append(buffer, static_cast<size_t>(io.in->gcount()));
  }
  if (io.in->bad()) {
    io.err << "error: cannot read standard input\n";
    return std::nullopt;
  }
  return PlanSource{stdin_name, std::move(text)};
}

void AddStdinFilenameOption(CLI::App& sub, std::string& name) {
  name = std::string(kDefaultStdinName);
  sub.add_option("--stdin-filename", name,
                 "the name diagnostics give a plan read from standard "
                 "input ('-'); default <stdin>")
      ->type_name("NAME");
}

}  // namespace biimaps::cli
