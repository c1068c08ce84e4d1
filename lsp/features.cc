// SPDX-License-Identifier: Apache-2.0
#include "lsp/features.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <optional>

#include "compiler/rule_help.h"
#include "compiler/source_loc.h"
#include "compiler/xml_escape.h"
#include "lint/fixes.h"
#include "lsp/format.h"
#include "lsp/schema_model.h"
#include "lsp/uri.h"

namespace biimaps::lsp {
namespace {

size_t OffsetParam(const FeatureContext& c, const Json& params) {
  return c.document.lines().OffsetOf(PositionFromJson(params.at("position")),
                                     c.encoding);
}

Json RangeOfBytes(const FeatureContext& c, size_t begin, size_t end) {
  return RangeJson(c.document.lines().RangeOf(begin, end, c.encoding));
}

Json LocationOf(const FeatureContext& c, const NameSite& site) {
  return {{"uri", c.document.uri()},
          {"range", RangeOfBytes(c, site.begin, site.end)}};
}

// The plan's goal declared by `site` (a goal declaration), or kNone.
GoalIndex GoalOfDeclaration(const Analysis& a, const NameSite* site) {
  if (site == nullptr || !a.plan) return kNone;
  auto it = a.goal_at.find(a.outline.elements[site->element].begin);
  return it == a.goal_at.end() ? kNone : it->second;
}

// The goals named by kCompleted expressions under `root`, and the world
// variables read by kVar ones.
void CollectRefs(const Plan& plan, ExprIndex root,
                 std::vector<std::string>& out) {
  std::vector<ExprIndex> stack{root};
  while (!stack.empty()) {
    const Expr& e = plan.exprs[stack.back()];
    stack.pop_back();
    if (e.kind == ExprKind::kCompleted && !e.is_this) {
      out.push_back("`" + e.ref + "`");
    } else if (e.kind == ExprKind::kVar) {
      if (e.variable != kNone) {
        out.push_back("`" + plan.variables[e.variable].name + "`");
      }
    } else if (e.kind == ExprKind::kMessage) {
      out.push_back("message `" + e.text + "`");
    }
    for (ExprIndex child : e.children) stack.push_back(child);
  }
}

std::string Joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

std::string GoalHover(const Analysis& a, GoalIndex g) {
  const Plan& plan = *a.plan;
  const Goal& goal = plan.goals[g];
  if (!a.priority) a.priority = std::make_unique<EffectivePriority>(plan);
  std::string out = fmt::format("**goal** `{}`\n\n", goal.name);
  out += fmt::format("- id: {}{}\n", goal.id,
                     goal.in_template   ? " (offset in each target's block)"
                     : goal.explicit_id ? " (explicit)"
                                        : "");
  out += fmt::format(
      "- priority: {}; effective priority: rank {} of {} "
      "(0 is preferred)\n",
      a.priority->PriorityOf(g), a.priority->Rank(g), a.priority->rank_count());
  std::vector<std::string> locks;
  if (goal.execution_lock) locks.emplace_back("execution");
  if (goal.completion_lock) locks.emplace_back("completion");
  out += "- locks: " + (locks.empty() ? "none" : Joined(locks)) + "\n";
  std::vector<std::string> waits;
  for (ExprIndex d : goal.dependencies) CollectRefs(plan, d, waits);
  out += "- waits on: " + (waits.empty() ? "nothing" : Joined(waits)) + "\n";
  std::vector<std::string> world;
  for (ExprIndex c : goal.constraints) CollectRefs(plan, c, world);
  if (!world.empty()) out += "- constraints read: " + Joined(world) + "\n";
  if (goal.floating) out += "- floating\n";
  if (goal.parent != kNone) {
    out += "- parent: `" + plan.goals[goal.parent].name + "`\n";
  }
  return out;
}

std::string Number(double v) { return fmt::format("{}", v); }

std::string DefinitionHover(const Analysis& a, const std::string& name) {
  uint32_t d = a.plan ? FindDefinition(*a.plan, name) : kNone;
  if (d == kNone) return fmt::format("**definition** `{}`\n", name);
  const biimaps::Definition& def = a.plan->definitions[d];
  if (def.kind == biimaps::Definition::Kind::kNumber) {
    return fmt::format("**number definition** `{}` = {}\n", name,
                       Number(def.number));
  }
  return fmt::format("**coordinate definition** `{}` = ({}, {}, {})\n", name,
                     Number(def.coordinate.x), Number(def.coordinate.y),
                     Number(def.coordinate.z));
}

std::string VariableHover(const Analysis& a, const std::string& name) {
  uint32_t v = a.plan ? FindVariable(*a.plan, name) : kNone;
  if (v == kNone) return fmt::format("**world variable** `{}`\n", name);
  const WorldVariable& var = a.plan->variables[v];
  std::string out = fmt::format("**world variable** `{}`: {}", name,
                                var.type == VarType::kBool ? "bool" : "number");
  if (var.min) out += ", min " + Number(*var.min);
  if (var.max) out += ", max " + Number(*var.max);
  if (var.initial) out += ", initial " + Number(*var.initial);
  if (!var.source.empty()) out += ", published by `" + var.source + "`";
  return out + "\n";
}

std::string NameHover(const FeatureContext& c, const NameSite& site) {
  const Analysis& a = c.analysis;
  const NameSite* decl = a.names.Declaration(site.kind, site.name);
  std::string out;
  if (!site.declaration) {
    out =
        decl == nullptr
            ? fmt::format("reference to {} `{}`, which is not declared\n",
                          NameKindText(site.kind), site.name)
            : fmt::format(
                  "reference to {} `{}` (line {})\n\n", NameKindText(site.kind),
                  site.name,
                  c.document.lines().PositionOf(decl->begin, c.encoding).line +
                      1);
  }
  if (decl == nullptr) return out;
  if (site.kind == NameKind::kGoal) {
    GoalIndex g = GoalOfDeclaration(a, decl);
    if (g != kNone) return out + GoalHover(a, g);
    return out + fmt::format("**goal** `{}` (details once the plan parses)\n",
                             site.name);
  }
  if (site.kind == NameKind::kDefinition)
    return out + DefinitionHover(a, site.name);
  return out + VariableHover(a, site.name);
}

// The chain of element names from the root down to `e`.
std::vector<std::string> PathTo(const XmlOutline& outline, uint32_t e) {
  std::vector<std::string> path;
  for (; e != kNoElement; e = outline.elements[e].parent) {
    path.push_back(outline.elements[e].name);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// xs:documentation of the element or attribute name under the cursor.
std::string SchemaHover(const FeatureContext& c, size_t offset) {
  const XmlOutline& outline = c.analysis.outline;
  uint32_t e = outline.ElementAt(offset);
  if (e == kNoElement) return "";
  const XmlElement& element = outline.elements[e];
  if (offset >= element.tag_end && element.tag_closed) return "";
  const SchemaElement* decl = SchemaModel::Plan().Resolve(PathTo(outline, e));
  if (decl == nullptr) return "";
  if (offset <= element.name_end) {
    return fmt::format("**<{}>**{}{}\n", decl->name,
                       decl->doc.empty() ? "" : "\n\n", decl->doc);
  }
  for (const XmlAttribute& at : element.attributes) {
    if (offset < at.name_begin || offset > at.name_end) continue;
    for (const SchemaAttribute& sa :
         SchemaModel::Plan().TypeOf(*decl).attributes) {
      if (sa.name != at.name) continue;
      std::string out = fmt::format("**{}** of `<{}>`{}", sa.name, decl->name,
                                    sa.required ? " (required)" : "");
      if (!sa.values.empty()) out += ": one of " + Joined(sa.values);
      if (!sa.doc.empty()) out += "\n\n" + sa.doc;
      return out + "\n";
    }
  }
  return "";
}

// The explain text of every published diagnostic whose range holds
// `offset`.
std::string DiagnosticHover(const FeatureContext& c, size_t offset) {
  std::string out;
  const std::string& text = c.document.text();
  const LineMap& map = *c.analysis.locations;
  for (const Diagnostic& d : c.diagnostics) {
    if (!d.loc.valid()) continue;
    ByteRange r = ExtentAt(text, map.OffsetOf(d.loc));
    if (offset < r.begin || offset > r.end) continue;
    const Rule& rule = RuleOf(d.code);
    out += fmt::format("**{} {}**: {}\n\n", CodeName(d.code), rule.slug,
                       d.message);
    if (const RuleHelp* help = FindRuleHelp(d.code)) {
      out += std::string(help->explanation) + "\n\n";
      out += "Fix: " + std::string(help->fix) + "\n\n";
    }
  }
  return out;
}

const NameSite& SiteOrThrow(const FeatureContext& c, const Json& params) {
  const NameSite* site = c.analysis.names.At(OffsetParam(c, params));
  if (site == nullptr) {
    throw RequestError(kRequestFailed,
                       "no goal, definition or world variable name here");
  }
  return *site;
}

}  // namespace

Position PositionFromJson(const Json& json) {
  return {json.at("line").get<uint32_t>(),
          json.at("character").get<uint32_t>()};
}

Json PositionJson(Position p) {
  return {{"line", p.line}, {"character", p.character}};
}

Json RangeJson(Range r) {
  return {{"start", PositionJson(r.start)}, {"end", PositionJson(r.end)}};
}

std::string RuleLink(Code code, const std::string& doc_url) {
  // RuleDocsUri (compiler/rule_help.h) is the one place anchors are made;
  // a page given here replaces only the part before '#'.
  std::string uri = RuleDocsUri(code);
  if (doc_url.empty()) return uri;
  return doc_url + uri.substr(uri.find('#'));
}

Json DiagnosticJson(const Diagnostic& d, const Document& document,
                    const LineMap& map, PositionEncoding encoding,
                    const std::string& doc_url) {
  const std::string& text = document.text();
  auto range_of = [&](SourceLoc loc) {
    if (!loc.valid()) return RangeJson({});
    ByteRange r = ExtentAt(text, map.OffsetOf(loc));
    return RangeJson(document.lines().RangeOf(r.begin, r.end, encoding));
  };
  std::string message = d.message;
  Json related = Json::array();
  for (const Note& note : d.notes) {
    if (!note.loc.valid() || (!note.file.empty() && note.file != d.file)) {
      message += "\nnote: " + note.message;
      continue;
    }
    related.push_back(
        {{"location", {{"uri", document.uri()}, {"range", range_of(note.loc)}}},
         {"message", note.message}});
  }
  if (!d.help.empty()) message += "\nhelp: " + d.help;
  Json out = {{"range", range_of(d.loc)},
              {"severity", d.severity == Severity::kError     ? 1
                           : d.severity == Severity::kWarning ? 2
                                                              : 3},
              {"code", CodeName(d.code)},
              {"source", "biimaps"},
              {"message", message}};
  out["codeDescription"] = {{"href", RuleLink(d.code, doc_url)}};
  if (!related.empty()) out["relatedInformation"] = std::move(related);
  return out;
}

Json Hover(const FeatureContext& c, const Json& params) {
  const size_t offset = OffsetParam(c, params);
  std::string value;
  const NameSite* site = c.analysis.names.At(offset);
  if (site != nullptr) value = NameHover(c, *site);
  if (value.empty()) value = SchemaHover(c, offset);
  std::string diagnostics = DiagnosticHover(c, offset);
  if (!diagnostics.empty()) {
    value += (value.empty() ? "" : "\n---\n\n") + diagnostics;
  }
  if (value.empty()) return nullptr;
  Json out = {{"contents", {{"kind", "markdown"}, {"value", value}}}};
  if (site != nullptr) out["range"] = RangeOfBytes(c, site->begin, site->end);
  return out;
}

Json Definition(const FeatureContext& c, const Json& params) {
  const NameSite* site = c.analysis.names.At(OffsetParam(c, params));
  if (site == nullptr) return nullptr;
  const NameSite* decl = c.analysis.names.Declaration(site->kind, site->name);
  if (decl == nullptr) return nullptr;
  return LocationOf(c, *decl);
}

Json References(const FeatureContext& c, const Json& params) {
  const NameSite* site = c.analysis.names.At(OffsetParam(c, params));
  if (site == nullptr) return nullptr;
  bool with_declaration = true;
  if (params.contains("context") && params["context"].is_object()) {
    with_declaration = params["context"].value("includeDeclaration", true);
  }
  Json out = Json::array();
  size_t done = 0;
  for (const NameSite* s : c.analysis.names.Sites(site->kind, site->name)) {
    if (done++ % 1024 == 0) c.cancel.Check();
    if (s->declaration && !with_declaration) continue;
    out.push_back(LocationOf(c, *s));
  }
  return out;
}

Json PrepareRename(const FeatureContext& c, const Json& params) {
  const NameSite* site = c.analysis.names.At(OffsetParam(c, params));
  if (site == nullptr) return nullptr;
  return {{"range", RangeOfBytes(c, site->begin, site->end)},
          {"placeholder", site->name}};
}

Json Rename(const FeatureContext& c, const Json& params) {
  const NameSite& site = SiteOrThrow(c, params);
  const std::string new_name = params.at("newName").get<std::string>();
  if (std::all_of(new_name.begin(), new_name.end(), [](char ch) {
        return std::isspace(static_cast<unsigned char>(ch)) != 0;
      })) {
    throw RequestError(kRequestFailed, "a name may not be blank");
  }
  if (new_name == site.name) return {{"changes", Json::object()}};
  if ((site.kind == NameKind::kGoal && new_name == "this") ||
      (site.kind == NameKind::kDefinition && new_name == "target")) {
    throw RequestError(kRequestFailed,
                       "'" + new_name + "' is reserved in references");
  }
  if (c.analysis.names.Declaration(site.kind, new_name) != nullptr) {
    throw RequestError(
        kRequestFailed,
        fmt::format("{}: a {} named '{}' exists already",
                    site.kind == NameKind::kGoal ? "BIM101" : "name clash",
                    NameKindText(site.kind), new_name));
  }
  Json edits = Json::array();
  size_t done = 0;
  for (const NameSite* s : c.analysis.names.Sites(site.kind, site.name)) {
    if (done++ % 1024 == 0) c.cancel.Check();
    edits.push_back({{"range", RangeOfBytes(c, s->begin, s->end)},
                     {"newText", EscapeXml(new_name)}});
  }
  return {{"changes", {{c.document.uri(), std::move(edits)}}}};
}

Json Formatting(const FeatureContext& c, const Json& /*params*/) {
  // The client's tabSize and insertSpaces are not asked: the layout is
  // the canonical one, so every editor formats a plan the same way.
  const std::string& text = c.document.text();
  FormatResult formatted =
      FormatPlan(text, PathOfUri(c.document.uri()), c.cancel);
  if (!formatted.text) throw RequestError(kRequestFailed, formatted.error);
  if (*formatted.text == text) return Json::array();
  return Json::array({Json{{"range", RangeOfBytes(c, 0, text.size())},
                           {"newText", std::move(*formatted.text)}}});
}

Json DocumentSymbols(const FeatureContext& c) {
  // The goal tree: goals nest under their enclosing goal; <targets>,
  // <definitions>, <world> and <fleet> are containers of their own.
  const XmlOutline& outline = c.analysis.outline;
  std::vector<Json> built(outline.elements.size());
  std::vector<bool> is_symbol(outline.elements.size(), false);
  for (size_t i = 0; i < outline.elements.size(); ++i) {
    if (i % 1024 == 0) c.cancel.Check();
    const XmlElement& e = outline.elements[i];
    const XmlAttribute* name = e.Find("name");
    int kind = 0;
    std::string label;
    if (e.name == "goal") {
      kind = 12;  // Function: a goal does something
      label = name != nullptr && !name->value.empty() ? name->value : "(goal)";
    } else if (e.name == "targets" || e.name == "definitions" ||
               e.name == "world" || e.name == "fleet" || e.name == "plan") {
      kind = e.name == "plan" ? 2 : 3;  // Module, Namespace
      label = e.name == "plan" && name != nullptr ? name->value : e.name;
      if (label.empty()) label = e.name;
    } else if (name != nullptr &&
               (e.name == "vehicle" || e.name == "variable" ||
                ((e.name == "number" || e.name == "coordinate") &&
                 e.parent != kNoElement &&
                 outline.elements[e.parent].name == "definitions"))) {
      kind = e.name == "vehicle" ? 5 : e.name == "variable" ? 13 : 14;
      label = name->value.empty() ? e.name : name->value;
    }
    if (kind == 0) continue;
    is_symbol[i] = true;
    Json symbol = {{"name", label},
                   {"kind", kind},
                   {"range", RangeOfBytes(c, e.begin, e.end)},
                   {"selectionRange",
                    name != nullptr && name->has_value
                        ? RangeOfBytes(c, name->value_begin, name->value_end)
                        : RangeOfBytes(c, e.begin, e.name_end)},
                   {"children", Json::array()}};
    if (e.name != "goal" && e.name != "plan") symbol["detail"] = e.name;
    built[i] = std::move(symbol);
  }
  // Attach each symbol to its nearest symbol ancestor, in document order;
  // children have larger indices, so a backward pass completes them first.
  std::vector<std::vector<uint32_t>> kids(outline.elements.size());
  std::vector<uint32_t> top;
  for (uint32_t i = 0; i < outline.elements.size(); ++i) {
    if (!is_symbol[i]) continue;
    uint32_t p = outline.elements[i].parent;
    while (p != kNoElement && !is_symbol[p]) p = outline.elements[p].parent;
    (p == kNoElement ? top : kids[p]).push_back(i);
  }
  for (size_t i = outline.elements.size(); i-- > 0;) {
    for (uint32_t k : kids[i])
      built[i]["children"].push_back(std::move(built[k]));
  }
  Json roots = Json::array();
  for (uint32_t t : top) roots.push_back(std::move(built[t]));
  return roots;
}

}  // namespace biimaps::lsp

namespace biimaps::lsp {
namespace {

Json Item(const std::string& label, int kind, const std::string& detail) {
  Json item = {{"label", label}, {"kind", kind}};
  if (!detail.empty()) item["detail"] = detail;
  return item;
}

// Capabilities a vehicle can list: those the operations need, and those
// the fleet already names.
std::vector<std::string> Capabilities(const Analysis& a) {
  std::vector<std::string> out = {"sidescan", "camera", "hover"};
  const XmlOutline& outline = a.outline;
  for (const XmlElement& e : outline.elements) {
    const XmlAttribute* caps = e.Find(e.name == "vehicle"  ? "capabilities"
                                      : e.name == "action" ? "capability"
                                                           : "");
    if (caps == nullptr) continue;
    size_t i = 0;
    const std::string& v = caps->value;
    while (i < v.size()) {
      size_t j = v.find(' ', i);
      if (j == std::string::npos) j = v.size();
      std::string word = v.substr(i, j - i);
      if (!word.empty() &&
          std::find(out.begin(), out.end(), word) == out.end()) {
        out.push_back(word);
      }
      i = j + 1;
    }
  }
  return out;
}

// Values for the attribute value at the cursor.
Json ValueItems(const FeatureContext& c, const XmlElement& e,
                const XmlAttribute& at, const SchemaElement* decl) {
  Json items = Json::array();
  const NameIndex& names = c.analysis.names;
  auto add_names = [&](NameKind kind, int item_kind) {
    for (const std::string& n : names.Declared(kind)) {
      items.push_back(Item(n, item_kind, std::string(NameKindText(kind))));
    }
  };
  if (at.name == "ref" && (e.name == "completed" || e.name == "dependency")) {
    add_names(NameKind::kGoal, 18);  // Reference
    if (e.name == "completed")
      items.push_back(Item("this", 14, "own operation"));
  } else if (at.name == "ref") {
    add_names(NameKind::kDefinition, 21);  // Constant
    if (e.name == "coordinate")
      items.push_back(Item("target", 14, "the target"));
  } else if (at.name == "name" && e.name == "var") {
    add_names(NameKind::kVariable, 6);  // Variable
  } else if (at.name == "capabilities" || at.name == "capability") {
    for (const std::string& cap : Capabilities(c.analysis)) {
      items.push_back(Item(cap, 12, "capability"));
    }
  } else if (decl != nullptr) {
    for (const SchemaAttribute& sa :
         SchemaModel::Plan().TypeOf(*decl).attributes) {
      if (sa.name != at.name) continue;
      for (const std::string& v : sa.values)
        items.push_back(Item(v, 20, sa.name));
    }
  }
  return items;
}

Json AttributeItems(const XmlElement& e, const SchemaElement* decl) {
  Json items = Json::array();
  if (decl == nullptr) return items;
  for (const SchemaAttribute& sa :
       SchemaModel::Plan().TypeOf(*decl).attributes) {
    if (e.Find(sa.name) != nullptr) continue;
    Json item = Item(sa.name, 10, sa.required ? "required" : "");  // Property
    item["insertText"] = sa.name + "=\"$1\"";
    item["insertTextFormat"] = 2;  // Snippet
    if (!sa.doc.empty()) item["documentation"] = sa.doc;
    items.push_back(std::move(item));
  }
  return items;
}

Json ElementItems(const std::vector<SchemaElement>& children, bool after_lt) {
  Json items = Json::array();
  for (const SchemaElement& child : children) {
    Json item = Item(child.name, 7, "element");  // Class
    item["insertText"] = (after_lt ? "" : "<") + child.name;
    if (!child.doc.empty()) item["documentation"] = child.doc;
    items.push_back(std::move(item));
  }
  return items;
}

}  // namespace

Json Completion(const FeatureContext& c, const Json& params) {
  const size_t offset = OffsetParam(c, params);
  const XmlOutline& outline = c.analysis.outline;
  const std::string& text = c.document.text();
  const SchemaModel& schema = SchemaModel::Plan();
  uint32_t e = outline.ElementAt(offset);
  // Inside a start tag (after its name): attribute names or values.
  if (e != kNoElement) {
    const XmlElement& element = outline.elements[e];
    bool in_tag = offset > element.name_end &&
                  (!element.tag_closed || offset < element.tag_end);
    if (in_tag) {
      const SchemaElement* decl = schema.Resolve(PathTo(outline, e));
      for (const XmlAttribute& at : element.attributes) {
        if (at.has_value && offset >= at.value_begin &&
            offset <= at.value_end) {
          return {{"isIncomplete", false},
                  {"items", ValueItems(c, element, at, decl)}};
        }
      }
      return {{"isIncomplete", false},
              {"items", AttributeItems(element, decl)}};
    }
  }
  // Element content: the children the schema allows there. A '<' just
  // typed starts a tag that the outline already reads as an element.
  bool after_lt = offset > 0 && text[offset - 1] == '<';
  uint32_t parent = e;
  if (after_lt && e != kNoElement && outline.elements[e].begin == offset - 1) {
    parent = outline.elements[e].parent;
  }
  const std::vector<SchemaElement>* children = &schema.roots();
  if (parent != kNoElement) {
    const SchemaElement* decl = schema.Resolve(PathTo(outline, parent));
    if (decl == nullptr)
      return {{"isIncomplete", false}, {"items", Json::array()}};
    children = &schema.TypeOf(*decl).children;
  }
  return {{"isIncomplete", false},
          {"items", ElementItems(*children, after_lt)}};
}

}  // namespace biimaps::lsp

namespace biimaps::lsp {
namespace {

Json TextEdit(const FeatureContext& c, size_t begin, size_t end,
              const std::string& text) {
  return {{"range", RangeOfBytes(c, begin, end)}, {"newText", text}};
}

Json QuickFix(const FeatureContext& c, const std::string& title,
              const Json& edit) {
  return {{"title", title},
          {"kind", "quickfix"},
          {"isPreferred", true},
          {"edit", {{"changes", {{c.document.uri(), Json::array({edit})}}}}}};
}

// "did you mean 'X'?" -> X, or "".
std::string Suggestion(const std::string& help) {
  constexpr std::string_view kPrefix = "did you mean '";
  if (help.rfind(kPrefix, 0) != 0 || help.size() < kPrefix.size() + 2 ||
      help.substr(help.size() - 2) != "'?") {
    return "";
  }
  return help.substr(kPrefix.size(), help.size() - kPrefix.size() - 2);
}

// The attribute whose name starts at `offset`, or nullptr.
const XmlAttribute* AttributeAt(const XmlOutline& outline, size_t offset) {
  uint32_t e = outline.ElementAt(offset);
  if (e == kNoElement) return nullptr;
  for (const XmlAttribute& a : outline.elements[e].attributes) {
    if (a.name_begin == offset && a.has_value) return &a;
  }
  return nullptr;
}

// The fixes `biimaps lint --fix` applies (lint/fixes.h), as a code action:
// the same edits, so the editor and the command line never disagree.
std::optional<Json> LintFix(const FeatureContext& c, const Diagnostic& d,
                            std::string title) {
  const std::vector<lint::Fix> fixes =
      lint::FixesFor(c.document.text(), std::span<const Diagnostic>(&d, 1));
  if (fixes.empty() || fixes[0].edits.empty()) return std::nullopt;
  Json edits = Json::array();
  for (const lint::TextEdit& e : fixes[0].edits) {
    edits.push_back(TextEdit(c, e.begin, e.end, e.replacement));
  }
  if (title.empty())
    title = "Change to '" + fixes[0].edits[0].replacement + "'";
  Json action = QuickFix(c, title, Json());
  action["edit"]["changes"][c.document.uri()] = std::move(edits);
  return action;
}

std::optional<Json> FixFor(const FeatureContext& c, const Diagnostic& d,
                           size_t offset) {
  const XmlOutline& outline = c.analysis.outline;
  const std::string& text = c.document.text();
  if (d.code == Code::kUnknownGoal) return LintFix(c, d, "");
  if (d.code == Code::kBadDefinitionRef || d.code == Code::kBadWorldVariable) {
    std::string name = Suggestion(d.help);
    const XmlAttribute* a = AttributeAt(outline, offset);
    if (name.empty() || a == nullptr) return std::nullopt;
    return QuickFix(c, "Change to '" + name + "'",
                    TextEdit(c, a->value_begin, a->value_end, EscapeXml(name)));
  }
  uint32_t e = outline.ElementAt(offset);
  if (e == kNoElement || outline.elements[e].begin != offset) {
    return std::nullopt;
  }
  const XmlElement& element = outline.elements[e];
  if (d.code == Code::kUnusedDefinition) {
    const XmlAttribute* name = element.Find("name");
    return LintFix(c, d,
                   "Remove the unused definition '" +
                       (name != nullptr ? name->value : element.name) + "'");
  }
  if (d.code == Code::kFloatingWithoutConstraint && element.tag_closed) {
    // After the last <dependency>: the schema's order puts constraints next.
    size_t at = element.tag_end;
    for (uint32_t child : element.children) {
      if (outline.elements[child].name == "dependency") {
        at = outline.elements[child].end;
      }
    }
    std::vector<std::string> vars =
        c.analysis.names.Declared(NameKind::kVariable);
    size_t line_begin = text.rfind('\n', element.begin);
    line_begin = line_begin == std::string::npos ? 0 : line_begin + 1;
    std::string indent(element.begin - line_begin, ' ');
    std::string skeleton = "\n" + indent + "  <constraint><var name=\"" +
                           (vars.empty() ? "" : EscapeXml(vars[0])) +
                           R"(" op="eq" value="true"/></constraint>)";
    return QuickFix(c, "Add a <constraint> skeleton",
                    TextEdit(c, at, at, skeleton));
  }
  return std::nullopt;
}

}  // namespace

Json CodeActions(const FeatureContext& c, const Json& params) {
  const Json& range = params.at("range");
  const LineIndex& lines = c.document.lines();
  size_t begin =
      lines.OffsetOf(PositionFromJson(range.at("start")), c.encoding);
  size_t end = lines.OffsetOf(PositionFromJson(range.at("end")), c.encoding);
  const std::string& text = c.document.text();
  Json actions = Json::array();
  for (const Diagnostic& d : c.diagnostics) {
    if (!d.loc.valid()) continue;
    size_t offset = c.analysis.locations->OffsetOf(d.loc);
    ByteRange r = ExtentAt(text, offset);
    if (r.begin > end || begin > r.end) continue;
    if (std::optional<Json> fix = FixFor(c, d, offset)) {
      actions.push_back(std::move(*fix));
    }
  }
  return actions;
}

}  // namespace biimaps::lsp
