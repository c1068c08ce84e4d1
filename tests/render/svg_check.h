// SPDX-License-Identifier: Apache-2.0
// Reading back the SVG that Graphviz made: well-formed XML (tinyxml2) and
// the text a reader sees or hovers (node text and tooltips).
#ifndef BIIMAPS_TESTS_RENDER_SVG_CHECK_H_
#define BIIMAPS_TESTS_RENDER_SVG_CHECK_H_

#include <tinyxml2.h>

#include <string>
#include <vector>

#include "compiler/plan.h"

namespace biimaps::render::testing {

// Every <text> and every xlink:title of the SVG, one a line; sets `ok`
// to whether the SVG parsed and its root is <svg>.
inline std::string SvgText(const std::string& svg, bool& ok) {
  tinyxml2::XMLDocument doc;
  ok = doc.Parse(svg.data(), svg.size()) == tinyxml2::XML_SUCCESS &&
       doc.RootElement() != nullptr &&
       std::string(doc.RootElement()->Name()) == "svg";
  std::string text;
  if (!ok) return text;
  std::vector<const tinyxml2::XMLElement*> stack{doc.RootElement()};
  while (!stack.empty()) {
    const tinyxml2::XMLElement* e = stack.back();
    stack.pop_back();
    if (const char* title = e->Attribute("xlink:title"))
      text += std::string(title) + "\n";
    if (std::string(e->Name()) == "text" && e->GetText() != nullptr) {
      text += std::string(e->GetText()) + "\n";
    }
    for (auto* c = e->FirstChildElement(); c != nullptr;
         c = c->NextSiblingElement()) {
      stack.push_back(c);
    }
  }
  return text;
}

// The names of the plan's goals that `text` lacks.
inline std::vector<std::string> MissingNames(const Plan& plan,
                                             const std::string& text) {
  std::vector<std::string> missing;
  for (const Goal& goal : plan.goals) {
    if (text.find(goal.name) == std::string::npos) missing.push_back(goal.name);
  }
  return missing;
}

inline bool IsPng(const std::string& bytes) {
  return bytes.starts_with(std::string("\x89PNG\r\n\x1a\n", 8));
}

}  // namespace biimaps::render::testing

#endif  // BIIMAPS_TESTS_RENDER_SVG_CHECK_H_
