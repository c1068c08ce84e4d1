// SPDX-License-Identifier: Apache-2.0
// Parts of a sharded sweep and their merge (docs/experiment.md, "Spreading
// a large study"). A part is the CSV of one shard (`--shard I/N`) after one
// line that says what it is:
//
//   # biimaps sweep part I/N rows FIRST-LAST of ROWS grid HHHHHHHHHHHHHHHH
//
// rows [FIRST, LAST) of the sweep's ROWS, and the fingerprint of the sweep
// (plan, grid, seed and world; the caller decides what goes in). Shard 0's
// part carries the CSV header after that line, the others only rows. The
// merge drops the part lines and concatenates the parts in shard order, so
// the merged CSV is byte for byte the CSV of the sweep run in one process;
// it refuses, naming the shard and file, any set of parts that is not
// every shard of one sweep exactly once and complete.
#ifndef BIIMAPS_EXECUTOR_SIM_SWEEP_PARTS_H_
#define BIIMAPS_EXECUTOR_SIM_SWEEP_PARTS_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "executor/sim/sweep.h"

namespace biimaps::executor::sim {

// 64-bit FNV-1a of `bytes`: the grid fingerprint of a part is this over a
// canonical description of the sweep. Stable across platforms and runs.
uint64_t Fingerprint(std::string_view bytes);

// What a part line says.
struct PartHeader {
  Shard shard;
  size_t first = 0;  // rows [first, last) of `rows`
  size_t last = 0;
  size_t rows = 0;
  uint64_t grid = 0;
};

// The part line, with its '\n'.
std::string PartLine(const PartHeader& header);
// Parses a part line (without its '\n'); nullopt when it is not one.
std::optional<PartHeader> ParsePartLine(std::string_view line);

// A part as read: its file name (for messages) and bytes.
struct SweepPart {
  std::string name;
  std::string bytes;
};

// The merged CSV of `parts` (in any order), or kBadFormat when
// they are not every shard of one sweep exactly once, complete: a file
// that is not a part, parts of different sweeps (grid, shard count or
// row count), a shard given twice or missing, or a part whose rows are
// not the rows its line announces (truncated, extended, a header where
// none belongs or none where one does). The message names the file and
// the shard.
StatusOr<std::string> MergeSweepParts(const std::vector<SweepPart>& parts);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_SWEEP_PARTS_H_
