// SPDX-License-Identifier: Apache-2.0
// The visual language of biimaps diagrams, in one place: colours and
// glyphs shared by the goal nodes and the legend that explains them.
// Internal to render/. docs/render.md describes the same table in words.
#ifndef BIIMAPS_RENDER_DOT_STYLE_H_
#define BIIMAPS_RENDER_DOT_STYLE_H_

#include <cstddef>
#include <string_view>

#include "compiler/diagnostic.h"

namespace biimaps::render::style {

inline constexpr std::string_view kFont = "Helvetica";

inline constexpr std::string_view kInk = "#2c3e50";       // borders, text
inline constexpr std::string_view kMuted = "#5d6d7e";     // secondary text
inline constexpr std::string_view kTreeEdge = "#7b8a8b";  // hierarchy lines
inline constexpr std::string_view kGoalFill = "#eaf1fb";
inline constexpr std::string_view kRootFill = "#d4e3f5";
inline constexpr std::string_view kOperationBorder = "#95a5a6";
inline constexpr std::string_view kFloatingFill = "#fdebd0";
inline constexpr std::string_view kFloatingInk = "#ba4a00";
inline constexpr std::string_view kTemplateFill = "#e9f7ef";
inline constexpr std::string_view kTemplateInk = "#1e8449";
inline constexpr std::string_view kContextFill = "#f4f6f7";
inline constexpr std::string_view kContextInk = "#99a3a4";
inline constexpr std::string_view kFoldedFill = "#f2f3f4";
inline constexpr std::string_view kDependency = "#1f618d";
inline constexpr std::string_view kLockFill = "#2c3e50";
inline constexpr std::string_view kErrorInk = "#c0392b";
inline constexpr std::string_view kErrorFill = "#fadbd8";
inline constexpr std::string_view kWarningInk = "#b9770e";
inline constexpr std::string_view kWarningFill = "#fcf3cf";
inline constexpr std::string_view kNoteInk = "#2471a3";

inline constexpr std::string_view kLockPenWidth = "3";  // execution lock
inline constexpr std::string_view kMarkPenWidth = "2";  // lint finding

// Code points of wrapped label lines.
inline constexpr size_t kNameWidth = 28;
inline constexpr size_t kTextWidth = 40;

inline std::string_view MarkInk(Severity severity) {
  switch (severity) {
    case Severity::kError:
      return kErrorInk;
    case Severity::kWarning:
      return kWarningInk;
    case Severity::kNote:
      break;
  }
  return kNoteInk;
}

inline std::string_view MarkGlyph(Severity severity) {
  switch (severity) {
    case Severity::kError:
      return "✖";
    case Severity::kWarning:
      return "⚠";
    case Severity::kNote:
      break;
  }
  return "ℹ";
}

}  // namespace biimaps::render::style

#endif  // BIIMAPS_RENDER_DOT_STYLE_H_
