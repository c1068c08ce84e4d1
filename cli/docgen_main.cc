// SPDX-License-Identifier: Apache-2.0
// biimaps-docgen OUTDIR: writes the man pages and shell completions
// (cli/manual.h) under OUTDIR, in the layout `cmake --install` copies:
//   man/man1/<page>.1
//   completions/bash/<program>        (one script, under each name)
//   completions/zsh/_biimaps
//   completions/fish/<program>.fish
// Run by the build; not installed.
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "cli/manual.h"
#include "compiler/atomic_file.h"

namespace {

namespace fs = std::filesystem;

bool Write(const fs::path& path, const std::string& bytes) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (biimaps::Status error =
          biimaps::WriteFileAtomically(path.string(), bytes);
      !error.ok()) {
    std::cerr << "biimaps-docgen: " << error.message() << '\n';
    return false;
  }
  return true;
}

bool WriteAll(const fs::path& root) {
  using biimaps::cli::Shell;
  bool ok = true;
  for (const std::string& page : biimaps::cli::ManPageNames()) {
    std::ostringstream text;
    biimaps::cli::WriteManPage(page, text);
    ok = Write(root / "man/man1" / (page + ".1"), text.str()) && ok;
  }
  for (const std::string& program : biimaps::cli::CompletedPrograms()) {
    std::ostringstream bash;
    std::ostringstream fish;
    biimaps::cli::WriteCompletion(Shell::kBash, program, bash);
    biimaps::cli::WriteCompletion(Shell::kFish, program, fish);
    ok = Write(root / "completions/bash" / program, bash.str()) && ok;
    ok = Write(root / "completions/fish" / (program + ".fish"), fish.str()) &&
         ok;
  }
  std::ostringstream zsh;
  biimaps::cli::WriteCompletion(Shell::kZsh, "biimaps", zsh);
  return Write(root / "completions/zsh/_biimaps", zsh.str()) && ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: biimaps-docgen OUTDIR\n";
    return 2;
  }
  return WriteAll(argv[1]) ? 0 : 2;
}
