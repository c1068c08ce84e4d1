// SPDX-License-Identifier: Apache-2.0
#include "cli/slurm_array.h"

#include <fmt/format.h>

#include <filesystem>
#include <ostream>
#include <system_error>

#include "compiler/atomic_file.h"

namespace biimaps::cli {
namespace {

std::string Words(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& w : words) line += " " + ShellQuote(w);
  return line;
}

// What both batch scripts start with: the shebang, the #SBATCH lines
// (which sbatch reads only before the first command) and the binary.
std::string Preamble(const SlurmArraySpec& s, const std::string& name,
                     const std::string& log, const std::string& what) {
  std::string text = "#!/bin/bash\n# " + what + "\n# Written by `biimaps " +
                     s.subcommand + " --emit-slurm`; submit with submit.sh.\n";
  text += "#SBATCH --job-name=" + name + "\n";
  text += "#SBATCH --output=" + s.dir + "/logs/" + log + "\n";
  if (s.jobs > 0 && name.find("merge") == std::string::npos) {
    text += fmt::format("#SBATCH --cpus-per-task={}\n", s.jobs);
  }
  text += "set -euo pipefail\n";
  text += "if [ -z \"${BIIMAPS:-}\" ]; then BIIMAPS=" + ShellQuote(s.biimaps) +
          "; fi\n";
  text += "dir=" + ShellQuote(s.dir) + "\n";
  return text;
}

std::string TaskScript(const SlurmArraySpec& s) {
  const size_t n = s.part_lines.size();
  std::string text =
      Preamble(s, "biimaps-" + s.subcommand, "task-%a.out",
               fmt::format("Array task I of 0-{}: shard I/{} of the {} to "
                           "parts/part-I.csv.",
                           n - 1, n, s.subcommand));
  text += "i=\"${SLURM_ARRAY_TASK_ID:?not a Slurm array task}\"\n";
  text += "part=\"$dir/parts/part-$i.csv\"\n";
  text += "want=$(sed -n \"$((i + 1))p\" \"$dir/parts.txt\")\n";
  text +=
      "# Parts are written atomically: one that exists and is this shard's "
      "is\n# complete.\n"
      "if [ -e \"$part\" ] && [ \"$(head -n 1 \"$part\")\" = \"$want\" ]; "
      "then\n"
      "  echo \"shard $i: $part is complete; skipped\"\n"
      "  exit 0\n"
      "fi\n";
  const std::string jobs =
      s.jobs > 0 ? std::to_string(s.jobs) : "\"${SLURM_CPUS_PER_TASK:-1}\"";
  text += "\"$BIIMAPS\" " + ShellQuote(s.subcommand) + Words(s.command) +
          " --jobs " + jobs + fmt::format(" --shard \"$i/{}\"", n) +
          " -o \"$part\"\n";
  return text;
}

std::string MergeScript(const SlurmArraySpec& s) {
  const size_t n = s.part_lines.size();
  std::string text =
      Preamble(s, "biimaps-" + s.subcommand + "-merge", "merge.out",
               "After the array: merges the parts (refusing a missing, "
               "repeated or\n# truncated one) and draws the chart.");
  text += fmt::format(
      "parts=()\nfor i in $(seq 0 {}); do parts+=(\"$dir/parts/part-$i.csv\"); "
      "done\n",
      n - 1);
  const std::string merge =
      "\"$BIIMAPS\" " + ShellQuote(s.subcommand) + " --merge \"${parts[@]}\"";
  if (!s.merge_options.empty())
    return text + merge + Words(s.merge_options) + "\n";
  text += merge + " -o " + ShellQuote(s.results) + "\n";
  text += "\"$BIIMAPS\" " + ShellQuote(s.subcommand) + " --from " +
          ShellQuote(s.results) + " --plot " + ShellQuote(s.chart) + "\n";
  return text;
}

std::string SubmitScript(const SlurmArraySpec& s) {
  const size_t n = s.part_lines.size();
  std::string text =
      "#!/bin/bash\n"
      "# Submits the array over the shards without their complete part (all "
      "of\n# them the first time; after a failure, only the failed ones) "
      "and the merge\n# after it (--dependency=afterok). Arguments go to "
      "both sbatch calls\n# (e.g. --partition=NAME). Written by `biimaps " +
      s.subcommand + " --emit-slurm`.\nset -euo pipefail\n";
  text += "dir=" + ShellQuote(s.dir) + "\n";
  text +=
      "mapfile -t want < \"$dir/parts.txt\"\n"
      "missing=()\n"
      "for i in \"${!want[@]}\"; do\n"
      "  part=\"$dir/parts/part-$i.csv\"\n"
      "  if [ ! -e \"$part\" ] || [ \"$(head -n 1 \"$part\")\" != "
      "\"${want[$i]}\" ]; then\n"
      "    missing+=(\"$i\")\n"
      "  fi\n"
      "done\n"
      "after=()\n"
      "if [ ${#missing[@]} -gt 0 ]; then\n"
      "  array=$(IFS=,; echo \"${missing[*]}\")\n"
      "  job=$(sbatch --parsable --array=\"$array\" \"$@\" "
      "\"$dir/task.sbatch\")\n"
      "  job=${job%%;*}\n"
      "  after=(--dependency=afterok:\"$job\")\n";
  text += fmt::format(
      "  echo \"submit: array job $job, shards $array of 0-{}\"\n", n - 1);
  text +=
      "else\n"
      "  echo \"submit: every shard has its part\"\n"
      "fi\n"
      "merge=$(sbatch --parsable \"${after[@]}\" \"$@\" "
      "\"$dir/merge.sbatch\")\n"
      "echo \"submit: merge job ${merge%%;*} writes " +
      s.results + "\"\n";
  return text;
}

}  // namespace

std::string ShellQuote(const std::string& text) {
  const bool safe = !text.empty() &&
                    text.find_first_not_of(
                        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                        "0123456789_-+=./,:@%") == std::string::npos;
  if (safe) return text;
  std::string quoted = "'";
  for (char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::vector<std::pair<std::string, std::string>> SlurmArrayFiles(
    const SlurmArraySpec& spec) {
  std::string lines;
  for (const std::string& line : spec.part_lines) lines += line + '\n';
  return {{"task.sbatch", TaskScript(spec)},
          {"merge.sbatch", MergeScript(spec)},
          {"submit.sh", SubmitScript(spec)},
          {"parts.txt", lines}};
}

int WriteSlurmArray(const SlurmArraySpec& spec, const Io& io) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const char* sub : {"parts", "logs"}) {
    fs::create_directories(fs::path(spec.dir) / sub, ec);
    if (ec) {
      io.err << "error: cannot create '" << (fs::path(spec.dir) / sub).string()
             << "': " << ec.message() << '\n';
      return kExitUsage;
    }
  }
  for (const auto& [name, bytes] : SlurmArrayFiles(spec)) {
    const std::string path = (fs::path(spec.dir) / name).string();
    if (Status error = WriteFileAtomically(path, bytes); !error.ok()) {
      io.err << "error: " << error.message() << '\n';
      return kExitUsage;
    }
  }
  const fs::path submit = fs::path(spec.dir) / "submit.sh";
  fs::permissions(
      submit,
      fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
      fs::perm_options::add, ec);
  if (ec) {
    io.err << "error: cannot make '" << submit.string()
           << "' executable: " << ec.message() << '\n';
    return kExitUsage;
  }
  io.out << fmt::format("wrote a {}-task Slurm array to {}; submit with {}\n",
                        spec.part_lines.size(), spec.dir, submit.string());
  return kExitOk;
}

std::string AbsolutePath(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(path, ec);
  return ec ? path : abs.lexically_normal().string();
}

std::string RunningBinary() {
  std::error_code ec;
  const std::filesystem::path self =
      std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec || self.empty() ? std::string("biimaps") : self.string();
}

}  // namespace biimaps::cli
