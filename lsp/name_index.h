// SPDX-License-Identifier: Apache-2.0
// The names a plan declares and uses, found in the tolerant outline, so
// definition, references and rename work on a document that does not
// parse. Goals are declared by <goal name> (static and template goals) and
// used by ref on <completed> and <dependency>; definitions are declared by
// <number>/<coordinate> inside <definitions> and used by ref on operands
// (ref="target" is the discovered target, no definition); world variables
// are declared by <variable> inside <world> and used by <var name>.
#ifndef BIIMAPS_LSP_NAME_INDEX_H_
#define BIIMAPS_LSP_NAME_INDEX_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lsp/xml_outline.h"

namespace biimaps::lsp {

enum class NameKind { kGoal, kDefinition, kVariable };

struct NameSite {
  NameKind kind = NameKind::kGoal;
  std::string name;  // decoded
  size_t begin = 0;  // the attribute value, inside the quotes
  size_t end = 0;
  bool declaration = false;
  uint32_t element = kNoElement;
};

class NameIndex {
 public:
  // The site whose value holds `offset` (its ends included), or nullptr.
  [[nodiscard]] const NameSite* At(size_t offset) const;
  // The first declaration of kind/name, or nullptr.
  [[nodiscard]] const NameSite* Declaration(NameKind kind,
                                            std::string_view name) const;
  // Every site of kind/name, declarations included, in document order.
  [[nodiscard]] std::vector<const NameSite*> Sites(NameKind kind,
                                                   std::string_view name) const;
  // The declared names of a kind, in document order, without repeats.
  [[nodiscard]] std::vector<std::string> Declared(NameKind kind) const;
  [[nodiscard]] const std::vector<NameSite>& sites() const { return sites_; }
  // Moves every offset at or past `from` by `delta`: the index of a text
  // where one attribute value that is no name or ref (lsp/incremental.h)
  // ending at `from` changed length by `delta`.
  void Shift(size_t from, ptrdiff_t delta);
  // Makes the index of the old outline that of `outline`, the old one
  // after PatchOutline of an edit of one value of element `element` that
  // ended at `from` and changed length by `delta`: every other site moves
  // with Shift, and the element's own site is classified again from
  // `outline`. Exact because IndexNames gives each element at most one
  // site, from that element's name, its parent's name and its attributes
  // alone, in element order.
  void Reindex(const XmlOutline& outline, uint32_t element, size_t from,
               ptrdiff_t delta);

 private:
  friend NameIndex IndexNames(const XmlOutline& outline);
  std::vector<NameSite> sites_;  // document order
};

[[nodiscard]] NameIndex IndexNames(const XmlOutline& outline);

// "goal", "definition", "world variable".
[[nodiscard]] std::string_view NameKindText(NameKind kind);

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_NAME_INDEX_H_
