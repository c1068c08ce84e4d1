// SPDX-License-Identifier: Apache-2.0
// `biimaps schema`: the plan language's XSD as built into this binary, for
// editors and other validators.
#include <CLI/CLI.hpp>
#include <ostream>

#include "cli/command.h"
#include "schema/plan_schema.h"

namespace biimaps::cli {

RunFn SetupSchema(CLI::App& /*sub*/) {
  return [](const Io& io) {
    io.out << schema::PlanSchema();
    return kExitOk;
  };
}

}  // namespace biimaps::cli
