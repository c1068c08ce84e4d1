// SPDX-License-Identifier: Apache-2.0
// `--emit-slurm DIR`: the batch scripts that run a sharded command as a
// Slurm job array and merge its parts after it (docs/experiment.md, "On a
// Slurm cluster"). The set, all paths absolute so that it runs from any
// directory:
//
//   DIR/task.sbatch  array task I: `biimaps COMMAND... --shard I/N -o
//                    DIR/parts/part-I.csv` (written atomically); skips when
//                    that part exists and starts with its expected line
//   DIR/merge.sbatch `biimaps SUBCOMMAND --merge DIR/parts/part-*.csv -o
//                    RESULTS`, then the chart with `--from RESULTS --plot`
//                    (or `--merge ... MERGE_OPTIONS`)
//   DIR/submit.sh    submits the array over the shards whose part is absent
//                    or not this sweep's, and the merge with
//                    --dependency=afterok on it; arguments go to sbatch
//   DIR/parts.txt    the expected first line of each part, one per shard
//
// The bytes depend only on the spec (no dates, no user names), so the
// same command in the same directory writes the same files.
#ifndef BIIMAPS_CLI_SLURM_ARRAY_H_
#define BIIMAPS_CLI_SLURM_ARRAY_H_

#include <string>
#include <utility>
#include <vector>

#include "cli/command.h"

namespace biimaps::cli {

struct SlurmArraySpec {
  std::string dir;         // absolute
  std::string biimaps;     // absolute path of the binary; $BIIMAPS overrides
  std::string subcommand;  // "sweep"
  std::vector<std::string> command;     // after the subcommand, without --shard
  std::vector<std::string> part_lines;  // per shard, without '\n'
  std::string results;                  // absolute path of the merged CSV
  std::string chart;                    // absolute path of the SVG
  // After `--merge PART...`; empty: -o RESULTS, and the chart drawn by a
  // second command, `SUBCOMMAND --from RESULTS --plot CHART`.
  std::vector<std::string> merge_options;
  unsigned jobs = 0;  // threads per task; 0: $SLURM_CPUS_PER_TASK or 1
};

// `text` quoted for bash: as is when it is only safe characters, else in
// single quotes.
std::string ShellQuote(const std::string& text);

// The files of the set, by name relative to spec.dir, in a fixed order.
std::vector<std::pair<std::string, std::string>> SlurmArrayFiles(
    const SlurmArraySpec& spec);

// Creates DIR, DIR/parts and DIR/logs and writes the files atomically
// (submit.sh executable); a line on io.out says how to submit. kExitUsage,
// after saying why on io.err, when a directory or file cannot be written.
int WriteSlurmArray(const SlurmArraySpec& spec, const Io& io);

// `path` made absolute against the working directory (as given when that
// fails).
std::string AbsolutePath(const std::string& path);

// The absolute path of the running binary (for the scripts), or "biimaps"
// when it cannot be found.
std::string RunningBinary();

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_SLURM_ARRAY_H_
