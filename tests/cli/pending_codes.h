// SPDX-License-Identifier: Apache-2.0
// tests/data/pending-codes.txt: the one list of codes that no golden test
// produces yet. One code (BIMnnn) per line; '#' starts a comment.
#ifndef BIIMAPS_TESTS_CLI_PENDING_CODES_H_
#define BIIMAPS_TESTS_CLI_PENDING_CODES_H_

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "compiler/diagnostic.h"

namespace biimaps::cli {

struct PendingCodes {
  std::set<Code> codes;
  std::string errors;  // one line per malformed or repeated entry
};

inline PendingCodes LoadPendingCodes() {
  PendingCodes pending;
  std::ifstream in(std::string(BIIMAPS_SOURCE_DIR) +
                   "/tests/data/pending-codes.txt");
  if (!in) {
    pending.errors = "cannot read tests/data/pending-codes.txt\n";
    return pending;
  }
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    for (std::string word; words >> word;) {
      std::optional<Code> code = ParseCode(word);
      std::string where = "pending-codes.txt:" + std::to_string(number) + ": ";
      if (!code || CodeName(*code) != word) {
        pending.errors += where + "'" + word + "' is not a code (BIMnnn)\n";
      } else if (!pending.codes.insert(*code).second) {
        pending.errors += where + word + " is listed twice\n";
      }
    }
  }
  return pending;
}

}  // namespace biimaps::cli

#endif  // BIIMAPS_TESTS_CLI_PENDING_CODES_H_
