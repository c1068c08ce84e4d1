// SPDX-License-Identifier: Apache-2.0
// Finding the plans under a directory, as `biimaps lint DIR` does
// (docs/cli.md#directories): every `*.xml` file in the tree, sorted,
// without hidden entries or what an --exclude glob matches, and whether a
// file is a plan at all (its root element).
#ifndef BIIMAPS_COMPILER_PLAN_FILES_H_
#define BIIMAPS_COMPILER_PLAN_FILES_H_

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace biimaps {

// Whether `relative` ('/'-separated, relative to the directory searched)
// is excluded by one of `globs` (fnmatch(3) patterns). A glob excludes a
// path when it matches, with `*`, `?` and `[...]` not crossing `/`, the
// whole path or the path of one of its directories (`legacy/*`,
// `plans/old`), or when it matches one component of it on its own
// (`legacy`, `*.generated.xml`).
[[nodiscard]] bool ExcludedPath(std::string_view relative,
                                std::span<const std::string> globs);

struct PlanFiles {
  // `dir` joined with each file's relative path, sorted by that relative
  // path (bytewise), so the order is the same on every file system.
  std::vector<std::string> files;
  std::optional<std::string> error;  // the tree could not be read
};

// Every regular file (or link to one) named `*.xml` under `dir`, at any
// depth, leaving out entries whose name starts with '.' and what
// ExcludedPath excludes (an excluded directory is not entered). Links to
// directories are not followed.
[[nodiscard]] PlanFiles FindPlanFiles(const std::string& dir,
                                      std::span<const std::string> globs);

// The name of the root element of `xml`, when a short look tells it: the
// first start tag after a UTF-8 byte order mark, white space, the XML
// declaration, comments and processing instructions. nullopt when the
// look ends before one (a DOCTYPE, another encoding, a prolog longer than
// `xml`, not XML at all): then only a full parse can tell.
[[nodiscard]] std::optional<std::string> RootElementName(std::string_view xml);

// RootElementName of the first 64 KiB of `path`; nullopt also when the
// file cannot be read (the full parse then says why).
[[nodiscard]] std::optional<std::string> FileRootElementName(
    const std::string& path);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_PLAN_FILES_H_
