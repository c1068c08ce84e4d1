// SPDX-License-Identifier: Apache-2.0
// A tolerant scan of a plan's XML text for the editor features: elements
// and attributes with their byte ranges, in document order. Unlike the
// front end (compiler/xml_frontend.h), which refuses a document that is
// not well-formed, it reads whatever is there mid-edit: an unclosed tag
// ends at the next '<', an unclosed element at its parent's end tag or
// the end of the text. It decides nothing about validity; diagnostics
// come only from the front end and the linter.
#ifndef BIIMAPS_LSP_XML_OUTLINE_H_
#define BIIMAPS_LSP_XML_OUTLINE_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace biimaps::lsp {

inline constexpr uint32_t kNoElement = UINT32_MAX;

struct XmlAttribute {
  std::string name;
  size_t name_begin = 0;
  size_t name_end = 0;
  std::string value;       // entity references decoded
  size_t value_begin = 0;  // inside the quotes
  size_t value_end = 0;    // at the closing quote (or where it stops)
  bool has_value = false;  // name="..." (not a bare name mid-edit)
};

struct XmlElement {
  std::string name;
  size_t begin = 0;     // at '<'
  size_t name_end = 0;  // just past the name
  size_t tag_end = 0;   // just past the start tag's '>' (or where it stops)
  size_t end = 0;       // just past the end tag, or where it stops
  uint32_t parent = kNoElement;
  std::vector<uint32_t> children;
  std::vector<XmlAttribute> attributes;
  bool tag_closed = false;  // the start tag has its '>'

  [[nodiscard]] const XmlAttribute* Find(std::string_view attribute) const;
};

struct XmlOutline {
  std::vector<XmlElement> elements;  // document order; parents first
  std::vector<uint32_t> roots;       // elements without a parent

  // The innermost element whose [begin, end) holds `offset`.
  [[nodiscard]] uint32_t ElementAt(size_t offset) const;
};

[[nodiscard]] XmlOutline ScanOutline(std::string_view text);

// Decodes the five predefined entities and character references; anything
// else is kept as written.
[[nodiscard]] std::string DecodeXmlText(std::string_view raw);

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_XML_OUTLINE_H_
