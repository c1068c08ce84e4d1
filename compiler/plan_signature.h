// SPDX-License-Identifier: Apache-2.0
// Signed binary plans: Ed25519 (libsodium's crypto_sign) over the whole
// .bpl, in an 80-byte trailer after the plan's checksum, and a loader that
// takes a set of trusted public keys. Formats (key files and trailer),
// byte by byte: docs/binary-format.md, "Signed plans"; what it defends
// against: docs/security.md.
//
//   signed file = the unsigned plan, exactly as WriteBinaryPlan wrote it
//                 (header length and CRC-32 cover only that part)
//               | "\x89SIG" | version 1 | algorithm 1 (Ed25519) | 0 0 |
//                 key id (8) | signature (64) over every byte before it
//
// Reading, with trusted keys (ReadTrustedBinaryPlan): the signature is
// checked before the plan body is decoded, so no byte an untrusted party
// wrote reaches the section decoders. Problems are reported as
//   BIM605  not signed, but a key is required
//   BIM606  signed by a key that is not trusted
//   BIM607  the signature does not verify (plan or signature changed)
//   BIM608  the trailer is truncated or malformed
// and as BIM601-604 (compiler/binary_reader.h) for the plan itself. With
// no trusted keys, unsigned and signed plans both read (the signature is
// not checked: there is nothing to check it against).
#ifndef BIIMAPS_COMPILER_PLAN_SIGNATURE_H_
#define BIIMAPS_COMPILER_PLAN_SIGNATURE_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "compiler/binary_reader.h"
#include "compiler/diagnostic.h"
#include "compiler/key_file.h"
#include "compiler/plan.h"
#include "compiler/status.h"

namespace biimaps {

inline constexpr size_t kPublicKeyBytes = 32;
inline constexpr size_t kKeySeedBytes = 32;
inline constexpr size_t kSignatureBytes = 64;
// The trailer: magic 4, version 1, algorithm 1, reserved 2, key id 8,
// signature 64.
inline constexpr size_t kSignatureTrailerBytes = 80;
inline constexpr size_t kSignedTrailerPrefixBytes = 16;  // what is signed
inline constexpr std::array<uint8_t, 4> kSignatureMagic = {0x89, 'S', 'I', 'G'};
inline constexpr uint8_t kSignatureVersion = 1;
inline constexpr uint8_t kSignatureEd25519 = 1;

using PublicKey = std::array<uint8_t, kPublicKeyBytes>;

// An Ed25519 key pair, kept as libsodium's 32-byte seed (the secret; the
// key pair is derived from it) and the public key. The destructor wipes
// the seed (sodium_memzero).
class SecretKey {
 public:
  // The key pair of `seed` (deterministic: tests and examples use fixed
  // seeds; GenerateSecretKey draws one from the system's random source).
  explicit SecretKey(const std::array<uint8_t, kKeySeedBytes>& seed);
  SecretKey(const SecretKey& other);
  SecretKey& operator=(const SecretKey& other);
  ~SecretKey();

  [[nodiscard]] const PublicKey& public_key() const { return public_; }
  [[nodiscard]] const std::array<uint8_t, kKeySeedBytes>& seed() const {
    return seed_;
  }

 private:
  std::array<uint8_t, kKeySeedBytes> seed_{};
  PublicKey public_{};
};

// A new key pair from libsodium's randombytes (the kernel's CSPRNG).
SecretKey GenerateSecretKey();

// The key id: the first 8 bytes of the public key, as 16 hex digits
// ("3d4017c3e843895a"). Names a key in messages and in the trailer; it
// does not authenticate anything (the whole key does).
std::string KeyId(const PublicKey& key);

// Key files: two text lines, "biimaps-ed25519-secret-key 1" or
// "biimaps-ed25519-public-key 1", then the seed or the public key as 64
// lower-case hex digits; each line ends with "\n".
std::string FormatSecretKeyFile(const SecretKey& key);
std::string FormatPublicKeyFile(const PublicKey& key);
// kBadFormat, saying where ("line 2: expected 64 hex digits"), when
// `text` is not such a file.
StatusOr<SecretKey> ParseSecretKeyFile(std::string_view text);
StatusOr<PublicKey> ParsePublicKeyFile(std::string_view text);

// Reads and parses the key file at `path` (at most kMaxKeyFileBytes,
// compiler/key_file.h):
// kIoError when it cannot be read, else kBadFormat naming the file and
// the problem ("'k.pub' is not a public key file: line 1: expected ...").
// A secret key's text is never echoed, only where it failed to parse.
StatusOr<SecretKey> LoadSecretKeyFile(const std::string& path);
StatusOr<PublicKey> LoadPublicKeyFile(const std::string& path);

// `plan` followed by its signature trailer. REQUIRES: `plan` is an
// unsigned binary plan (WriteBinaryPlan's bytes).
std::string SignBinaryPlan(std::string_view plan, const SecretKey& key);

// What a file's trailer says, without checking it.
struct SignatureInfo {
  uint32_t offset = 0;    // of the trailer: the plan's length field
  std::string key_id;     // KeyId of the signer
  bool verified = false;  // checked against a trusted key
};

// The unsigned plan inside `bytes`: all of it when there is no trailer,
// else the first `length` bytes (the header's length field). A trailer is
// recognised by its magic (or a prefix of it) right after those bytes;
// other trailing bytes stay part of the plan, for the reader's BIM603.
std::string_view UnsignedPart(std::string_view bytes);

// Reads a binary plan, signed or not. `trusted` empty: the plan part is
// read with ReadBinaryPlan and a trailer, when present, must be well
// formed (BIM608) but is not verified. `trusted` not empty: the file must
// carry a signature that one of the keys verifies (BIM605-608), checked
// before the plan is decoded. nullopt after reporting one diagnostic.
// `info` and `signature` (when not null) are filled on success.
std::optional<Plan> ReadTrustedBinaryPlan(
    std::string_view bytes, const std::string& file,
    std::span<const PublicKey> trusted, DiagnosticSink& sink,
    BinaryInfo* info = nullptr,
    std::optional<SignatureInfo>* signature = nullptr);

// A binary plan file, read and checked.
struct BinaryPlanFile {
  Status status;      // not ok: the file could not be read; nothing else set
  std::string bytes;  // the whole file as read
  // The header and sections, when they check out, even when the body or
  // the signature does not (so `inspect` can show them).
  std::optional<BinaryInfo> info;
  std::optional<Plan> plan;                // the plan, when it checks out
  std::optional<SignatureInfo> signature;  // with `plan`, when signed
};

// The one loader of .bpl files (`decompile`, `inspect`, and `sim`,
// `sweep`, `study`, `estimate` on a binary): reads `path`, refusing a file
// over kMaxBinaryPlanBytes plus a trailer unread (BIM603), and checks it
// with ReadTrustedBinaryPlan against `trusted` (empty: no signature is
// required). What does not check out is reported to `sink`: one
// diagnostic, BIM601-608.
[[nodiscard]] BinaryPlanFile LoadBinaryPlanFile(
    const std::string& path, std::span<const PublicKey> trusted,
    DiagnosticSink& sink);

// LoadBinaryPlanFile on bytes already read from `path` (a tool that read a
// file to tell XML from binary by its magic). REQUIRES: `bytes` is at most
// kMaxBinaryPlanBytes + kSignatureTrailerBytes long.
[[nodiscard]] BinaryPlanFile CheckBinaryPlanFile(
    std::string bytes, const std::string& path,
    std::span<const PublicKey> trusted, DiagnosticSink& sink);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_PLAN_SIGNATURE_H_
