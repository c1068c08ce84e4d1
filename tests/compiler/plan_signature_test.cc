// SPDX-License-Identifier: Apache-2.0
// Signed binary plans (compiler/plan_signature.h): signing and verifying,
// key files, and a loader that refuses every unsigned, wrongly signed,
// truncated or changed file when it is given trusted keys.
#include "compiler/plan_signature.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "compiler/binary_writer.h"
#include "tests/compiler/binary_test_util.h"
#include "tests/test_files.h"

namespace biimaps {
namespace {

using ::testing::HasSubstr;
using testing::ReadFile;

std::array<uint8_t, kKeySeedBytes> Seed(uint8_t first) {
  std::array<uint8_t, kKeySeedBytes> seed{};
  for (size_t i = 0; i < seed.size(); ++i)
    seed[i] = static_cast<uint8_t>(first + i);
  return seed;
}

std::string Compiled(const std::string& path) {
  std::optional<Plan> plan = testing::LoadCleanPlan(path);
  EXPECT_TRUE(plan) << path;
  if (!plan) return "";
  BinaryWriteResult written = WriteBinaryPlan(*plan);
  EXPECT_TRUE(written.ok());
  return written->bytes;
}

// The code of the one diagnostic a refused read reports.
std::optional<Code> Refusal(std::string_view bytes,
                            const std::vector<PublicKey>& trusted) {
  DiagnosticList list;
  std::optional<Plan> plan =
      ReadTrustedBinaryPlan(bytes, "p.bpl", trusted, list);
  if (plan) return std::nullopt;
  EXPECT_EQ(list.items().size(), 1u);
  return list.items().empty() ? Code{} : list.items()[0].code;
}

const SecretKey& Fleet() {
  static const SecretKey key(Seed(0));
  return key;
}
const SecretKey& Other() {
  static const SecretKey key(Seed(32));
  return key;
}

TEST(PlanSignature, TheTestKeysAreTheFilesInTestData) {
  EXPECT_EQ(FormatSecretKeyFile(Fleet()),
            ReadFile("tests/data/signed/fleet.key"));
  EXPECT_EQ(FormatPublicKeyFile(Fleet().public_key()),
            ReadFile("tests/data/signed/fleet.pub"));
  EXPECT_EQ(FormatPublicKeyFile(Other().public_key()),
            ReadFile("tests/data/signed/other.pub"));
  EXPECT_EQ(KeyId(Fleet().public_key()), "03a107bff3ce10be");
}

TEST(PlanSignature, SignedPlansReadWithAndWithoutKeys) {
  for (const char* path :
       {"plans/loch-earn.xml", "plans/mcm-4auv.xml",
        "plans/minefield-crossing.xml", "tests/data/binary/small.xml"}) {
    SCOPED_TRACE(path);
    std::string plain = Compiled(path);
    std::string signed_bytes = SignBinaryPlan(plain, Fleet());
    ASSERT_EQ(signed_bytes.size(), plain.size() + kSignatureTrailerBytes);
    EXPECT_EQ(signed_bytes.substr(0, plain.size()), plain);
    EXPECT_EQ(UnsignedPart(signed_bytes), plain);
    EXPECT_EQ(UnsignedPart(plain), plain);
    // Deterministic: Ed25519 signs without randomness.
    EXPECT_EQ(SignBinaryPlan(plain, Fleet()), signed_bytes);

    DiagnosticList list;
    std::optional<SignatureInfo> signature;
    std::vector<PublicKey> trusted = {Other().public_key(),
                                      Fleet().public_key()};
    std::optional<Plan> plan = ReadTrustedBinaryPlan(
        signed_bytes, "p.bpl", trusted, list, nullptr, &signature);
    ASSERT_TRUE(plan) << (list.items().empty() ? "" : list.items()[0].message);
    ASSERT_TRUE(signature);
    EXPECT_TRUE(signature->verified);
    EXPECT_EQ(signature->offset, plain.size());
    EXPECT_EQ(signature->key_id, KeyId(Fleet().public_key()));
    EXPECT_EQ(WriteBinaryPlan(*plan)->bytes, plain);

    // No key required: signed and unsigned both read, nothing verified.
    signature.reset();
    EXPECT_TRUE(ReadTrustedBinaryPlan(signed_bytes, "p.bpl", {}, list, nullptr,
                                      &signature));
    ASSERT_TRUE(signature);
    EXPECT_FALSE(signature->verified);
    EXPECT_TRUE(
        ReadTrustedBinaryPlan(plain, "p.bpl", {}, list, nullptr, &signature));
    EXPECT_FALSE(signature);
    EXPECT_TRUE(list.items().empty());
  }
}

TEST(PlanSignature, EachRefusalHasItsCode) {
  std::string plain = Compiled("tests/data/binary/small.xml");
  std::string good = SignBinaryPlan(plain, Fleet());
  std::vector<PublicKey> fleet = {Fleet().public_key()};
  EXPECT_EQ(Refusal(plain, fleet), Code::kPlanUnsigned);
  EXPECT_EQ(Refusal(SignBinaryPlan(plain, Other()), fleet),
            Code::kUntrustedSigner);
  std::string changed = good;
  changed[60] ^= 0x10;
  EXPECT_EQ(Refusal(changed, fleet), Code::kBadSignature);
  EXPECT_EQ(Refusal(good.substr(0, good.size() - 1), fleet),
            Code::kMalformedSignature);
  EXPECT_EQ(Refusal(good + '\0', fleet), Code::kMalformedSignature);
  // Without keys too: a trailer that is not one cannot be read.
  EXPECT_EQ(Refusal(good.substr(0, good.size() - 1), {}),
            Code::kMalformedSignature);
  // Bytes after the checksum that are no trailer stay the reader's BIM603.
  EXPECT_EQ(Refusal(plain + "junk", {}), Code::kBinaryMalformed);
  EXPECT_EQ(Refusal(plain + "junk", fleet), Code::kBinaryMalformed);
  // Not a plan at all: the reader's own codes, key or not.
  EXPECT_EQ(Refusal("<plan/>", fleet), Code::kNotABinaryPlan);
}

TEST(PlanSignature, EveryTruncationAndByteChangeIsRefusedWithAKey) {
  std::string plain = Compiled("tests/data/binary/small.xml");
  std::string good = SignBinaryPlan(plain, Fleet());
  std::vector<PublicKey> fleet = {Fleet().public_key()};
  std::set<Code> seen;
  for (size_t n = 0; n < good.size(); ++n) {
    std::optional<Code> code = Refusal(good.substr(0, n), fleet);
    ASSERT_TRUE(code) << "a prefix of " << n << " bytes was accepted";
    seen.insert(*code);
  }
  EXPECT_EQ(seen,
            (std::set<Code>{Code::kNotABinaryPlan, Code::kBinaryMalformed,
                            Code::kPlanUnsigned, Code::kMalformedSignature}));
  seen.clear();
  for (size_t i = 0; i < good.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string bad = good;
      bad[i] = static_cast<char>(bad[i] ^ (1 << bit));
      std::optional<Code> code = Refusal(bad, fleet);
      ASSERT_TRUE(code) << "byte " << i << " bit " << bit << " was accepted";
      seen.insert(*code);
      // Every byte of the plan is covered by the signature, which is
      // checked first.
      if (i >= 24 && i < plain.size()) EXPECT_EQ(*code, Code::kBadSignature);
    }
  }
  EXPECT_TRUE(seen.count(Code::kUntrustedSigner));  // the key id
  EXPECT_TRUE(seen.count(Code::kMalformedSignature));
}

TEST(PlanSignature, KeysSharingAnIdAreAllTried) {
  std::string good =
      SignBinaryPlan(Compiled("tests/data/binary/small.xml"), Fleet());
  PublicKey impostor = Fleet().public_key();
  impostor[31] ^= 1;  // same id, another key
  EXPECT_EQ(Refusal(good, {impostor}), Code::kBadSignature);
  EXPECT_EQ(Refusal(good, {impostor, Fleet().public_key()}), std::nullopt);
}

TEST(PlanSignature, KeyFilesRoundTripAndBadOnesSayWhy) {
  SecretKey fresh = GenerateSecretKey();
  StatusOr<SecretKey> back = ParseSecretKeyFile(FormatSecretKeyFile(fresh));
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->public_key(), fresh.public_key());
  EXPECT_NE(GenerateSecretKey().public_key(), fresh.public_key());
  StatusOr<PublicKey> pub =
      ParsePublicKeyFile(FormatPublicKeyFile(fresh.public_key()));
  ASSERT_TRUE(pub.ok()) << pub.status().message();
  EXPECT_EQ(*pub, fresh.public_key());

  std::string text = FormatPublicKeyFile(fresh.public_key());
  std::string crlf = text;
  crlf.insert(crlf.find('\n'), "\r");
  EXPECT_TRUE(ParsePublicKeyFile(crlf).ok());
  EXPECT_TRUE(ParsePublicKeyFile(text.substr(0, text.size() - 1)).ok());
  struct Bad {
    std::string text;
    std::string why;
  };
  const std::string hex = text.substr(text.find('\n') + 1, 64);
  for (const Bad& bad : std::vector<Bad>{
           {"", "expected 2 lines, the file has 0"},
           {text + "more\n", "expected 2 lines, the file has 3"},
           {"biimaps-ed25519-public-key 2\n" + hex + "\n",
            "line 1: expected 'biimaps-ed25519-public-key 1'"},
           {"biimaps-ed25519-public-key 1\n" + hex.substr(2) + "\n",
            "line 2: expected 64 hex digits"},
           {"biimaps-ed25519-public-key 1\n" + hex.substr(1) + "g\n",
            "line 2: expected 64 hex digits"},
       }) {
    StatusOr<PublicKey> parsed = ParsePublicKeyFile(bad.text);
    EXPECT_FALSE(parsed.ok()) << bad.text;
    EXPECT_EQ(parsed.status().code(), StatusCode::kBadFormat);
    EXPECT_EQ(parsed.status().message(), bad.why);
  }
  // A public key is not a secret key, and the other way round.
  EXPECT_FALSE(ParseSecretKeyFile(text).ok());
  EXPECT_FALSE(ParsePublicKeyFile(FormatSecretKeyFile(fresh)).ok());
}

TEST(PlanSignature, LoaderReadsFiles) {
  DiagnosticList list;
  std::vector<PublicKey> fleet = {Fleet().public_key()};
  BinaryPlanFile loaded =
      LoadBinaryPlanFile("tests/data/signed/signed.bpl", fleet, list);
  EXPECT_TRUE(loaded.status.ok());
  EXPECT_TRUE(loaded.plan);
  ASSERT_TRUE(loaded.signature);
  EXPECT_TRUE(loaded.signature->verified);
  EXPECT_EQ(loaded.bytes, ReadFile("tests/data/signed/signed.bpl"));
  // Without trusted keys a signed plan reads, its signature unchecked.
  loaded = LoadBinaryPlanFile("tests/data/signed/signed.bpl", {}, list);
  EXPECT_TRUE(loaded.plan);
  ASSERT_TRUE(loaded.signature);
  EXPECT_FALSE(loaded.signature->verified);
  EXPECT_TRUE(list.items().empty());
  loaded = LoadBinaryPlanFile("tests/data/signed/unsigned.bpl", fleet, list);
  EXPECT_FALSE(loaded.plan);
  EXPECT_TRUE(loaded.info) << "the header checks out, for inspect";
  ASSERT_EQ(list.items().size(), 1u);
  EXPECT_EQ(list.items()[0].code, Code::kPlanUnsigned);
  loaded = LoadBinaryPlanFile("tests/data/signed/none.bpl", fleet, list);
  EXPECT_FALSE(loaded.status.ok());
  EXPECT_EQ(loaded.status.code(), StatusCode::kIoError);
  EXPECT_THAT(loaded.status.message(),
              HasSubstr("cannot open 'tests/data/signed/none.bpl'"));
}

}  // namespace
}  // namespace biimaps
