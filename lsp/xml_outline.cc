// SPDX-License-Identifier: Apache-2.0
#include "lsp/xml_outline.h"

#include <charconv>

#include "compiler/source_loc.h"

namespace biimaps::lsp {
namespace {

bool IsNameChar(char c) {
  auto u = static_cast<unsigned char>(c);
  return u >= 0x80 || (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') ||
         (u >= '0' && u <= '9') || c == '-' || c == '_' || c == ':' || c == '.';
}

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// The scanner's state: one pass, a stack of open elements.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  XmlOutline Run() {
    while (pos_ < text_.size()) {
      size_t lt = text_.find('<', pos_);
      if (lt == std::string_view::npos) break;
      pos_ = lt;
      if (Skip("<!--", "-->") || Skip("<![CDATA[", "]]>") || Skip("<?", "?>") ||
          Skip("<!", ">")) {
        continue;
      }
      if (pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        EndTag();
      } else {
        StartTag();
      }
    }
    for (uint32_t open : stack_) out_.elements[open].end = text_.size();
    return std::move(out_);
  }

 private:
  // Skips a construct from `open` to `close` (or to the end).
  bool Skip(std::string_view open, std::string_view close) {
    if (text_.substr(pos_, open.size()) != open) return false;
    size_t end = text_.find(close, pos_ + open.size());
    pos_ = end == std::string_view::npos ? text_.size() : end + close.size();
    return true;
  }

  [[nodiscard]] size_t NameEnd(size_t i) const {
    while (i < text_.size() && IsNameChar(text_[i])) ++i;
    return i;
  }

  void EndTag() {
    size_t name_begin = pos_ + 2;
    size_t name_end = NameEnd(name_begin);
    std::string_view name = text_.substr(name_begin, name_end - name_begin);
    size_t gt = text_.find_first_of("<>", name_end);
    size_t end = gt == std::string_view::npos ? text_.size()
                 : text_[gt] == '>'           ? gt + 1
                                              : gt;
    // Close up to the innermost open element of that name; an end tag that
    // matches nothing open is ignored.
    for (size_t k = stack_.size(); k-- > 0;) {
      if (out_.elements[stack_[k]].name != name) continue;
      while (stack_.size() > k) {
        out_.elements[stack_.back()].end = end;
        stack_.pop_back();
      }
      break;
    }
    pos_ = std::max(end, pos_ + 1);
  }

  void StartTag() {
    XmlElement element;
    element.begin = pos_;
    element.name_end = NameEnd(pos_ + 1);
    element.name =
        std::string(text_.substr(pos_ + 1, element.name_end - pos_ - 1));
    size_t i = element.name_end;
    bool self_closing = ReadAttributes(i, element);
    element.tag_end = i;
    element.end = i;
    Add(std::move(element), self_closing);
    pos_ = std::max(i, pos_ + 1);
  }

  // Reads attributes from `i` up to the tag's end; returns whether the
  // tag is "/>". Leaves `i` past the '>' or at the '<' that cut it short.
  bool ReadAttributes(size_t& i, XmlElement& element) {
    while (i < text_.size()) {
      char c = text_[i];
      if (c == '>') {
        element.tag_closed = true;
        ++i;
        return false;
      }
      if (c == '/' && i + 1 < text_.size() && text_[i + 1] == '>') {
        element.tag_closed = true;
        i += 2;
        return true;
      }
      if (c == '<') return false;
      if (IsNameChar(c)) {
        ReadAttribute(i, element);
      } else {
        ++i;
      }
    }
    return false;
  }

  void ReadAttribute(size_t& i, XmlElement& element) {
    XmlAttribute attribute;
    attribute.name_begin = i;
    i = NameEnd(i);
    attribute.name_end = i;
    attribute.name = std::string(
        text_.substr(attribute.name_begin, i - attribute.name_begin));
    size_t j = i;
    while (j < text_.size() && IsSpace(text_[j])) ++j;
    if (j < text_.size() && text_[j] == '=') {
      ++j;
      while (j < text_.size() && IsSpace(text_[j])) ++j;
      if (j < text_.size() && (text_[j] == '"' || text_[j] == '\'')) {
        char quote = text_[j];
        attribute.has_value = true;
        attribute.value_begin = j + 1;
        size_t close = text_.find_first_of(quote == '"' ? "\"<" : "'<", j + 1);
        if (close == std::string_view::npos) close = text_.size();
        attribute.value_end = close;
        attribute.value = DecodeXmlText(
            text_.substr(attribute.value_begin, close - attribute.value_begin));
        i = close < text_.size() && text_[close] == quote ? close + 1 : close;
      } else {
        i = j;
      }
    }
    element.attributes.push_back(std::move(attribute));
  }

  void Add(XmlElement element, bool self_closing) {
    auto index = static_cast<uint32_t>(out_.elements.size());
    element.parent = stack_.empty() ? kNoElement : stack_.back();
    if (element.parent == kNoElement) {
      out_.roots.push_back(index);
    } else {
      out_.elements[element.parent].children.push_back(index);
    }
    bool open = !self_closing && element.tag_closed;
    out_.elements.push_back(std::move(element));
    if (open) stack_.push_back(index);
  }

  std::string_view text_;
  size_t pos_ = 0;
  std::vector<uint32_t> stack_;
  XmlOutline out_;
};

// The code point of "&#...;" / "&#x...;" at raw[0..len); 0 when invalid.
uint32_t CharRef(std::string_view body) {
  uint32_t cp = 0;
  int base = 10;
  if (!body.empty() && (body[0] == 'x' || body[0] == 'X')) {
    base = 16;
    body.remove_prefix(1);
  }
  auto [end, ec] =
      std::from_chars(body.data(), body.data() + body.size(), cp, base);
  if (ec != std::errc() || end != body.data() + body.size() || cp > 0x10FFFF) {
    return 0;
  }
  return cp;
}

}  // namespace

const XmlAttribute* XmlElement::Find(std::string_view attribute) const {
  for (const XmlAttribute& a : attributes) {
    if (a.name == attribute) return &a;
  }
  return nullptr;
}

uint32_t XmlOutline::ElementAt(size_t offset) const {
  uint32_t found = kNoElement;
  const std::vector<uint32_t>* level = &roots;
  while (true) {
    uint32_t next = kNoElement;
    for (uint32_t e : *level) {
      const XmlElement& element = elements[e];
      if (element.begin <= offset && offset < element.end) next = e;
      if (element.begin > offset) break;
    }
    if (next == kNoElement) return found;
    found = next;
    level = &elements[next].children;
  }
}

XmlOutline ScanOutline(std::string_view text) { return Scanner(text).Run(); }

std::string DecodeXmlText(std::string_view raw) {
  std::string out;
  out.reserve(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) {
    size_t semi = raw[i] == '&' ? raw.find(';', i) : std::string_view::npos;
    if (semi == std::string_view::npos || semi - i > 10) {
      out += raw[i];
      continue;
    }
    std::string_view name = raw.substr(i + 1, semi - i - 1);
    uint32_t cp = 0;
    if (name == "amp")
      cp = '&';
    else if (name == "lt")
      cp = '<';
    else if (name == "gt")
      cp = '>';
    else if (name == "quot")
      cp = '"';
    else if (name == "apos")
      cp = '\'';
    else if (!name.empty() && name[0] == '#')
      cp = CharRef(name.substr(1));
    if (cp == 0) {
      out += raw[i];
      continue;
    }
    AppendCodePointUtf8(cp, out);
    i = semi;
  }
  return out;
}

}  // namespace biimaps::lsp
