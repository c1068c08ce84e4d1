// SPDX-License-Identifier: Apache-2.0
#include "compiler/attribute_values.h"

#include <charconv>
#include <cmath>

namespace biimaps {
namespace {

// A decimal literal that std::from_chars found out of range: ±infinity
// when its magnitude is at least 1, else ±0 (XML Schema 1.1 rounds a
// lexical double to the nearest value, infinities included).
double OutOfRangeDouble(std::string_view text) {
  const bool negative = text.front() == '-';
  if (negative) text.remove_prefix(1);
  size_t e = text.find_first_of("eE");
  std::string_view mantissa = text.substr(0, e);
  int64_t exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view digits = text.substr(e + 1);
    bool minus = !digits.empty() && digits.front() == '-';
    if (!digits.empty() && (digits.front() == '-' || digits.front() == '+'))
      digits.remove_prefix(1);
    uint64_t magnitude = 0;
    auto [ptr, ec] = std::from_chars(digits.data(),
                                     digits.data() + digits.size(), magnitude);
    (void)ptr;
    if (ec != std::errc() || magnitude > (uint64_t{1} << 40))
      magnitude = uint64_t{1} << 40;
    exponent = minus ? -static_cast<int64_t>(magnitude)
                     : static_cast<int64_t>(magnitude);
  }
  // The power of ten of the first non-zero digit.
  size_t point = mantissa.find('.');
  if (point == std::string_view::npos) point = mantissa.size();
  size_t first = mantissa.find_first_of("123456789");
  int64_t order =
      first < point ? static_cast<int64_t>(point - first) - 1
                    : static_cast<int64_t>(point) - static_cast<int64_t>(first);
  const bool overflow =
      first != std::string_view::npos && order + exponent >= 0;
  const double magnitude = overflow ? HUGE_VAL : 0.0;
  return negative ? -magnitude : magnitude;
}

}  // namespace

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' ||
                        s.front() == '\n' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' ||
                        s.back() == '\n' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

// xs:double: decimal or scientific notation, INF, -INF, NaN.
std::optional<double> ParseDouble(std::string_view text) {
  text = Trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text == "INF") return HUGE_VAL;
  if (text == "-INF") return -HUGE_VAL;
  if (text == "NaN") return std::nan("");
  double value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(),
                                   value, std::chars_format::general);
  if (end != text.data() + text.size() || text.empty()) return std::nullopt;
  // A literal beyond the range of doubles (1e400, 1e-400) is a valid
  // xs:double; it means the nearest one, not "absent" (which would
  // silently give the attribute its default).
  if (ec == std::errc::result_out_of_range) return OutOfRangeDouble(text);
  if (ec != std::errc()) return std::nullopt;
  // from_chars also takes "inf"/"nan" spelled otherwise; xs:double does not.
  if (!std::isfinite(value) &&
      text.find_first_of("iInN") != std::string_view::npos) {
    return std::nullopt;
  }
  return value;
}

std::optional<uint64_t> ParseUnsigned(std::string_view text) {
  text = Trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  uint64_t value = 0;
  auto [end, ec] =
      std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
    return std::nullopt;
  }
  return value;
}

std::optional<bool> ParseBool(std::string_view text) {
  text = Trim(text);
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  return std::nullopt;
}

std::optional<CompareOp> ParseOp(std::string_view text) {
  static constexpr std::pair<std::string_view, CompareOp> kOps[] = {
      {"eq", CompareOp::kEq}, {"ne", CompareOp::kNe}, {"lt", CompareOp::kLt},
      {"le", CompareOp::kLe}, {"gt", CompareOp::kGt}, {"ge", CompareOp::kGe}};
  for (const auto& [name, op] : kOps) {
    if (text == name) return op;
  }
  return std::nullopt;
}

}  // namespace biimaps
