// SPDX-License-Identifier: Apache-2.0
// Attribute values as the plan language reads them: XML Schema's
// lexical forms (whitespace trimmed, INF/NaN, out-of-range literals as
// the schema rounds them), and the attributes of one element looked up by
// name. Internal to the plan builder (compiler/plan_builder.cc,
// compiler/plan_resolve.cc).
#ifndef BIIMAPS_COMPILER_ATTRIBUTE_VALUES_H_
#define BIIMAPS_COMPILER_ATTRIBUTE_VALUES_H_

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "compiler/plan.h"
#include "compiler/plan_builder.h"

namespace biimaps {

// `s` without leading and trailing XML whitespace (space, tab, CR, LF).
[[nodiscard]] std::string_view Trim(std::string_view s);

// An xs:double: trimmed, an optional '+', INF, -INF, NaN; a literal out of
// range is ±infinity (magnitude at least 1) or ±0, as XML Schema rounds
// it. nullopt when it is not a double.
[[nodiscard]] std::optional<double> ParseDouble(std::string_view text);
// An unsigned decimal (trimmed, optional '+'); nullopt when it is not one
// or does not fit 64 bits.
[[nodiscard]] std::optional<uint64_t> ParseUnsigned(std::string_view text);
// An xs:boolean: true, false, 1, 0 (trimmed).
[[nodiscard]] std::optional<bool> ParseBool(std::string_view text);
// A comparison: eq, ne, lt, le, gt, ge.
[[nodiscard]] std::optional<CompareOp> ParseOp(std::string_view text);

// The attributes of one element, looked up by name.
class Attributes {
 public:
  explicit Attributes(std::span<const XmlAttribute> attrs) : attrs_(attrs) {}
  [[nodiscard]] std::optional<std::string_view> Get(
      std::string_view name) const {
    for (const XmlAttribute& a : attrs_) {
      if (a.name == name) return a.value;
    }
    return std::nullopt;
  }
  [[nodiscard]] std::span<const XmlAttribute> all() const { return attrs_; }
  [[nodiscard]] std::string String(std::string_view name) const {
    return std::string(Get(name).value_or(""));
  }
  [[nodiscard]] std::optional<double> Double(std::string_view name) const {
    auto v = Get(name);
    return v ? ParseDouble(*v) : std::nullopt;
  }
  [[nodiscard]] std::optional<uint64_t> Unsigned(std::string_view name) const {
    auto v = Get(name);
    return v ? ParseUnsigned(*v) : std::nullopt;
  }
  [[nodiscard]] bool Bool(std::string_view name, bool fallback) const {
    auto v = Get(name);
    return v ? ParseBool(*v).value_or(fallback) : fallback;
  }

 private:
  std::span<const XmlAttribute> attrs_;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_ATTRIBUTE_VALUES_H_
