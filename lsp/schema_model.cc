// SPDX-License-Identifier: Apache-2.0
#include "lsp/schema_model.h"

#include <map>

#include "lsp/xml_outline.h"
#include "schema/plan_schema.h"

namespace biimaps::lsp {

// Builds a SchemaModel from the XSD's outline.
class SchemaReader {
 public:
  SchemaReader(std::string_view xsd, SchemaModel& model)
      : xsd_(xsd), outline_(ScanOutline(xsd)), model_(model) {}

  void Run() {
    if (outline_.roots.empty()) return;
    const XmlElement& schema = outline_.elements[FirstRoot()];
    for (uint32_t c : schema.children) {
      const XmlElement& e = outline_.elements[c];
      const XmlAttribute* name = e.Find("name");
      if (name == nullptr) continue;
      if (e.name == "xs:complexType") complex_[name->value] = c;
      if (e.name == "xs:simpleType") simple_[name->value] = c;
      if (e.name == "xs:group") groups_[name->value] = c;
    }
    for (uint32_t c : schema.children) {
      if (outline_.elements[c].name == "xs:element") {
        model_.roots_.push_back(Element(c));
      }
    }
  }

 private:
  [[nodiscard]] uint32_t FirstRoot() const {
    for (uint32_t r : outline_.roots) {
      if (outline_.elements[r].name == "xs:schema") return r;
    }
    return outline_.roots.front();
  }

  [[nodiscard]] const XmlElement& At(uint32_t i) const {
    return outline_.elements[i];
  }

  [[nodiscard]] uint32_t Child(uint32_t parent, std::string_view name) const {
    for (uint32_t c : At(parent).children) {
      if (At(c).name == name) return c;
    }
    return kNoElement;
  }

  // The whitespace-collapsed text of the xs:documentation under
  // xs:annotation of `e`, or "".
  [[nodiscard]] std::string Doc(uint32_t e) const {
    uint32_t annotation = Child(e, "xs:annotation");
    if (annotation == kNoElement) return "";
    uint32_t doc = Child(annotation, "xs:documentation");
    if (doc == kNoElement) return "";
    std::string_view raw =
        xsd_.substr(At(doc).tag_end, At(doc).end - At(doc).tag_end);
    size_t close = raw.rfind("</");
    if (close != std::string_view::npos) raw = raw.substr(0, close);
    std::string out;
    for (char c : DecodeXmlText(raw)) {
      bool space = c == ' ' || c == '\n' || c == '\t' || c == '\r';
      if (space) {
        if (!out.empty() && out.back() != ' ') out += ' ';
      } else {
        out += c;
      }
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
  }

  static std::string Value(const XmlElement& e, std::string_view name) {
    const XmlAttribute* a = e.Find(name);
    return a == nullptr ? "" : a->value;
  }

  SchemaElement Element(uint32_t e) {
    SchemaElement element;
    element.name = Value(At(e), "name");
    element.doc = Doc(e);
    std::string type = Value(At(e), "type");
    if (!type.empty()) {
      auto it = complex_.find(type);
      if (it != complex_.end()) {
        element.type = Type(it->second);
        if (element.doc.empty()) element.doc = Doc(it->second);
      } else {
        element.type = Empty();
      }
    } else {
      uint32_t inline_type = Child(e, "xs:complexType");
      element.type = inline_type == kNoElement ? Empty() : Type(inline_type);
    }
    return element;
  }

  uint32_t Empty() {
    if (empty_ == UINT32_MAX) {
      empty_ = static_cast<uint32_t>(model_.types_.size());
      model_.types_.emplace_back();
    }
    return empty_;
  }

  // The type of the xs:complexType at `e`, built once (types refer to
  // themselves: a goal holds goals).
  uint32_t Type(uint32_t e) {
    auto it = built_.find(e);
    if (it != built_.end()) return it->second;
    auto index = static_cast<uint32_t>(model_.types_.size());
    built_[e] = index;
    model_.types_.emplace_back();
    SchemaType type;
    Collect(e, type);
    model_.types_[index] = std::move(type);
    return index;
  }

  // Children and attributes under `e`, through the model groups.
  void Collect(uint32_t e, SchemaType& type) {
    for (uint32_t c : At(e).children) {
      const std::string& name = At(c).name;
      if (name == "xs:sequence" || name == "xs:choice" || name == "xs:all" ||
          name == "xs:complexContent") {
        Collect(c, type);
      } else if (name == "xs:extension") {
        auto base = complex_.find(Value(At(c), "base"));
        if (base != complex_.end()) Collect(base->second, type);
        Collect(c, type);
      } else if (name == "xs:group") {
        auto group = groups_.find(Value(At(c), "ref"));
        if (group != groups_.end()) Collect(group->second, type);
      } else if (name == "xs:element") {
        AddChild(Element(c), type);
      } else if (name == "xs:attribute") {
        type.attributes.push_back(Attribute(c));
      }
    }
  }

  static void AddChild(SchemaElement child, SchemaType& type) {
    for (const SchemaElement& e : type.children) {
      if (e.name == child.name) return;
    }
    type.children.push_back(std::move(child));
  }

  SchemaAttribute Attribute(uint32_t e) {
    SchemaAttribute attribute;
    attribute.name = Value(At(e), "name");
    attribute.required = Value(At(e), "use") == "required";
    attribute.doc = Doc(e);
    std::string type = Value(At(e), "type");
    uint32_t simple = Child(e, "xs:simpleType");
    if (type == "xs:boolean") {
      attribute.values = {"true", "false"};
    } else if (auto it = simple_.find(type); it != simple_.end()) {
      simple = it->second;
      if (attribute.doc.empty()) attribute.doc = Doc(simple);
    }
    if (simple != kNoElement) Enumerations(simple, attribute.values);
    return attribute;
  }

  void Enumerations(uint32_t e, std::vector<std::string>& out) const {
    for (uint32_t c : At(e).children) {
      if (At(c).name == "xs:enumeration") {
        out.push_back(Value(At(c), "value"));
      } else {
        Enumerations(c, out);
      }
    }
  }

  std::string_view xsd_;
  XmlOutline outline_;
  SchemaModel& model_;
  std::map<std::string, uint32_t> complex_;
  std::map<std::string, uint32_t> simple_;
  std::map<std::string, uint32_t> groups_;
  std::map<uint32_t, uint32_t> built_;
  uint32_t empty_ = UINT32_MAX;
};

SchemaModel::SchemaModel(std::string_view xsd) {
  SchemaReader(xsd, *this).Run();
}

const SchemaModel& SchemaModel::Plan() {
  static const SchemaModel model(schema::PlanSchema());
  return model;
}

const SchemaElement* SchemaModel::Resolve(
    std::span<const std::string> path) const {
  const std::vector<SchemaElement>* level = &roots_;
  const SchemaElement* found = nullptr;
  for (const std::string& name : path) {
    found = nullptr;
    for (const SchemaElement& e : *level) {
      if (e.name == name) found = &e;
    }
    if (found == nullptr) return nullptr;
    level = &TypeOf(*found).children;
  }
  return found;
}

const SchemaType& SchemaModel::TypeOf(const SchemaElement& e) const {
  static const SchemaType kEmpty;
  return e.type < types_.size() ? types_[e.type] : kEmpty;
}

}  // namespace biimaps::lsp
