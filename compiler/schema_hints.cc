// SPDX-License-Identifier: Apache-2.0
#include "compiler/schema_hints.h"

#include <map>
#include <mutex>
#include <set>
#include <utility>

#include "compiler/spelling.h"

namespace biimaps {
namespace {

// The quoted word after `head` at the start of `text`, or "".
std::string_view Quoted(std::string_view text, std::string_view head) {
  if (text.substr(0, head.size()) != head) return {};
  size_t end = text.find('\'', head.size());
  if (end == std::string_view::npos) return {};
  return text.substr(head.size(), end - head.size());
}

bool NameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
         (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.' || c == ':';
}

// Every `<xs:attribute name="..."` of `xsd`, found once per schema text
// (a file with 80,000 unknown attributes asks 80,000 times).
const std::set<std::string>& AttributeNames(std::string_view xsd) {
  static std::mutex mutex;
  static std::map<std::pair<const char*, size_t>, std::set<std::string>> cache;
  std::lock_guard lock(mutex);
  auto [it, fresh] = cache.try_emplace({xsd.data(), xsd.size()});
  if (!fresh) return it->second;
  constexpr std::string_view kTag = "<xs:attribute name=\"";
  for (size_t at = xsd.find(kTag); at != std::string_view::npos;
       at = xsd.find(kTag, at + 1)) {
    const size_t begin = at + kTag.size();
    const size_t end = xsd.find('"', begin);
    if (end == std::string_view::npos) break;
    it->second.emplace(xsd.substr(begin, end - begin));
  }
  return it->second;
}

}  // namespace

std::string SchemaNameHint(std::string_view message, std::string_view xsd) {
  if (std::string_view element = Quoted(message, "element '");
      !element.empty()) {
    constexpr std::string_view kModel = "is not allowed for content model '";
    const size_t model = message.find(kModel);
    if (model == std::string_view::npos) return {};
    ClosestName closest(element);
    std::string_view names = message.substr(model + kModel.size());
    for (size_t i = 0; i < names.size();) {
      size_t j = i;
      while (j < names.size() && NameChar(names[j])) ++j;
      if (j > i) closest.Consider(names.substr(i, j - i));
      i = j + 1;
    }
    return closest.DidYouMean();
  }
  if (std::string_view attribute = Quoted(message, "attribute '");
      !attribute.empty() && message.find("' is not declared for element '") !=
                                std::string_view::npos) {
    ClosestName closest(attribute);
    for (const std::string& name : AttributeNames(xsd)) closest.Consider(name);
    return closest.DidYouMean();
  }
  return {};
}

bool SchemaHintSink::Holds(const Diagnostic& d) {
  if (d.code != Code::kSchemaViolation) return false;
  const std::string_view message = d.message;
  std::string_view element =
      Quoted(message, "no declaration found for element '");
  if (!element.empty()) {
    if (!held_.empty()) Flush();  // a different element's
    held_element_ = std::string(element);
    return true;
  }
  if (held_.empty() || d.loc != held_.front().loc) return false;
  constexpr std::string_view kFor = "' is not declared for element '";
  if (Quoted(message, "attribute '").empty()) return false;
  const size_t at = message.find(kFor);
  return at != std::string_view::npos &&
         message.substr(at + kFor.size()) == held_element_ + "'";
}

void SchemaHintSink::Report(Diagnostic diagnostic) {
  if (Holds(diagnostic)) {
    held_.push_back(std::move(diagnostic));
    return;
  }
  if (!held_.empty() && diagnostic.code == Code::kSchemaViolation &&
      diagnostic.loc == held_.front().loc &&
      Quoted(diagnostic.message, "element '") == held_element_ &&
      diagnostic.message.find("' is not allowed for content model '") !=
          std::string::npos) {
    held_.clear();  // the content model error says it all
  }
  Flush();
  Pass(std::move(diagnostic));
}

void SchemaHintSink::Flush() {
  std::vector<Diagnostic> held;
  held.swap(held_);
  for (Diagnostic& d : held) Pass(std::move(d));
}

void SchemaHintSink::Pass(Diagnostic d) {
  if (d.code == Code::kSchemaViolation && d.help.empty()) {
    d.help = SchemaNameHint(d.message, xsd_);
  }
  next_.Report(std::move(d));
}

}  // namespace biimaps
