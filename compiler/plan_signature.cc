// SPDX-License-Identifier: Apache-2.0
#include "compiler/plan_signature.h"

#include <fmt/format.h>
#include <sodium.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "compiler/binary_format.h"
#include "compiler/file_io.h"
#include "compiler/key_file.h"

namespace biimaps {
namespace {

static_assert(kPublicKeyBytes == crypto_sign_PUBLICKEYBYTES);
static_assert(kKeySeedBytes == crypto_sign_SEEDBYTES);
static_assert(kSignatureBytes == crypto_sign_BYTES);
static_assert(kSignatureTrailerBytes ==
              kSignedTrailerPrefixBytes + kSignatureBytes);

constexpr std::string_view kSecretHeader = "biimaps-ed25519-secret-key 1";
constexpr std::string_view kPublicHeader = "biimaps-ed25519-public-key 1";

// libsodium must be initialised once before use; it is thread-safe and
// idempotent. A failure means the library cannot pick its implementations
// or open the random source, which nothing here can work around.
void EnsureSodium() {
  static const bool ok = sodium_init() >= 0;
  if (!ok) throw std::runtime_error("libsodium failed to initialise");
}

const unsigned char* Bytes(std::string_view s) {
  return reinterpret_cast<const unsigned char*>(s.data());
}

// A key file's 32 bytes, after its header line.
StatusOr<std::array<uint8_t, 32>> ParseKeyFile(std::string_view text,
                                               std::string_view header) {
  const std::vector<std::string_view> lines = KeyFileLines(text);
  if (lines.size() != 2) {
    return BadKeyFile(
        fmt::format("expected 2 lines, the file has {}", lines.size()));
  }
  if (lines[0] != header)
    return BadKeyFile(fmt::format("line 1: expected '{}'", header));
  std::array<uint8_t, 32> out{};
  if (!HexDecode(lines[1], out))
    return BadKeyFile("line 2: expected 64 hex digits");
  return out;
}

struct Trailer {
  uint32_t offset = 0;
  std::string_view key_id;     // 8 bytes
  std::string_view signature;  // 64 bytes
};

bool MalformedTrailer(const std::string& file, uint64_t offset, std::string why,
                      DiagnosticSink& sink) {
  sink.Report(MakeDiagnostic<Code::kMalformedSignature>(
      file, SourceLoc{}, offset, std::move(why)));
  return false;
}

// Checks the trailer's framing (not the signature). REQUIRES: the bytes
// from `offset` on start with (a prefix of) the trailer magic.
std::optional<Trailer> ParseTrailer(std::string_view bytes, uint32_t offset,
                                    const std::string& file,
                                    DiagnosticSink& sink) {
  std::string_view t = bytes.substr(offset);
  if (t.size() < kSignatureTrailerBytes) {
    MalformedTrailer(file, offset,
                     fmt::format("truncated: the signature trailer has {} of "
                                 "its {} bytes",
                                 t.size(), kSignatureTrailerBytes),
                     sink);
    return std::nullopt;
  }
  if (t.size() > kSignatureTrailerBytes) {
    MalformedTrailer(file, offset + kSignatureTrailerBytes,
                     fmt::format("{} bytes after the signature",
                                 t.size() - kSignatureTrailerBytes),
                     sink);
    return std::nullopt;
  }
  auto byte = [&](size_t i) { return static_cast<uint8_t>(t[i]); };
  if (byte(4) != kSignatureVersion) {
    MalformedTrailer(file, offset + 4,
                     fmt::format("signature version {} (this biimaps reads {})",
                                 byte(4), kSignatureVersion),
                     sink);
    return std::nullopt;
  }
  if (byte(5) != kSignatureEd25519) {
    MalformedTrailer(
        file, offset + 5,
        fmt::format("unknown signature algorithm {} (1 is Ed25519)", byte(5)),
        sink);
    return std::nullopt;
  }
  if (byte(6) != 0 || byte(7) != 0) {
    MalformedTrailer(file, offset + 6, "reserved bytes are not zero", sink);
    return std::nullopt;
  }
  return Trailer{offset, t.substr(8, 8), t.substr(kSignedTrailerPrefixBytes)};
}

std::string KeyIdOf(std::string_view id) {
  return HexEncode({reinterpret_cast<const uint8_t*>(id.data()), id.size()});
}

// True when one of `trusted` verifies the trailer's signature over every
// byte before it; otherwise reports BIM606 or BIM607.
bool Verify(std::string_view bytes, const Trailer& trailer,
            std::span<const PublicKey> trusted, const std::string& file,
            DiagnosticSink& sink) {
  EnsureSodium();
  bool known = false;
  for (const PublicKey& key : trusted) {
    if (std::memcmp(key.data(), trailer.key_id.data(), 8) != 0) continue;
    known = true;
    if (crypto_sign_verify_detached(Bytes(trailer.signature), Bytes(bytes),
                                    trailer.offset + kSignedTrailerPrefixBytes,
                                    key.data()) == 0) {
      return true;
    }
  }
  if (!known) {
    sink.Report(MakeDiagnostic<Code::kUntrustedSigner>(
        file, SourceLoc{}, KeyIdOf(trailer.key_id), trailer.offset,
        trusted.size()));
  } else {
    sink.Report(MakeDiagnostic<Code::kBadSignature>(
        file, SourceLoc{}, trailer.offset + kSignedTrailerPrefixBytes,
        KeyIdOf(trailer.key_id)));
  }
  return false;
}

// An unsigned file where a signature is required: the header and section
// table are checked (so a file that is no plan at all gets its BIM601-603),
// the section bodies are not decoded, and BIM605 is reported.
void RefuseUnsigned(std::string_view bytes, const std::string& file,
                    std::span<const PublicKey> trusted, DiagnosticSink& sink) {
  if (!ReadBinaryInfo(bytes, file, sink)) return;
  sink.Report(MakeDiagnostic<Code::kPlanUnsigned>(
      file, SourceLoc{}, bytes.size(), trusted.size()));
}

}  // namespace

SecretKey::SecretKey(const std::array<uint8_t, kKeySeedBytes>& seed)
    : seed_(seed) {
  EnsureSodium();
  std::array<uint8_t, crypto_sign_SECRETKEYBYTES> expanded{};
  crypto_sign_seed_keypair(public_.data(), expanded.data(), seed_.data());
  sodium_memzero(expanded.data(), expanded.size());
}

SecretKey::SecretKey(const SecretKey& other) = default;
SecretKey& SecretKey::operator=(const SecretKey& other) = default;
SecretKey::~SecretKey() { sodium_memzero(seed_.data(), seed_.size()); }

SecretKey GenerateSecretKey() {
  EnsureSodium();
  std::array<uint8_t, kKeySeedBytes> seed{};
  randombytes_buf(seed.data(), seed.size());
  SecretKey key(seed);
  sodium_memzero(seed.data(), seed.size());
  return key;
}

std::string KeyId(const PublicKey& key) {
  return HexEncode(std::span<const uint8_t>(key.data(), 8));
}

std::string FormatSecretKeyFile(const SecretKey& key) {
  return FormatKeyFile(kSecretHeader, key.seed());
}

std::string FormatPublicKeyFile(const PublicKey& key) {
  return FormatKeyFile(kPublicHeader, key);
}

StatusOr<SecretKey> ParseSecretKeyFile(std::string_view text) {
  auto seed = ParseKeyFile(text, kSecretHeader);
  if (!seed.ok()) return seed.status();
  SecretKey key(*seed);
  sodium_memzero(seed->data(), seed->size());
  return key;
}

StatusOr<PublicKey> ParsePublicKeyFile(std::string_view text) {
  return ParseKeyFile(text, kPublicHeader);
}

namespace {

// `parsed`, or its failure with the file named.
template <typename Key>
StatusOr<Key> Named(StatusOr<Key> parsed, const std::string& path,
                    std::string_view kind) {
  if (parsed.ok()) return parsed;
  return BadKeyFile(fmt::format("'{}' is not a {} key file: {}", path, kind,
                                parsed.status().message()));
}

}  // namespace

StatusOr<SecretKey> LoadSecretKeyFile(const std::string& path) {
  StatusOr<std::string> text = ReadKeyFileText(path, "secret");
  if (!text.ok()) return text.status();
  StatusOr<SecretKey> key = Named(ParseSecretKeyFile(*text), path, "secret");
  sodium_memzero(text->data(), text->size());
  return key;
}

StatusOr<PublicKey> LoadPublicKeyFile(const std::string& path) {
  StatusOr<std::string> text = ReadKeyFileText(path, "public");
  if (!text.ok()) return text.status();
  return Named(ParsePublicKeyFile(*text), path, "public");
}

std::string SignBinaryPlan(std::string_view plan, const SecretKey& key) {
  EnsureSodium();
  std::string out(plan);
  out.append(reinterpret_cast<const char*>(kSignatureMagic.data()),
             kSignatureMagic.size());
  out += static_cast<char>(kSignatureVersion);
  out += static_cast<char>(kSignatureEd25519);
  out.append(2, '\0');
  out.append(reinterpret_cast<const char*>(key.public_key().data()), 8);
  std::array<uint8_t, crypto_sign_SECRETKEYBYTES> expanded{};
  PublicKey public_key{};
  crypto_sign_seed_keypair(public_key.data(), expanded.data(),
                           key.seed().data());
  std::array<uint8_t, kSignatureBytes> signature{};
  crypto_sign_detached(signature.data(), nullptr, Bytes(out), out.size(),
                       expanded.data());
  sodium_memzero(expanded.data(), expanded.size());
  out.append(reinterpret_cast<const char*>(signature.data()), signature.size());
  return out;
}

std::string_view UnsignedPart(std::string_view bytes) {
  if (!LooksLikeBinaryPlan(bytes) || bytes.size() < bpl::kLengthOffset + 4)
    return bytes;
  const uint64_t length = bpl::LittleEndian(bytes, bpl::kLengthOffset, 4);
  if (length >= bytes.size()) return bytes;
  std::string_view rest = bytes.substr(length);
  size_t n = std::min(rest.size(), kSignatureMagic.size());
  if (std::memcmp(rest.data(), kSignatureMagic.data(), n) != 0) return bytes;
  return bytes.substr(0, length);
}

std::optional<Plan> ReadTrustedBinaryPlan(
    std::string_view bytes, const std::string& file,
    std::span<const PublicKey> trusted, DiagnosticSink& sink, BinaryInfo* info,
    std::optional<SignatureInfo>* signature) {
  std::string_view plan = UnsignedPart(bytes);
  if (plan.size() == bytes.size()) {
    if (!trusted.empty()) {
      RefuseUnsigned(bytes, file, trusted, sink);
      return std::nullopt;
    }
    if (signature) signature->reset();
    return ReadBinaryPlan(bytes, file, sink, info);
  }
  auto offset = static_cast<uint32_t>(plan.size());
  std::optional<Trailer> trailer = ParseTrailer(bytes, offset, file, sink);
  if (!trailer) return std::nullopt;
  if (!trusted.empty() && !Verify(bytes, *trailer, trusted, file, sink))
    return std::nullopt;
  std::optional<Plan> read = ReadBinaryPlan(plan, file, sink, info);
  if (read && signature) {
    *signature =
        SignatureInfo{offset, KeyIdOf(trailer->key_id), !trusted.empty()};
  }
  return read;
}

BinaryPlanFile LoadBinaryPlanFile(const std::string& path,
                                  std::span<const PublicKey> trusted,
                                  DiagnosticSink& sink) {
  std::string bytes;
  bool too_large = false;
  // A signed plan is a plan of at most the limit plus its trailer.
  Status read = ReadFileBytes(
      path, kMaxBinaryPlanBytes + kSignatureTrailerBytes, bytes, too_large);
  if (!read.ok()) {
    BinaryPlanFile unread;
    unread.status = std::move(read);
    return unread;
  }
  if (too_large) {
    sink.Report(MakeDiagnostic<Code::kBinaryMalformed>(
        path, SourceLoc{}, kMaxBinaryPlanBytes,
        fmt::format("the file is over the limit of {} bytes",
                    kMaxBinaryPlanBytes)));
    return {};
  }
  return CheckBinaryPlanFile(std::move(bytes), path, trusted, sink);
}

BinaryPlanFile CheckBinaryPlanFile(std::string bytes, const std::string& path,
                                   std::span<const PublicKey> trusted,
                                   DiagnosticSink& sink) {
  BinaryPlanFile file;
  file.bytes = std::move(bytes);
  // The header alone first, for `inspect`. Its diagnostics are dropped:
  // the plan's reader reports the first problem itself, and with trusted
  // keys that is the signature's, checked before anything else.
  DiagnosticList header_list;
  file.info = ReadBinaryInfo(UnsignedPart(file.bytes), path, header_list);
  file.plan = ReadTrustedBinaryPlan(file.bytes, path, trusted, sink, nullptr,
                                    &file.signature);
  return file;
}

}  // namespace biimaps
