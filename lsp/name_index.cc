// SPDX-License-Identifier: Apache-2.0
#include "lsp/name_index.h"

#include <algorithm>
#include <optional>
#include <unordered_set>

namespace biimaps::lsp {
namespace {

std::string_view ParentName(const XmlOutline& outline, const XmlElement& e) {
  if (e.parent == kNoElement) return {};
  return outline.elements[e.parent].name;
}

// What the element's naming attribute declares or uses, if anything:
// returns the attribute and fills kind/declaration.
const XmlAttribute* Classify(const XmlOutline& outline, const XmlElement& e,
                             NameKind& kind, bool& declaration) {
  const std::string_view parent = ParentName(outline, e);
  declaration = true;
  if (e.name == "goal") {
    kind = NameKind::kGoal;
    return e.Find("name");
  }
  if ((e.name == "number" || e.name == "coordinate") &&
      parent == "definitions") {
    kind = NameKind::kDefinition;
    return e.Find("name");
  }
  if (e.name == "variable" && parent == "world") {
    kind = NameKind::kVariable;
    return e.Find("name");
  }
  declaration = false;
  if (e.name == "var") {
    kind = NameKind::kVariable;
    return e.Find("name");
  }
  const XmlAttribute* ref = e.Find("ref");
  if (ref == nullptr) return nullptr;
  if (e.name == "completed" || e.name == "dependency") {
    kind = NameKind::kGoal;
    return ref->value == "this" ? nullptr : ref;
  }
  kind = NameKind::kDefinition;
  return ref->value == "target" ? nullptr : ref;
}

// The site element `i` of `outline` declares or uses, if any.
std::optional<NameSite> SiteOf(const XmlOutline& outline, uint32_t i) {
  const XmlElement& e = outline.elements[i];
  NameKind kind{};
  bool declaration = false;
  const XmlAttribute* a = Classify(outline, e, kind, declaration);
  if (a == nullptr || !a->has_value) return std::nullopt;
  return NameSite{kind, a->value, a->value_begin, a->value_end, declaration, i};
}

}  // namespace

void NameIndex::Shift(size_t from, ptrdiff_t delta) {
  for (NameSite& site : sites_) {
    if (site.begin >= from)
      site.begin = static_cast<size_t>(site.begin + delta);
    if (site.end >= from) site.end = static_cast<size_t>(site.end + delta);
  }
}

const NameSite* NameIndex::At(size_t offset) const {
  // Sites are in document order and do not overlap.
  auto it = std::upper_bound(
      sites_.begin(), sites_.end(), offset,
      [](size_t o, const NameSite& site) { return o < site.begin; });
  if (it == sites_.begin()) return nullptr;
  --it;
  return offset <= it->end ? &*it : nullptr;
}

const NameSite* NameIndex::Declaration(NameKind kind,
                                       std::string_view name) const {
  for (const NameSite& site : sites_) {
    if (site.declaration && site.kind == kind && site.name == name) {
      return &site;
    }
  }
  return nullptr;
}

std::vector<const NameSite*> NameIndex::Sites(NameKind kind,
                                              std::string_view name) const {
  std::vector<const NameSite*> out;
  for (const NameSite& site : sites_) {
    if (site.kind == kind && site.name == name) out.push_back(&site);
  }
  return out;
}

std::vector<std::string> NameIndex::Declared(NameKind kind) const {
  std::vector<std::string> out;
  std::unordered_set<std::string> seen;
  for (const NameSite& site : sites_) {
    if (site.declaration && site.kind == kind &&
        seen.insert(site.name).second) {
      out.push_back(site.name);
    }
  }
  return out;
}

void NameIndex::Reindex(const XmlOutline& outline, uint32_t element,
                        size_t from, ptrdiff_t delta) {
  Shift(from, delta);
  // Sites are in element order: the element's own one, if any, is here.
  auto it = std::lower_bound(
      sites_.begin(), sites_.end(), element,
      [](const NameSite& site, uint32_t e) { return site.element < e; });
  if (it != sites_.end() && it->element == element) it = sites_.erase(it);
  std::optional<NameSite> site = SiteOf(outline, element);
  if (site) sites_.insert(it, std::move(*site));
}

NameIndex IndexNames(const XmlOutline& outline) {
  NameIndex index;
  for (uint32_t i = 0; i < outline.elements.size(); ++i) {
    std::optional<NameSite> site = SiteOf(outline, i);
    if (site) index.sites_.push_back(std::move(*site));
  }
  return index;
}

std::string_view NameKindText(NameKind kind) {
  switch (kind) {
    case NameKind::kGoal:
      return "goal";
    case NameKind::kDefinition:
      return "definition";
    case NameKind::kVariable:
      return "world variable";
  }
  return "name";
}

}  // namespace biimaps::lsp
