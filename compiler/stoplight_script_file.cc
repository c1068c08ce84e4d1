// SPDX-License-Identifier: Apache-2.0
#include "compiler/stoplight_script_file.h"

#include <fmt/format.h>

#include "compiler/xml_document.h"

namespace biimaps {

std::string_view ScriptRoleName(ScriptRole role) {
  switch (role) {
    case ScriptRole::kSurvey:
      return "survey";
    case ScriptRole::kInspect:
      return "inspect";
    case ScriptRole::kBoth:
      return "both";
  }
  return "survey";
}

namespace {

// The schema has checked structure and values by the time a parse ends
// without errors, so this only collects; on an invalid document what it
// collected is dropped. Depth is capped (the schema allows three levels)
// so that a hostile document cannot nest without end before xerces
// notices.
class ScriptContent : public XmlContentHandler {
 public:
  ScriptContent(StoplightScriptFile& out, DiagnosticSink& sink)
      : out_(out), sink_(sink) {}

  bool StartElement(std::string_view name,
                    std::span<const XmlAttribute> attributes,
                    const ElementSite& site) override {
    if (++depth_ > kMaxDepth) {
      sink_.Report(MakeDiagnostic<Code::kLimitExceeded>(
          out_.file, site.loc(), "element nesting",
          fmt::format("{} levels in a stoplight script", kMaxDepth)));
      return false;
    }
    if (name == "stoplight-script") {
      out_.loc = site.loc();
    } else if (name == "vehicle" && depth_ == 2) {
      ScriptVehicleEntry& v = out_.vehicles.emplace_back();
      v.loc = site.loc();
      v.name_loc = site.AttributeLoc("name");
      v.role_loc = site.AttributeLoc("role");
      for (const XmlAttribute& a : attributes) {
        if (a.name == "name") v.name = a.value;
        if (a.name == "role") v.role = ParseRole(a.value);
      }
    } else if ((name == "goal" || name == "stoplight") && depth_ == 3 &&
               !out_.vehicles.empty()) {
      ScriptStepEntry& step = out_.vehicles.back().steps.emplace_back();
      step.stoplight = name == "stoplight";
      step.loc = site.loc();
      step.ref_loc = site.AttributeLoc("ref");
      for (const XmlAttribute& a : attributes) {
        if (a.name == "ref") step.ref = a.value;
      }
    }
    return true;
  }
  void EndElement() override { --depth_; }

 private:
  static constexpr int kMaxDepth = 8;

  static ScriptRole ParseRole(std::string_view text) {
    if (text == "inspect") return ScriptRole::kInspect;
    if (text == "both") return ScriptRole::kBoth;
    return ScriptRole::kSurvey;
  }

  StoplightScriptFile& out_;
  DiagnosticSink& sink_;
  int depth_ = 0;
};

}  // namespace

std::optional<StoplightScriptFile> ParseStoplightScript(std::string_view xml,
                                                        std::string file,
                                                        std::string_view xsd,
                                                        DiagnosticSink& sink) {
  StoplightScriptFile script;
  script.file = std::move(file);
  FrontEndLimits limits;
  limits.max_file_bytes = kMaxStoplightScriptBytes;
  ErrorCounter counter(sink);
  ScriptContent content(script, counter);
  const bool valid = ParseValidatedXml(
      xml, script.file, xsd, limits,
      "a stoplight script starts with a <stoplight-script> element", content,
      counter);
  if (!valid || counter.errors() > 0) return std::nullopt;
  return script;
}

StoplightScriptLoad LoadStoplightScriptFile(const std::string& path,
                                            std::string_view xsd,
                                            DiagnosticSink& sink) {
  StoplightScriptLoad result;
  std::string bytes;
  bool too_large = false;
  result.status =
      ReadFileBytes(path, kMaxStoplightScriptBytes, bytes, too_large);
  if (!result.status.ok()) return result;
  if (too_large) {
    sink.Report(MakeDiagnostic<Code::kLimitExceeded>(
        path, SourceLoc{}, "file size",
        fmt::format("{} bytes", kMaxStoplightScriptBytes)));
    return result;
  }
  result.script = ParseStoplightScript(bytes, path, xsd, sink);
  return result;
}

}  // namespace biimaps
