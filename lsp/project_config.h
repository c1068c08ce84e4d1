// SPDX-License-Identifier: Apache-2.0
// The biimaps.toml that governs each open plan (docs/editors.md, "Project
// configuration"; docs/configuration.md): the nearest one in the plan's
// directory or above (lint::FindConfig), with its overrides for the plan's
// path, as `biimaps lint` applies it. A file is read again when its
// modification time or size changed since it was read, or after Forget
// (workspace/didChangeWatchedFiles); a file with BIM801-803 problems
// governs nothing (the plan gets the defaults) and its problems are
// handed to the server to publish on the file's own URI.
#ifndef BIIMAPS_LSP_PROJECT_CONFIG_H_
#define BIIMAPS_LSP_PROJECT_CONFIG_H_

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "executor/explorer.h"
#include "lint/config.h"

namespace biimaps::lsp {

// What a biimaps.toml sets for one plan.
struct PlanSettings {
  std::vector<Code> disabled;  // dropped wherever they come from
  bool werror = false;         // warnings are published as errors
  bool deep = true;            // false: no deep check (BIM305)
  uint64_t deep_budget = executor::kDefaultDeepBudget;
  friend bool operator==(const PlanSettings&, const PlanSettings&) = default;
};

// The findings of one biimaps.toml (empty: it is fine now).
struct ConfigProblems {
  std::string path;
  std::vector<Diagnostic> diagnostics;
};

class ProjectConfigs {
 public:
  // The settings for the plan at `plan_path`, an absolute path (a path
  // that is not, such as an unsaved buffer's name, gets the defaults).
  [[nodiscard]] PlanSettings For(const std::string& plan_path);
  // Forgets what was read: every file is read again at its next use.
  void Forget();
  // The files whose problems changed since the last call (found, fixed,
  // or different), with their problems now.
  [[nodiscard]] std::vector<ConfigProblems> TakeChanged();
  // The files that could not be read since the last call (one line each,
  // for the client's log): they govern nothing.
  [[nodiscard]] std::vector<std::string> TakeErrors();

 private:
  struct File {
    std::filesystem::file_time_type mtime;
    uintmax_t size = 0;
    std::optional<lint::Config> config;
    std::vector<Diagnostic> problems;
  };
  const File* Load(const std::string& path);

  std::map<std::string, File> files_;
  std::vector<ConfigProblems> changed_;
  std::vector<std::string> errors_;
};

// The problems of a biimaps.toml given as text (an open document),
// located in it: BIM801-803 from lint::ParseConfig.
[[nodiscard]] std::vector<Diagnostic> CheckConfigText(const std::string& text,
                                                      const std::string& path);

// Whether `path` names a configuration file (its last component is
// lint::kConfigFileName).
[[nodiscard]] bool IsConfigPath(const std::string& path);

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_PROJECT_CONFIG_H_
