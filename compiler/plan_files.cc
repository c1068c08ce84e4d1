// SPDX-License-Identifier: Apache-2.0
#include "compiler/plan_files.h"

#include <fnmatch.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "compiler/input_screen.h"

namespace biimaps {
namespace fs = std::filesystem;

namespace {

bool Matches(const std::string& glob, const std::string& text, int flags) {
  return ::fnmatch(glob.c_str(), text.c_str(), flags) == 0;
}

bool Hidden(const fs::path& name) {
  const std::string text = name.string();
  return !text.empty() && text[0] == '.';
}

bool NameChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 0x80 || std::isalnum(u) != 0 || c == '_' || c == '-' ||
         c == '.' || c == ':';
}

}  // namespace

bool ExcludedPath(std::string_view relative,
                  std::span<const std::string> globs) {
  const std::string path(relative);
  for (const std::string& glob : globs) {
    size_t begin = 0;
    while (begin <= path.size()) {
      size_t end = path.find('/', begin);
      if (end == std::string::npos) end = path.size();
      // The component on its own, and the path up to and including it.
      if (Matches(glob, path.substr(begin, end - begin), 0) ||
          Matches(glob, path.substr(0, end), FNM_PATHNAME)) {
        return true;
      }
      begin = end + 1;
    }
  }
  return false;
}

PlanFiles FindPlanFiles(const std::string& dir,
                        std::span<const std::string> globs) {
  PlanFiles found;
  std::vector<std::string> relative;
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path rel = fs::path(it->path()).lexically_relative(dir);
    const bool is_dir = it->is_directory(ec) && !it->is_symlink(ec);
    if (Hidden(it->path().filename()) ||
        ExcludedPath(rel.generic_string(), globs)) {
      if (is_dir) it.disable_recursion_pending();
      continue;
    }
    if (!is_dir && it->path().extension() == ".xml" &&
        it->is_regular_file(ec)) {
      relative.push_back(rel.generic_string());
    }
  }
  if (ec) {
    found.error = "cannot read directory '" + dir + "': " + ec.message();
    return found;
  }
  std::sort(relative.begin(), relative.end());
  for (const std::string& rel : relative) {
    found.files.push_back((fs::path(dir) / rel).generic_string());
  }
  return found;
}

std::optional<std::string> RootElementName(std::string_view xml) {
  const size_t at = SkipXmlProlog(xml);
  if (at == std::string_view::npos || xml[at] != '<' || at + 1 >= xml.size() ||
      xml[at + 1] == '!') {
    return std::nullopt;
  }
  size_t end = at + 1;
  while (end < xml.size() && NameChar(xml[end])) ++end;
  // The name must be followed by what can follow a name in a start tag.
  if (end == at + 1 || end == xml.size() ||
      std::string_view(" \t\r\n/>").find(xml[end]) == std::string_view::npos) {
    return std::nullopt;
  }
  return std::string(xml.substr(at + 1, end - at - 1));
}

std::optional<std::string> FileRootElementName(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string head(size_t{64} * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return RootElementName(head);
}

}  // namespace biimaps
