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

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "compiler/xerces_reader.h"

namespace {

std::optional<std::string> ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), {});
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
  std::optional<std::string> xsd = ReadAll(xsd_path);
  if (!xsd) {
    fmt::print(stderr, "serialize_grammar: cannot read {}\n", xsd_path);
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
  const std::string temporary = output + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << source;
    if (!out.flush()) {
      fmt::print(stderr, "serialize_grammar: cannot write {}\n", temporary);
      return 1;
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, output, error);
  if (error) {
    fmt::print(stderr, "serialize_grammar: cannot write {}\n", output);
    return 1;
  }
  return 0;
}
