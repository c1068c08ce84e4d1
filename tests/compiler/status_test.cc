// SPDX-License-Identifier: Apache-2.0
// compiler/status.h: the one type for failures of the environment, and
// the file functions that return it.
#include "compiler/status.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

#include "compiler/file_io.h"

namespace biimaps {
namespace {

using ::testing::HasSubstr;

TEST(StatusTest, DefaultIsOkAndAFailureKeepsItsCodeAndMessage) {
  Status ok;
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(ok.code(), StatusCode::kOk);
  EXPECT_TRUE(ok.message().empty());
  Status failed = IoFailure("cannot open 'x': No such file or directory");
  EXPECT_FALSE(failed.ok());
  EXPECT_EQ(failed.code(), StatusCode::kIoError);
  EXPECT_EQ(failed.message(), "cannot open 'x': No such file or directory");
}

TEST(StatusTest, StatusOrHoldsAValueOrTheFailure) {
  StatusOr<std::string> value = std::string("bytes");
  ASSERT_TRUE(value.ok());
  EXPECT_TRUE(value.status().ok());
  EXPECT_EQ(*value, "bytes");
  EXPECT_EQ(value->size(), 5u);
  StatusOr<std::string> failed = Status(StatusCode::kEncodeError, "over 4 GiB");
  EXPECT_FALSE(failed.ok());
  EXPECT_EQ(failed.status().code(), StatusCode::kEncodeError);
  EXPECT_EQ(failed.status().message(), "over 4 GiB");
  // A move-only value moves out.
  StatusOr<std::unique_ptr<int>> owned = std::make_unique<int>(7);
  std::unique_ptr<int> taken = std::move(owned).value();
  EXPECT_EQ(*taken, 7);
}

// Reading a failed result's value is never silent: every accessor checks,
// in every build, and aborts saying what the failure was.
TEST(StatusTest, ReadingAFailedStatusOrAbortsWithItsMessage) {
  const StatusOr<std::string> failed =
      Status(StatusCode::kBadFormat, "line 2: expected 64 hex digits");
  const char* kSays =
      "read the value of a failed StatusOr: line 2: expected 64 hex digits";
  EXPECT_DEATH((void)failed.value(), kSays);
  EXPECT_DEATH((void)*failed, kSays);
  EXPECT_DEATH((void)failed->size(), kSays);
  StatusOr<std::string> moved = failed;
  EXPECT_DEATH((void)std::move(moved).value(), kSays);
  EXPECT_EQ(failed.value_or("fallback"), "fallback");
  const StatusOr<std::string> good = std::string("bytes");
  EXPECT_EQ(good.value_or("fallback"), "bytes");
}

TEST(StatusTest, ReadFileBytesSaysWhyItCannotRead) {
  std::string out = "stale";
  bool too_large = true;
  Status missing = ReadFileBytes("no/such/file.xml", 100, out, too_large);
  EXPECT_EQ(missing.code(), StatusCode::kIoError);
  EXPECT_EQ(missing.message(),
            "cannot open 'no/such/file.xml': No such file or directory");
  EXPECT_FALSE(too_large);
  const std::string dir = std::filesystem::temp_directory_path().string();
  Status directory = ReadFileBytes(dir, 100, out, too_large);
  EXPECT_THAT(directory.message(), HasSubstr("Is a directory"));
  // Too large is not a failure: the status is ok, too_large says it.
  const std::string self =
      std::string(BIIMAPS_SOURCE_DIR) + "/tests/compiler/status_test.cc";
  EXPECT_TRUE(ReadFileBytes(self, 10, out, too_large).ok());
  EXPECT_TRUE(too_large);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(ReadFileBytes(self, 1 << 20, out, too_large).ok());
  EXPECT_FALSE(too_large);
  EXPECT_THAT(out, HasSubstr("ReadFileBytesSaysWhyItCannotRead"));
}

}  // namespace
}  // namespace biimaps
