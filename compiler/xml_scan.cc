// SPDX-License-Identifier: Apache-2.0
#include "compiler/xml_scan.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "compiler/source_loc.h"

namespace biimaps {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// What ends a name in markup: whitespace and the delimiters around it.
constexpr std::array<bool, 256> kEndsName = [] {
  std::array<bool, 256> table{};
  for (unsigned char c : std::string_view(" \t\n\r/>=<\"'&")) table[c] = true;
  return table;
}();

// What an attribute value cannot hold as it stands: references, the
// whitespace that normalization turns into spaces, and '<' (malformed).
constexpr std::array<bool, 256> kValueSpecial = [] {
  std::array<bool, 256> table{};
  for (unsigned char c : std::string_view("&<\t\n\r")) table[c] = true;
  return table;
}();

// The character U+cp, if XML 1.0 allows it (its production Char).
bool IsXmlChar(uint32_t cp) {
  return cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) ||
         (cp >= 0xE000 && cp <= 0xFFFD) || (cp >= 0x10000 && cp <= 0x10FFFF);
}

// The reference at the start of `ref` ("&amp;...", "&#x41;..."): appends
// what it stands for and returns its length; 0 when it is not one that a
// document without a DTD may hold.
size_t AppendReference(std::string_view ref, std::string& out) {
  const size_t semi = ref.find(';');
  if (semi == std::string_view::npos || semi < 2) return 0;
  const std::string_view body = ref.substr(1, semi - 1);
  if (body[0] != '#') {
    static constexpr std::array<std::pair<std::string_view, char>, 5>
        kPredefined = {{{"lt", '<'},
                        {"gt", '>'},
                        {"amp", '&'},
                        {"apos", '\''},
                        {"quot", '"'}}};
    for (const auto& [name, c] : kPredefined) {
      if (body == name) {
        out += c;
        return semi + 1;
      }
    }
    return 0;
  }
  const bool hex = body.size() > 1 && body[1] == 'x';
  const std::string_view digits = body.substr(hex ? 2 : 1);
  if (digits.empty() || digits.size() > 8) return 0;
  uint32_t cp = 0;
  for (char c : digits) {
    uint32_t digit = 0;
    if (c >= '0' && c <= '9') {
      digit = static_cast<uint32_t>(c - '0');
    } else if (hex && c >= 'a' && c <= 'f') {
      digit = static_cast<uint32_t>(c - 'a' + 10);
    } else if (hex && c >= 'A' && c <= 'F') {
      digit = static_cast<uint32_t>(c - 'A' + 10);
    } else {
      return 0;
    }
    cp = cp * (hex ? 16 : 10) + digit;
  }
  if (!IsXmlChar(cp)) return 0;
  AppendCodePointUtf8(cp, out);
  return semi + 1;
}

// The value of the pseudo-attribute `name` in an XML declaration's text;
// nullopt when it is absent, "" when it is malformed.
std::optional<std::string_view> DeclarationValue(std::string_view decl,
                                                 std::string_view name) {
  size_t at = decl.find(name);
  if (at == std::string_view::npos) return std::nullopt;
  at += name.size();
  while (at < decl.size() && IsSpace(decl[at])) ++at;
  if (at >= decl.size() || decl[at] != '=') return "";
  ++at;
  while (at < decl.size() && IsSpace(decl[at])) ++at;
  if (at >= decl.size() || (decl[at] != '"' && decl[at] != '\'')) return "";
  const size_t close = decl.find(decl[at], at + 1);
  if (close == std::string_view::npos) return "";
  return decl.substr(at + 1, close - at - 1);
}

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) {
      return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
    };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

class Scanner {
 public:
  Scanner(std::string_view xml, XmlScanHandler& handler)
      : xml_(xml), handler_(handler) {}

  ScanStatus Run() {
    if (!Declaration()) return ScanStatus::kNotRead;
    while (true) {
      const size_t lt = NextMarkup();
      if (lt == std::string_view::npos) break;
      if (lt + 1 >= xml_.size()) return ScanStatus::kNotRead;
      const char next = xml_[lt + 1];
      bool ok = false;
      if (next == '!') {
        ok = Bang(lt);
      } else if (next == '?') {
        ok = ProcessingInstruction(lt);
      } else if (next == '/') {
        ok = EndTag(lt);
      } else {
        switch (StartTag(lt)) {
          case Tag::kRead:
            ok = true;
            break;
          case Tag::kStop:
            return ScanStatus::kStopped;
          case Tag::kBad:
            ok = false;
            break;
        }
      }
      if (!ok) return ScanStatus::kNotRead;
    }
    return open_.empty() && root_done_ && !bad_text_ ? ScanStatus::kDone
                                                     : ScanStatus::kNotRead;
  }

 private:
  enum class Tag : uint8_t { kRead, kStop, kBad };

  // The XML declaration, if any: version 1.0, and UTF-8 if it names an
  // encoding. A byte order mark is left to xerces.
  bool Declaration() {
    if (xml_.substr(0, 3) == "\xEF\xBB\xBF") return false;
    if (xml_.size() < 6 || xml_.substr(0, 5) != "<?xml" || !IsSpace(xml_[5]))
      return true;
    const size_t end = xml_.find("?>");
    if (end == std::string_view::npos) return false;
    const std::string_view decl = xml_.substr(5, end - 5);
    if (DeclarationValue(decl, "version") != "1.0") return false;
    if (auto encoding = DeclarationValue(decl, "encoding")) {
      if (!EqualsIgnoringCase(*encoding, "UTF-8")) return false;
    }
    at_ = end + 2;
    return true;
  }

  // The next '<' from at_; text before it outside the root element must
  // be whitespace. npos at the end of the document.
  size_t NextMarkup() {
    // (An empty view may have no data pointer, which memchr must not get.)
    const void* found = at_ < xml_.size() ? std::memchr(xml_.data() + at_, '<',
                                                        xml_.size() - at_)
                                          : nullptr;
    const size_t lt = found == nullptr
                          ? std::string_view::npos
                          : static_cast<size_t>(
                                static_cast<const char*>(found) - xml_.data());
    if (open_.empty()) {
      const size_t end = lt == std::string_view::npos ? xml_.size() : lt;
      for (size_t i = at_; i < end; ++i) {
        if (!IsSpace(xml_[i])) {
          bad_text_ = true;
          return std::string_view::npos;
        }
      }
    }
    return lt;
  }

  // Skips past `terminator`, searched for from `from`.
  bool SkipPast(size_t from, std::string_view terminator) {
    const size_t end = xml_.find(terminator, from);
    if (end == std::string_view::npos) return false;
    at_ = end + terminator.size();
    return true;
  }

  // A comment, or a CDATA section inside the root element. A DOCTYPE
  // (and anything else) is left to xerces.
  bool Bang(size_t lt) {
    const std::string_view rest = xml_.substr(lt);
    if (rest.substr(0, 4) == "<!--") return SkipPast(lt + 4, "-->");
    if (rest.substr(0, 9) == "<![CDATA[" && !open_.empty())
      return SkipPast(lt + 9, "]]>");
    return false;
  }

  bool ProcessingInstruction(size_t lt) {
    size_t i = lt + 2;
    while (i < xml_.size() && !kEndsName[static_cast<unsigned char>(xml_[i])])
      ++i;
    // A second XML declaration, or one not at the start, is malformed.
    if (EqualsIgnoringCase(xml_.substr(lt + 2, i - lt - 2), "xml"))
      return false;
    return SkipPast(i, "?>");
  }

  [[nodiscard]] size_t NameEnd(size_t from) const {
    size_t i = from;
    while (i < xml_.size() && !kEndsName[static_cast<unsigned char>(xml_[i])])
      ++i;
    return i;
  }

  [[nodiscard]] size_t SkipSpaces(size_t from) const {
    while (from < xml_.size() && IsSpace(xml_[from])) ++from;
    return from;
  }

  bool EndTag(size_t lt) {
    const size_t name_end = NameEnd(lt + 2);
    const std::string_view name = xml_.substr(lt + 2, name_end - lt - 2);
    const size_t gt = SkipSpaces(name_end);
    if (open_.empty() || gt >= xml_.size() || xml_[gt] != '>' ||
        name != std::string_view(open_names_).substr(open_.back())) {
      return false;
    }
    open_names_.resize(open_.back());
    open_.pop_back();
    if (open_.empty()) root_done_ = true;
    at_ = gt + 1;
    handler_.EndElement();
    return true;
  }

  Tag StartTag(size_t lt) {
    if (root_done_) return Tag::kBad;  // a second root
    const size_t name_end = NameEnd(lt + 1);
    const std::string_view name = xml_.substr(lt + 1, name_end - lt - 1);
    if (name.empty() || name.find(':') != std::string_view::npos)
      return Tag::kBad;
    attributes_.clear();
    size_t used = 0;  // values_ in use
    size_t i = name_end;
    bool empty = false;
    while (true) {
      const size_t before = i;
      i = SkipSpaces(i);
      if (i >= xml_.size()) return Tag::kBad;
      if (xml_[i] == '>') break;
      if (xml_[i] == '/') {
        if (i + 1 >= xml_.size() || xml_[i + 1] != '>') return Tag::kBad;
        empty = true;
        ++i;
        break;
      }
      if (i == before) return Tag::kBad;  // attributes need space between
      const size_t attr_end = NameEnd(i);
      const std::string_view attr = xml_.substr(i, attr_end - i);
      if (attr.empty()) return Tag::kBad;
      i = SkipSpaces(attr_end);
      if (i >= xml_.size() || xml_[i] != '=') return Tag::kBad;
      i = SkipSpaces(i + 1);
      if (i >= xml_.size() || (xml_[i] != '"' && xml_[i] != '\''))
        return Tag::kBad;
      const size_t close = xml_.find(xml_[i], i + 1);
      if (close == std::string_view::npos) return Tag::kBad;
      std::string_view value = xml_.substr(i + 1, close - i - 1);
      i = close + 1;
      // xmlns declarations and prefixed attributes (xsi:*) are not the
      // plan's: SAX2 leaves the first out and gives the second a URI.
      const bool foreign =
          attr == "xmlns" || attr.find(':') != std::string_view::npos;
      if (NeedsNormalizing(value)) {
        if (used == values_.size()) values_.emplace_back();
        std::string& normalized = values_[used++];
        if (!Normalize(value, normalized)) return Tag::kBad;
        value = normalized;
      }
      if (!foreign) attributes_.push_back(XmlAttribute{attr, value});
    }
    const size_t tag_end = i + 1;
    at_ = tag_end;
    if (!handler_.StartElement(name, attributes_, lt, tag_end))
      return Tag::kStop;
    if (empty) {
      handler_.EndElement();
      if (open_.empty()) root_done_ = true;
    } else {
      open_.push_back(open_names_.size());
      open_names_ += name;
    }
    return Tag::kRead;
  }

  static bool NeedsNormalizing(std::string_view value) {
    for (char c : value) {
      if (kValueSpecial[static_cast<unsigned char>(c)]) return true;
    }
    return false;
  }

  // XML 1.0 §3.3.3 for a CDATA attribute: references replaced, and each
  // white space character (a CR LF pair counting as one) a space; the
  // characters that references stand for are kept as they are.
  static bool Normalize(std::string_view value, std::string& out) {
    out.clear();
    for (size_t i = 0; i < value.size();) {
      const char c = value[i];
      if (c == '<') return false;
      if (c == '&') {
        const size_t length = AppendReference(value.substr(i), out);
        if (length == 0) return false;
        i += length;
        continue;
      }
      if (c == '\r' && i + 1 < value.size() && value[i + 1] == '\n') ++i;
      out += IsSpace(c) ? ' ' : c;
      ++i;
    }
    return true;
  }

  std::string_view xml_;
  XmlScanHandler& handler_;
  size_t at_ = 0;
  bool root_done_ = false;
  bool bad_text_ = false;
  // The names of the open elements, one after another, and where each
  // starts: copied, so that the scan never reads the document behind the
  // start tag it is at (its caller may give those bytes back).
  std::string open_names_;
  std::vector<size_t> open_;
  std::vector<XmlAttribute> attributes_;
  // Normalized values, reused; a deque, so that growing it leaves the
  // views into earlier ones valid.
  std::deque<std::string> values_;
};

}  // namespace

ScanStatus ScanXml(std::string_view xml, XmlScanHandler& handler) {
  return Scanner(xml, handler).Run();
}

}  // namespace biimaps
