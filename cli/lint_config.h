// SPDX-License-Identifier: Apache-2.0
// The biimaps.toml files that govern the plans of one `biimaps lint` run
// (docs/configuration.md): found by walking up from each argument, or the
// one --config names, each read and checked once.
#ifndef BIIMAPS_CLI_LINT_CONFIG_H_
#define BIIMAPS_CLI_LINT_CONFIG_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "lint/config.h"

namespace biimaps::cli {

class ProjectConfigs {
 public:
  // `explicit_path`: --config (used for every plan); `off`: --no-config.
  ProjectConfigs(std::string explicit_path, bool off);

  // The configuration for an argument: a plan file, a directory (searched
  // from itself), or the --stdin-filename of standard input. Reads and
  // checks the file the first time; nullptr when there is none or it has
  // problems (then recorded for Problems and failed()).
  const lint::Config* For(const std::string& argument, bool is_directory);

  // Whether any configuration could not be read or has BIM8xx findings.
  [[nodiscard]] bool failed() const { return failed_; }
  // Why: the I/O errors (one line each) and the located findings of each
  // file, in the order the files were read.
  [[nodiscard]] const std::vector<std::string>& io_errors() const {
    return io_errors_;
  }
  [[nodiscard]] std::vector<std::pair<std::string, std::vector<Diagnostic>>>&
  findings() {
    return findings_;
  }

 private:
  const lint::Config* Load(const std::string& path);

  std::string explicit_path_;
  bool off_;
  bool failed_ = false;
  std::map<std::string, std::optional<lint::Config>> loaded_;
  std::vector<std::string> io_errors_;
  std::vector<std::pair<std::string, std::vector<Diagnostic>>> findings_;
};

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_LINT_CONFIG_H_
