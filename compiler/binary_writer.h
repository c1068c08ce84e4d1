// SPDX-License-Identifier: Apache-2.0
// Writing binary plans (.bpl): the format of compiler/binary_format.h,
// documented in docs/binary-format.md. Deterministic: the same plan (the
// same IR, whatever XML spelling it came from) gives the same bytes.
#ifndef BIIMAPS_COMPILER_BINARY_WRITER_H_
#define BIIMAPS_COMPILER_BINARY_WRITER_H_

#include <cstdint>
#include <string>

#include "compiler/plan.h"
#include "compiler/status.h"

namespace biimaps {

struct BinaryWriteOptions {
  // Leave out goal, definition, vehicle and plan names (the names
  // section). Strings a vehicle needs (variables, modules, message types,
  // capabilities, action types and params) are always kept.
  bool strip_names = false;
};

struct EncodedPlan {
  std::string bytes;         // the whole file
  uint64_t fingerprint = 0;  // compiler/fingerprint.h
};
// The encoded plan, or kEncodeError saying why the plan cannot be encoded.
using BinaryWriteResult = StatusOr<EncodedPlan>;

// Encodes `plan`. REQUIRES nothing beyond plan.h's invariants: a plan
// with unresolved references (kNone goals, variables, definitions), or
// values the format cannot hold (priority outside 1..10, an id outside
// id-bits, an enable string not of 1..16 '0'/'1'), gives kEncodeError.
// A plan the front end and linter accepted always encodes.
[[nodiscard]] BinaryWriteResult WriteBinaryPlan(
    const Plan& plan, const BinaryWriteOptions& options = {});

namespace internal {
// `plan` in format `version` (bpl::kOldestVersion .. bpl::kVersion). Only
// for the reader's canonical-form check of a file of an older version:
// every writer of plans writes bpl::kVersion (WriteBinaryPlan).
[[nodiscard]] BinaryWriteResult WriteBinaryPlanVersion(
    const Plan& plan, const BinaryWriteOptions& options, uint16_t version);
}  // namespace internal

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_BINARY_WRITER_H_
