// SPDX-License-Identifier: Apache-2.0
// Parts of a sharded study and their merge (docs/experiment.md, "A study
// in shards"). Shard I of N of a study of P plans sweeps plans I·P/N to
// (I+1)·P/N (each with its own sweep seed, as in the whole study) and
// writes them as a part: a line
//
//   # biimaps study part I/N plans FIRST-LAST of P rows R trials T grid H
//
// then, per plan, `plan LABEL` ('%', CR and LF in the label as %25, %0D,
// %0A) and its R sweep rows with every number in the shortest form that
// reads back to the same double. The merge reads the rows back exactly, so
// the study summarised from the merged parts is the one-process study,
// byte for byte in every output; it refuses, naming the shard and file,
// any set of parts that is not every shard of one study once, complete.
#ifndef BIIMAPS_EXECUTOR_SIM_STUDY_PARTS_H_
#define BIIMAPS_EXECUTOR_SIM_STUDY_PARTS_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "executor/sim/study.h"
#include "executor/sim/sweep_parts.h"

namespace biimaps::executor::sim {

struct StudyPartHeader {
  Shard shard;
  size_t first = 0;  // plans [first, last) of `plans`
  size_t last = 0;
  size_t plans = 0;
  size_t rows = 0;      // per plan
  uint32_t trials = 0;  // per cell and plan
  uint64_t grid = 0;
};

std::string StudyPartLine(const StudyPartHeader& header);  // with '\n'
std::optional<StudyPartHeader> ParseStudyPartLine(std::string_view line);

// The part: its line, then the plans of `result` (labels and rows; the
// cells are not written).
std::string StudyPartText(const StudyPartHeader& header,
                          const StudyResult& result);

// The labels and rows of every plan of the parts (in any order), in plan
// order, with *trials set from them; the cells are left empty. kBadFormat
// naming the file and the shard when the parts are not every
// shard of one study exactly once, complete (MergeSweepParts' checks).
StatusOr<StudyResult> MergeStudyParts(const std::vector<SweepPart>& parts,
                                      uint32_t* trials);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_STUDY_PARTS_H_
