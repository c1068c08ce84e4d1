// SPDX-License-Identifier: Apache-2.0
#include "lsp/project_config.h"

#include <utility>

#include "compiler/file_io.h"

namespace biimaps::lsp {
namespace {

namespace fs = std::filesystem;

// As `biimaps lint` reads it (cli/lint_config.cc): a configuration file is
// a few lines, this only stops a mistaken path from being read whole.
constexpr uint64_t kMaxConfigBytes = 1 << 20;

bool SameProblems(const std::vector<Diagnostic>& a,
                  const std::vector<Diagnostic>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].code != b[i].code || a[i].loc != b[i].loc ||
        a[i].message != b[i].message) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::vector<Diagnostic> CheckConfigText(const std::string& text,
                                        const std::string& path) {
  DiagnosticList list;
  (void)lint::ParseConfig(text, path, list);
  return list.Take();
}

bool IsConfigPath(const std::string& path) {
  return fs::path(path).filename() == lint::kConfigFileName;
}

const ProjectConfigs::File* ProjectConfigs::Load(const std::string& path) {
  std::error_code ec;
  const fs::file_time_type mtime = fs::last_write_time(path, ec);
  const uintmax_t size = ec ? 0 : fs::file_size(path, ec);
  auto [at, fresh] = files_.try_emplace(path);
  File& file = at->second;
  if (!fresh && !ec && file.mtime == mtime && file.size == size) return &file;
  std::vector<Diagnostic> before = std::move(file.problems);
  file = File{mtime, size, std::nullopt, {}};
  std::string text;
  bool too_large = false;
  if (Status read = ReadFileBytes(path, kMaxConfigBytes, text, too_large);
      !read.ok()) {
    errors_.push_back(read.message());
  } else if (too_large) {
    errors_.push_back("'" + path + "' is not a biimaps.toml: over 1 MiB");
  } else {
    DiagnosticList list;
    file.config = lint::ParseConfig(text, path, list);
    file.problems = list.Take();
  }
  if (!SameProblems(before, file.problems)) {
    changed_.push_back({path, file.problems});
  }
  return &file;
}

PlanSettings ProjectConfigs::For(const std::string& plan_path) {
  PlanSettings out;
  if (!fs::path(plan_path).is_absolute()) return out;
  const std::optional<std::string> found =
      lint::FindConfig(fs::path(plan_path).parent_path().string());
  if (!found) return out;
  const File* file = Load(*found);
  if (file == nullptr || !file->config) return out;
  lint::ConfigSettings settings = lint::SettingsFor(*file->config, plan_path);
  out.disabled = std::move(settings.disable);
  out.werror = settings.werror.value_or(false);
  out.deep = settings.deep.value_or(true);
  out.deep_budget = settings.deep_budget.value_or(out.deep_budget);
  return out;
}

void ProjectConfigs::Forget() {
  for (auto& [path, file] : files_) file.size = UINTMAX_MAX;  // stale
}

std::vector<ConfigProblems> ProjectConfigs::TakeChanged() {
  return std::exchange(changed_, {});
}

std::vector<std::string> ProjectConfigs::TakeErrors() {
  return std::exchange(errors_, {});
}

}  // namespace biimaps::lsp
