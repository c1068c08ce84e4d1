// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the binary plan decoder. A plan that decodes must
// re-encode to the same bytes (the reader only accepts canonical input).
//
// A custom mutator repairs what a random change almost always breaks
// first: the length field, the CRC-32 (BIM604) and, when the rest
// decodes, the fingerprint (BIM604 as well), so that mutants reach the
// section decoders instead of stopping at the checksum.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "compiler/binary_format.h"
#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/diagnostic.h"

// The replay driver (replay_main.cc) only runs inputs: no mutator.
#ifndef BIIMAPS_FUZZ_REPLAY
extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

namespace {

void PutLittleEndian(uint8_t* at, uint64_t value, size_t bytes) {
  for (size_t i = 0; i < bytes; ++i)
    at[i] = static_cast<uint8_t>(value >> (8 * i));
}

void RepairChecksum(uint8_t* data, size_t size) {
  const std::string_view body(reinterpret_cast<const char*>(data), size - 4);
  PutLittleEndian(data + size - 4, biimaps::bpl::Crc32(body), 4);
}

// The fingerprint the decoder computed, when that is all it refused:
// "... the plan hashes to 0x0123456789abcdef (fingerprint at byte 12)".
bool HashedFingerprint(const uint8_t* data, size_t size, uint64_t& out) {
  biimaps::DiagnosticList list;
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)biimaps::ReadBinaryPlan(bytes, "fuzz.bpl", list);
  for (const biimaps::Diagnostic& d : list.items()) {
    if (d.code != biimaps::Code::kFingerprintMismatch) continue;
    const size_t at = d.message.find("hashes to 0x");
    if (at == std::string::npos) return false;
    out = std::strtoull(d.message.c_str() + at + 12, nullptr, 16);
    return true;
  }
  return false;
}

}  // namespace

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size,
                                          size_t max_size, unsigned int seed) {
  size = LLVMFuzzerMutate(data, size, max_size);
  constexpr size_t kMin =
      biimaps::bpl::kFixedHeaderSize + biimaps::bpl::kChecksumSize;
  // One mutant in eight keeps its damage, so the header checks stay
  // fuzzed too. BIIMAPS_FUZZ_NO_REPAIR=1 turns repairs off, to compare.
  static const bool repair = std::getenv("BIIMAPS_FUZZ_NO_REPAIR") == nullptr;
  if (!repair || size < kMin || seed % 8 == 0) return size;
  PutLittleEndian(data + biimaps::bpl::kLengthOffset, size, 4);
  RepairChecksum(data, size);
  uint64_t fingerprint = 0;
  if (seed % 8 != 1 && HashedFingerprint(data, size, fingerprint)) {
    PutLittleEndian(data + biimaps::bpl::kFingerprintOffset, fingerprint, 8);
    RepairChecksum(data, size);
  }
  return size;
}
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  biimaps::DiagnosticList list;
  auto plan = biimaps::ReadBinaryPlan(bytes, "fuzz.bpl", list);
  if (plan && list.HasErrors()) std::abort();    // a plan comes with no error
  if (!plan && !list.HasErrors()) std::abort();  // a refusal always says why
  if (plan) {
    biimaps::BinaryInfo info;
    biimaps::DiagnosticList again;
    biimaps::ReadBinaryPlan(bytes, "fuzz.bpl", again, &info);
    biimaps::BinaryWriteOptions options;
    options.strip_names = !info.has_names;
    // In the file's own version: version-1 files still read, and are
    // checked against the version-1 encoding.
    const biimaps::BinaryWriteResult rewritten =
        biimaps::internal::WriteBinaryPlanVersion(*plan, options, info.version);
    if (!rewritten.ok() || rewritten->bytes != bytes) std::abort();
  }
  return 0;
}
