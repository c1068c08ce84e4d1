// SPDX-License-Identifier: Apache-2.0
#include "lsp/format.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/xml_frontend.h"
#include "compiler/xml_writer.h"
#include "lsp/xml_outline.h"
#include "schema/plan_schema.h"

namespace biimaps::lsp {
namespace {

struct Comment {
  size_t begin = 0;  // at "<!--"
  size_t end = 0;    // past "-->"
};

// The comments of a well-formed document, and the first construct the
// canonical layout cannot keep (empty when there is none).
struct Markup {
  std::vector<Comment> comments;
  std::string unkeepable;
};

// Past the '>' of the tag at `i`, skipping quoted attribute values.
size_t TagEnd(std::string_view text, size_t i) {
  char quote = 0;
  for (size_t j = i + 1; j < text.size(); ++j) {
    const char c = text[j];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      return j + 1;
    }
  }
  return text.size();
}

bool IsDeclaration(std::string_view text, size_t i) {
  return text.compare(i, 5, "<?xml") == 0 && i + 5 < text.size() &&
         std::isspace(static_cast<unsigned char>(text[i + 5])) != 0;
}

Markup ScanMarkup(std::string_view text) {
  Markup m;
  size_t i = 0;
  while ((i = text.find('<', i)) != std::string_view::npos) {
    size_t close = std::string_view::npos;
    if (text.compare(i, 4, "<!--") == 0) {
      close = text.find("-->", i + 4);
      const size_t end =
          close == std::string_view::npos ? text.size() : close + 3;
      m.comments.push_back({i, end});
      i = end;
    } else if (text.compare(i, 2, "<?") == 0) {
      if (!IsDeclaration(text, i)) {
        m.unkeepable = "a processing instruction";
        return m;
      }
      close = text.find("?>", i);
      i = close == std::string_view::npos ? text.size() : close + 2;
    } else if (text.compare(i, 2, "<!") == 0) {
      m.unkeepable = text.compare(i, 9, "<![CDATA[") == 0 ? "a CDATA section"
                                                          : "a DOCTYPE";
      return m;
    } else {
      i = TagEnd(text, i);
    }
  }
  return m;
}

// Each element's path key (see format.h): its parent's key, then its name,
// its name attribute, and its position among the siblings that share both.
std::vector<std::string> PathKeys(const XmlOutline& outline) {
  std::vector<std::string> keys(outline.elements.size());
  auto number = [&](const std::vector<uint32_t>& siblings,
                    const std::string& prefix) {
    std::map<std::string, int> seen;
    for (uint32_t e : siblings) {
      const XmlElement& element = outline.elements[e];
      std::string step = element.name;
      const XmlAttribute* name = element.Find("name");
      if (name != nullptr && name->has_value) step += "@" + name->value;
      const int n = seen[step]++;
      keys[e] = fmt::format("{}/{}#{}", prefix, step, n);
    }
  };
  number(outline.roots, "");
  // Parents come first in document order, so each key is made before its
  // children's.
  for (uint32_t e = 0; e < outline.elements.size(); ++e) {
    number(outline.elements[e].children, keys[e]);
  }
  return keys;
}

// Where a comment goes: before the element `key`, or at the end of the
// element `key` ("" for the document).
struct Anchor {
  bool before = false;
  std::string key;
};

Anchor AnchorOf(const XmlOutline& outline, const std::vector<std::string>& keys,
                const Comment& comment) {
  const uint32_t container = outline.ElementAt(comment.begin);
  const std::vector<uint32_t>& siblings =
      container == kNoElement ? outline.roots
                              : outline.elements[container].children;
  for (uint32_t e : siblings) {
    if (outline.elements[e].begin >= comment.end) return {true, keys[e]};
  }
  return {false, container == kNoElement ? "" : keys[container]};
}

std::string ParentKey(const std::string& key) {
  return key.substr(0, key.rfind('/'));
}

// One insertion into the canonical text.
struct Insertion {
  size_t offset = 0;
  std::string text;
};

// The canonical text and what is known about its elements.
class Canonical {
 public:
  explicit Canonical(std::string text)
      : text_(std::move(text)), outline_(ScanOutline(text_)) {
    const std::vector<std::string> keys = PathKeys(outline_);
    for (uint32_t e = 0; e < keys.size(); ++e) index_.emplace(keys[e], e);
  }

  // The insertion that puts `comment` where `anchor` says.
  [[nodiscard]] Insertion Place(Anchor anchor, std::string_view comment) const {
    while (true) {
      if (anchor.key.empty()) {
        const bool newline = !text_.empty() && text_.back() != '\n';
        return {text_.size(),
                std::string(newline ? "\n" : "") + std::string(comment) + "\n"};
      }
      auto it = index_.find(anchor.key);
      if (it == index_.end()) {  // left out: its parent's end
        anchor = {false, ParentKey(anchor.key)};
        continue;
      }
      const XmlElement& e = outline_.elements[it->second];
      const std::string indent = Indent(e.begin);
      const size_t end_tag = e.end - (e.name.size() + 3);
      const size_t end_line = text_.rfind('\n', end_tag) + 1;
      if (anchor.before || e.end == e.tag_end || end_line < e.tag_end) {
        // Before the element; an empty element (or one on one line) has
        // no line of its own for what ends it.
        return {e.begin, std::string(comment) + "\n" + indent};
      }
      return {end_line, indent + "  " + std::string(comment) + "\n"};
    }
  }

  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  [[nodiscard]] std::string Indent(size_t at) const {
    const size_t line = text_.rfind('\n', at == 0 ? 0 : at - 1);
    const size_t begin = line == std::string::npos || at == 0 ? 0 : line + 1;
    return text_.substr(begin, at - begin);
  }

  std::string text_;
  XmlOutline outline_;
  std::unordered_map<std::string, uint32_t> index_;
};

// The insertions are in the comments' order: a stable sort keeps it among
// those at one offset.
std::string Apply(const std::string& text, std::vector<Insertion> insertions) {
  std::stable_sort(insertions.begin(), insertions.end(),
                   [](const Insertion& a, const Insertion& b) {
                     return a.offset < b.offset;
                   });
  std::string out;
  out.reserve(text.size());
  size_t done = 0;
  for (const Insertion& i : insertions) {
    out.append(text, done, i.offset - done);
    out += i.text;
    done = i.offset;
  }
  out.append(text, done);
  return out;
}

// The first front-end error, as "file:line:col: BIMnnn message".
class FirstError : public DiagnosticSink {
 public:
  void Report(Diagnostic d) override {
    if (d.severity != Severity::kError || !first_.empty()) return;
    first_ = fmt::format("{}:{}:{}: {} {}", d.file, d.loc.line, d.loc.column,
                         CodeName(d.code), d.message);
  }
  [[nodiscard]] const std::string& first() const { return first_; }

 private:
  std::string first_;
};

}  // namespace

FormatResult FormatPlan(std::string_view text, const std::string& path,
                        const CancelToken& cancel) {
  FormatResult result;
  const Markup markup = ScanMarkup(text);
  if (!markup.unkeepable.empty()) {
    result.error = "not formatted: the document holds " + markup.unkeepable +
                   ", which the canonical layout cannot keep";
    return result;
  }
  FirstError error;
  std::optional<Plan> plan =
      ParsePlan(text, path, schema::ValidatingOptions(), error);
  if (!plan || !error.first().empty()) {
    result.error = "not formatted: " + (error.first().empty()
                                            ? std::string("it does not parse")
                                            : error.first());
    return result;
  }
  cancel.Check();
  const Canonical canonical(WritePlanXml(*plan));
  cancel.Check();
  const XmlOutline outline = ScanOutline(text);
  const std::vector<std::string> keys = PathKeys(outline);
  std::vector<Insertion> insertions;
  for (size_t k = 0; k < markup.comments.size(); ++k) {
    if (k % 256 == 0) cancel.Check();
    const Comment& c = markup.comments[k];
    insertions.push_back(canonical.Place(
        AnchorOf(outline, keys, c), text.substr(c.begin, c.end - c.begin)));
  }
  result.text = Apply(canonical.text(), std::move(insertions));
  return result;
}

}  // namespace biimaps::lsp
