// SPDX-License-Identifier: Apache-2.0
// serialize_grammar: a build step, not an installed tool. Writes a C++
// source holding the grammar of an XSD as the front end loads it,
// serialised (SerializeGrammar, compiler/xerces_reader.h), for the grammar
// cache to read at start-up instead of parsing the XSD:
//
//   serialize_grammar SCHEMA.xsd SYMBOL OUTPUT.cc
//
// defines biimaps::schema::internal::SYMBOL[] and SYMBOL + "Size". OUTPUT is
// left untouched when it already holds these bytes, so that a rebuilt
// tool whose output did not change recompiles nothing. It links xerces-c
// as biimaps does (cmake/xerces.cmake): the blob is read by the library
// that wrote it.
#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "compiler/atomic_file.h"
#include "compiler/file_io.h"
#include "compiler/status.h"
#include "compiler/xerces_reader.h"

namespace {

using biimaps::ReadFileBytes;
using biimaps::Status;
using biimaps::WriteFileAtomically;

// Schema and generated source alike are small; this bounds a wrong path.
constexpr uint64_t kMaxFileBytes = uint64_t{64} << 20;

// The whole of `path`; nullopt when it cannot be read (`why`, if set,
// says why) or is larger than kMaxFileBytes.
std::optional<std::string> ReadAll(const std::string& path,
                                   std::string* why = nullptr) {
  std::string text;
  bool too_large = false;
  Status status = ReadFileBytes(path, kMaxFileBytes, text, too_large);
  if (status.ok() && !too_large) return text;
  if (why != nullptr) {
    *why = status.ok() ? "'" + path + "' is too large" : status.message();
  }
  return std::nullopt;
}

std::string Source(const std::string& xsd_name, const std::string& symbol,
                   const std::vector<unsigned char>& blob) {
  std::string out =
      "// Generated from schema/" + xsd_name +
      " by schema/serialize_grammar.cc: its grammar,\n"
      "// serialised (SerializeGrammar, compiler/xerces_reader.h).\n"
      "#include <cstddef>\n"
      "namespace biimaps::schema::internal {\n"
      "extern const unsigned char " +
      symbol +
      "[];\n"
      "extern const std::size_t " +
      symbol + "Size;\n" + "alignas(8) const unsigned char " + symbol +
      "[] = {";
  static constexpr char kHex[] = "0123456789abcdef";
  for (size_t i = 0; i < blob.size(); ++i) {
    out += i % 16 == 0 ? "\n    " : " ";
    out += "0x";
    out += kHex[blob[i] >> 4];
    out += kHex[blob[i] & 0xF];
    out += ',';
  }
  out += "\n};\nconst std::size_t " + symbol + "Size = sizeof(" + symbol +
         ");\n}  // namespace biimaps::schema::internal\n";
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    fmt::print(stderr,
               "usage: serialize_grammar SCHEMA.xsd SYMBOL OUTPUT.cc\n");
    return 2;
  }
  const std::string xsd_path = argv[1];
  const std::string symbol = argv[2];
  const std::string output = argv[3];
  std::string why;
  std::optional<std::string> xsd = ReadAll(xsd_path, &why);
  if (!xsd) {
    fmt::print(stderr, "serialize_grammar: {}\n", why);
    return 1;
  }
  std::optional<std::vector<unsigned char>> blob =
      biimaps::SerializeGrammar(*xsd);
  if (!blob) {
    fmt::print(stderr, "serialize_grammar: {} does not load\n", xsd_path);
    return 1;
  }
  const std::string source = Source(
      std::filesystem::path(xsd_path).filename().string(), symbol, *blob);
  if (ReadAll(output) == source) return 0;
  if (Status written = WriteFileAtomically(output, source); !written.ok()) {
    fmt::print(stderr, "serialize_grammar: {}\n", written.message());
    return 1;
  }
  return 0;
}
