// The lint pipeline of `biimaps lint`: front end (with the embedded
// schema), then, when the front end found no error, the linter.
#ifndef BIIMAPS_CLI_LINT_PIPELINE_H_
#define BIIMAPS_CLI_LINT_PIPELINE_H_

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/xml_frontend.h"

namespace biimaps::cli {

// What linting one file gave.
struct FileResult {
  std::optional<IoError> io_error;      // set: nothing else was done
  std::vector<Diagnostic> diagnostics;  // in report order, not sorted
  size_t suppressed = 0;  // silenced by goals' suppress attributes
  bool linted = false;    // the linter ran (the front end found no error)
};

// Codes in `disabled` are dropped wherever they come from (front end or
// linter) and not counted. The linter runs only when the front end
// reported no error, disabled or not: it relies on a plan the front end
// accepted.
[[nodiscard]] FileResult LintFile(const std::string& path,
                                  std::span<const Code> disabled);
// The same for a plan held in memory; `path` is the name diagnostics use.
[[nodiscard]] FileResult LintXml(std::string_view xml, const std::string& path,
                                 std::span<const Code> disabled);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_LINT_PIPELINE_H_
