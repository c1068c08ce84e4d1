// SPDX-License-Identifier: Apache-2.0
#include "compiler/atomic_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "tests/test_files.h"

using ::testing::HasSubstr;

namespace biimaps {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("biimaps-atomic-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::permissions(dir_, fs::perms::owner_all);
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesAndReplaces) {
  fs::path out = dir_ / "out.bin";
  ASSERT_TRUE(WriteFileAtomically(out.string(), "first").ok());
  ASSERT_TRUE(
      WriteFileAtomically(out.string(), std::string("se\0cond", 7)).ok());
  EXPECT_EQ(ReadFile(out), std::string("se\0cond", 7));
  EXPECT_EQ(
      std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFileTest, FailureLeavesTheEarlierFileIntact) {
  fs::path out = dir_ / "out.bin";
  ASSERT_TRUE(WriteFileAtomically(out.string(), "earlier").ok());
  // Root may write into a read-only directory, so make the rename fail by
  // putting a directory where the temporary file's target is.
  fs::path blocked = dir_ / "blocked";
  fs::create_directories(blocked / "child");
  Status error = WriteFileAtomically(blocked.string(), "new");
  ASSERT_FALSE(error.ok());
  EXPECT_EQ(error.code(), StatusCode::kIoError);
  EXPECT_THAT(error.message(),
              HasSubstr("cannot write '" + blocked.string() + "'"));
  EXPECT_TRUE(fs::is_directory(blocked / "child"));
  EXPECT_EQ(ReadFile(out), "earlier");
  // No temporary file is left behind.
  EXPECT_EQ(
      std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2);
}

TEST_F(AtomicFileTest, MissingDirectoryIsAnError) {
  Status error =
      WriteFileAtomically((dir_ / "no" / "such" / "file").string(), "x");
  ASSERT_FALSE(error.ok());
  EXPECT_THAT(error.message(), HasSubstr("No such file or directory"));
}

TEST_F(AtomicFileTest, WriterInPiecesGivesTheSameFile) {
  fs::path out = dir_ / "out.xml";
  ASSERT_TRUE(WriteFileAtomically(out.string(), "earlier").ok());
  StatusOr<AtomicFileWriter> writer = AtomicFileWriter::Open(out.string());
  ASSERT_TRUE(writer.ok()) << writer.status().message();
  const std::string piece(size_t{1} << 20, 'x');
  std::string expected;
  for (int i = 0; i < 7; ++i) {
    writer->Append(piece);
    writer->Append(std::to_string(i));
    expected += piece + std::to_string(i);
  }
  // Nothing changes at the path before Commit.
  EXPECT_EQ(ReadFile(out), "earlier");
  ASSERT_TRUE(writer->Commit().ok());
  EXPECT_EQ(ReadFile(out), expected);
  EXPECT_EQ(fs::status(out).permissions() & fs::perms::all,
            fs::perms(0644) & fs::perms::all);
  EXPECT_EQ(
      std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFileTest, WriterDroppedWithoutCommitLeavesTheEarlierFile) {
  fs::path out = dir_ / "out.xml";
  ASSERT_TRUE(WriteFileAtomically(out.string(), "earlier").ok());
  {
    StatusOr<AtomicFileWriter> writer = AtomicFileWriter::Open(out.string());
    ASSERT_TRUE(writer.ok());
    writer->Append("half of a new file");
    // A move leaves one owner of the temporary file.
    AtomicFileWriter moved = std::move(*writer);
    moved.Append(" and more");
  }
  EXPECT_EQ(ReadFile(out), "earlier");
  EXPECT_EQ(
      std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFileTest, WriterFailsAsTheWholeWriteDoes) {
  StatusOr<AtomicFileWriter> missing =
      AtomicFileWriter::Open((dir_ / "no" / "such" / "file").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kIoError);
  EXPECT_THAT(missing.status().message(),
              HasSubstr("No such file or directory"));
  // The rename fails (a directory is in the way): the temporary file goes.
  fs::path blocked = dir_ / "blocked";
  fs::create_directories(blocked / "child");
  StatusOr<AtomicFileWriter> writer = AtomicFileWriter::Open(blocked.string());
  ASSERT_TRUE(writer.ok());
  writer->Append("new");
  Status error = writer->Commit();
  ASSERT_FALSE(error.ok());
  EXPECT_THAT(error.message(),
              HasSubstr("cannot write '" + blocked.string() + "'"));
  EXPECT_EQ(
      std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFileTest, WriterWritesThroughToADevice) {
  StatusOr<AtomicFileWriter> writer = AtomicFileWriter::Open("/dev/null");
  ASSERT_TRUE(writer.ok()) << writer.status().message();
  writer->Append("into the device");
  EXPECT_TRUE(writer->Commit().ok());
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

}  // namespace
}  // namespace biimaps
