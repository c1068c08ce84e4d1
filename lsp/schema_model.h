// SPDX-License-Identifier: Apache-2.0
// The plan language's XSD (schema/biimaps.xsd, as built in) read as a
// model for the editor: which child elements and attributes each element
// may have, the enumerated values of an attribute, and the xs:documentation
// of each. It reads the subset of XSD the plan schema uses (sequence,
// choice, group, complexContent extension, named and inline types).
#ifndef BIIMAPS_LSP_SCHEMA_MODEL_H_
#define BIIMAPS_LSP_SCHEMA_MODEL_H_

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace biimaps::lsp {

struct SchemaAttribute {
  std::string name;
  std::string doc;                  // its own, else its simple type's
  std::vector<std::string> values;  // enumerated values; booleans too
  bool required = false;
};

struct SchemaElement {
  std::string name;
  std::string doc;  // its own, else its type's
  uint32_t type = UINT32_MAX;
};

struct SchemaType {
  std::vector<SchemaElement> children;  // in schema order, no repeats
  std::vector<SchemaAttribute> attributes;
};

class SchemaModel {
 public:
  explicit SchemaModel(std::string_view xsd);
  // The model of the built-in plan schema, built once.
  static const SchemaModel& Plan();

  // The declaration of the element reached by `path` (element names from
  // the document's root down), or nullptr when the schema has no such
  // place.
  [[nodiscard]] const SchemaElement* Resolve(
      std::span<const std::string> path) const;
  [[nodiscard]] const SchemaType& TypeOf(const SchemaElement& e) const;
  [[nodiscard]] const std::vector<SchemaElement>& roots() const {
    return roots_;
  }

 private:
  friend class SchemaReader;
  std::vector<SchemaType> types_;
  std::vector<SchemaElement> roots_;
};

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_SCHEMA_MODEL_H_
