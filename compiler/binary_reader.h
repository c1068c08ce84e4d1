// SPDX-License-Identifier: Apache-2.0
// Reading binary plans (.bpl, compiler/binary_format.h,
// docs/binary-format.md). The input is hostile: it may come over an
// acoustic link or from anywhere. Every offset, count and reference is
// checked before use, nothing is read past the buffer, and no allocation
// is sized by a count the file claims (every count is first bounded by the
// bits that remain). Problems are reported to the sink as
//   BIM601  not a binary plan (bad magic) or unsupported version
//   BIM602  checksum mismatch
//   BIM603  truncated or malformed (offset, count or reference out of range)
//   BIM604  the fingerprint does not match the plan the file holds
// each with the byte offset in the message ("... at byte 41"); the
// diagnostic's location is empty (line 0) since a binary has no lines.
//
// A plan that reads back is in canonical form: writing it again
// (compiler/binary_writer.h) gives the same bytes, which the reader checks.
#ifndef BIIMAPS_COMPILER_BINARY_READER_H_
#define BIIMAPS_COMPILER_BINARY_READER_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"

namespace biimaps {

// Binaries larger than this are refused unread (BIM603). A 2,000,000-goal
// plan compiles to well under this.
inline constexpr uint64_t kMaxBinaryPlanBytes = 256ull << 20;

struct BinarySection {
  uint8_t tag = 0;      // bpl::Tag
  uint32_t offset = 0;  // of the body, from the start of the file
  uint32_t size = 0;    // body bytes
};

// The header and section table of a binary plan.
struct BinaryInfo {
  uint16_t version = 0;
  uint16_t flags = 0;
  bool has_names = false;  // false: compiled with --strip-names
  uint64_t fingerprint = 0;
  uint32_t length = 0;  // whole file, checksum included
  uint32_t checksum = 0;
  uint32_t header_size = 0;  // fixed header + section table
  std::vector<BinarySection> sections;
};

// True when `bytes` starts with the .bpl magic (how a tool that takes
// either XML or binary plans tells them apart).
bool LooksLikeBinaryPlan(std::string_view bytes);

// Checks magic, version, length, checksum and the section table (but not
// the section bodies). nullopt after reporting to `sink`.
std::optional<BinaryInfo> ReadBinaryInfo(std::string_view bytes,
                                         const std::string& file,
                                         DiagnosticSink& sink);

// Reads a whole binary plan into the IR. On success the Plan satisfies the
// invariants of compiler/plan.h as the front end's does (pre-order goals,
// children after parents, ids allocated, IndexPlan done), with
// Plan::file = file and no source locations. Stripped names come back as
// generated ones: "goal-<id>" for static goals, "target-<offset>" for
// template goals, "def-<i>", "vehicle-<id>", and "plan-<fingerprint hex>".
// nullopt after reporting one diagnostic (the first problem) to `sink`.
// `info`, when not null, receives the header on success.
std::optional<Plan> ReadBinaryPlan(std::string_view bytes,
                                   const std::string& file,
                                   DiagnosticSink& sink,
                                   BinaryInfo* info = nullptr);

// Files are loaded with LoadBinaryPlanFile (compiler/plan_signature.h),
// which reads signed and unsigned plans.

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_BINARY_READER_H_
