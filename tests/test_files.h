// SPDX-License-Identifier: Apache-2.0
// Files of the source tree as the tests read them: a path from the
// repository root, a whole file's bytes, and the corpus of XML documents
// (every .xml under plans/ and tests/data/).
#ifndef BIIMAPS_TESTS_TEST_FILES_H_
#define BIIMAPS_TESTS_TEST_FILES_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

namespace biimaps::testing {

// BIIMAPS_SOURCE_DIR "/" `relative`: a file of the source tree, whatever
// the working directory. REQUIRES: the test target defines
// BIIMAPS_SOURCE_DIR (biimaps_test() in tests/CMakeLists.txt does).
inline std::string SourcePath(std::string_view relative) {
  return std::string(BIIMAPS_SOURCE_DIR) + "/" + std::string(relative);
}

// The bytes of the file at `path`, read in binary mode. A relative path
// resolves against the working directory (the source dir under ctest).
// A file that cannot be opened fails the current test (non-fatally, with
// the path in the message) and reads as "", so a missing file never
// passes for an empty one.
inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ADD_FAILURE() << "cannot open '" << path.string() << "'";
    return "";
  }
  return {std::istreambuf_iterator<char>(in), {}};
}

// Every .xml file under plans/ and tests/data/ (recursively), relative to
// the source dir with '/' separators ("plans/loch-earn.xml",
// "tests/data/cli/x.xml"), sorted. Found from BIIMAPS_SOURCE_DIR, not the
// working directory, so it works from any directory and at static
// initialisation (parameter lists for INSTANTIATE_TEST_SUITE_P).
// REQUIRES: both directories exist; a missing one throws
// std::filesystem::filesystem_error naming it (before main, that ends the
// test binary with the message).
inline std::vector<std::string> RepositoryXmlFiles() {
  namespace fs = std::filesystem;
  const fs::path source_dir(BIIMAPS_SOURCE_DIR);
  std::vector<std::string> files;
  for (const char* top : {"plans", "tests/data"}) {
    for (const auto& entry :
         fs::recursive_directory_iterator(source_dir / top)) {
      if (entry.is_regular_file() && entry.path().extension() == ".xml") {
        files.push_back(
            fs::relative(entry.path(), source_dir).generic_string());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace biimaps::testing

#endif  // BIIMAPS_TESTS_TEST_FILES_H_
