// SPDX-License-Identifier: Apache-2.0
#include "cli/lint_config.h"

#include <filesystem>
#include <utility>

#include "compiler/file_io.h"

namespace biimaps::cli {
namespace {

// A configuration file is a few lines; this only stops a mistaken path
// (a device, a huge file) from being read whole.
constexpr uint64_t kMaxConfigBytes = 1 << 20;

}  // namespace

ProjectConfigs::ProjectConfigs(std::string explicit_path, bool off)
    : explicit_path_(std::move(explicit_path)), off_(off) {}

const lint::Config* ProjectConfigs::For(const std::string& argument,
                                        bool is_directory) {
  if (!explicit_path_.empty()) return Load(explicit_path_);
  if (off_) return nullptr;
  std::string dir = argument;
  if (!is_directory) {
    dir = std::filesystem::path(argument).parent_path().string();
  }
  std::optional<std::string> found = lint::FindConfig(dir);
  return found ? Load(*found) : nullptr;
}

const lint::Config* ProjectConfigs::Load(const std::string& path) {
  auto [at, fresh] = loaded_.try_emplace(path);
  if (!fresh) return at->second ? &*at->second : nullptr;
  std::string text;
  bool too_large = false;
  if (Status read = ReadFileBytes(path, kMaxConfigBytes, text, too_large);
      !read.ok()) {
    io_errors_.push_back(read.message());
  } else if (too_large) {
    io_errors_.push_back("'" + path + "' is not a biimaps.toml: over 1 MiB");
  } else {
    DiagnosticList list;
    at->second = lint::ParseConfig(text, path, list);
    if (!at->second) findings_.emplace_back(path, list.Take());
  }
  if (!at->second) failed_ = true;
  return at->second ? &*at->second : nullptr;
}

}  // namespace biimaps::cli
