// SPDX-License-Identifier: Apache-2.0
#include "compiler/xml_writer.h"

#include <fmt/format.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <vector>

#include "compiler/binary_writer.h"
#include "compiler/memory_hint.h"

namespace biimaps {
namespace {

// Number text in a stack buffer: a plan's XML is hundreds of thousands of
// numbers, and a std::string for each was a fifth of the printing time.
class NumberText {
 public:
  explicit NumberText(double value) {
    if (std::isnan(value)) {
      Set("NaN");
    } else if (std::isinf(value)) {
      Set(value > 0 ? "INF" : "-INF");
    } else {
      // Shortest round-trip form: at most 24 characters.
      *fmt::format_to_n(buf_, sizeof buf_ - 1, "{}", value).out = '\0';
    }
  }
  explicit NumberText(int64_t value) {
    *fmt::format_to_n(buf_, sizeof buf_ - 1, "{}", value).out = '\0';
  }
  [[nodiscard]] const char* c_str() const { return buf_; }

 private:
  void Set(std::string_view text) {
    text.copy(buf_, text.size());
    buf_[text.size()] = '\0';
  }
  char buf_[32];
};

// XMLPrinter indents by four spaces; plans in this project use two. The
// output goes straight into a std::string: XMLPrinter's own buffer grows
// by copying itself, which for a large plan costs more than the printing.
//
// With a sink the text is handed on in pieces of about kPieceBytes: a
// buffer that small is reused while it is still in the cache, where
// holding the whole text (370 MB at a million goals) touched as much
// fresh memory again, which on this machine costs more per byte the
// more of it a process takes (docs/performance.md, "Against the targets",
// on decompile's growth).
class Printer : public tinyxml2::XMLPrinter {
 public:
  using Sink = std::function<void(std::string_view)>;
  static constexpr size_t kPieceBytes = size_t{256} << 10;

  Printer() : tinyxml2::XMLPrinter(nullptr, false, 0) {}
  void Reserve(size_t bytes) {
    out_.reserve(bytes);
    AdviseHugePages(out_.data(), out_.capacity());
  }
  void SetSink(const Sink* sink) {
    sink_ = sink;
    out_.reserve(2 * kPieceBytes);
  }
  // Hands the text so far to the sink once there is a piece of it.
  void MaybeFlush() {
    if (sink_ != nullptr && out_.size() >= kPieceBytes) Flush();
  }
  void Flush() {
    if (sink_ == nullptr || out_.empty()) return;
    (*sink_)(out_);
    out_.clear();
  }
  std::string Take() { return std::move(out_); }

 protected:
  // Indentation stops growing at kMaxIndent levels: a binary plan may be
  // nested far deeper than XML plans are (docs/limits.md), and indenting
  // 100,000 levels would make the output quadratic (10 GB).
  static constexpr int kMaxIndent = 64;
  void PrintSpace(int depth) override {
    static constexpr std::string_view kSpaces{
        "                                                                "
        "                                                                "};
    static_assert(kSpaces.size() == size_t{2} * kMaxIndent);
    if (depth > 0)
      out_.append(kSpaces.substr(
          0, 2 * static_cast<size_t>(std::min(depth, kMaxIndent))));
  }
  void Write(const char* data, size_t size) override {
    out_.append(data, size);
  }
  void Putc(char ch) override { out_.push_back(ch); }
  void Print(const char* format, ...) override {
    va_list args;
    va_start(args, format);
    va_list again;
    va_copy(again, args);
    int n = std::vsnprintf(nullptr, 0, format, args);
    va_end(args);
    if (n > 0) {
      size_t at = out_.size();
      out_.resize(at + static_cast<size_t>(n) + 1);
      std::vsnprintf(out_.data() + at, static_cast<size_t>(n) + 1, format,
                     again);
      out_.resize(at + static_cast<size_t>(n));
    }
    va_end(again);
  }

 private:
  std::string out_;
  const Sink* sink_ = nullptr;
};

constexpr const char* kOpNames[] = {"eq", "ne", "lt", "le", "gt", "ge"};

class XmlWriter {
 public:
  explicit XmlWriter(const Plan& plan) : plan_(plan) {}
  // The whole text, as one string.
  std::string Run(std::string_view comment);
  // The whole text, to `sink` in pieces.
  void Run(std::string_view comment, const Printer::Sink& sink);

 private:
  // XMLPrinter wants NUL-terminated values: std::strings and literals as
  // they are, numbers through NumberText.
  void Attr(const char* name, const char* value) {
    p_.PushAttribute(name, value);
  }
  void Attr(const char* name, const std::string& value) {
    p_.PushAttribute(name, value.c_str());
  }
  void Attr(const char* name, const ShortString& value) {
    p_.PushAttribute(name, value.c_str());
  }
  void Attr(const char* name, const HeapString& value) {
    p_.PushAttribute(name, value.c_str());
  }
  void Attr(const char* name, double value) {
    p_.PushAttribute(name, NumberText(value).c_str());
  }
  void Int(const char* name, int64_t value) {
    p_.PushAttribute(name, NumberText(value).c_str());
  }
  // A point as written: lat/lon (with z) when the author gave it so.
  void Xyz(const Vec3& v, const HeapOptional<GeoPoint>& geo = std::nullopt) {
    if (geo) {
      Attr("lat", geo->lat);
      Attr("lon", geo->lon);
    } else {
      Attr("x", v.x);
      Attr("y", v.y);
    }
    Attr("z", v.z);
  }
  void Document(std::string_view comment);
  void GeoOrigin();
  void Definitions();
  void World();
  void Fleet();
  void Goals(GoalIndex root);
  void OpenGoal(GoalIndex i);
  void GoalBody(GoalIndex i);
  void Tree(ExprIndex root);
  void OpenNode(const Expr& e);
  void Operation(const biimaps::Operation& op);
  void OperationBody(const biimaps::Operation& op);
  void Coord(const char* element, const Coordinate& c);
  void Num(const char* element, const Number& n);
  [[nodiscard]] const std::string& GoalName(GoalIndex g) const {
    static const std::string kUnresolved;
    return g < plan_.goals.size() ? plan_.goals[g].name : kUnresolved;
  }

  const Plan& plan_;
  Printer p_;
  struct TreeStep {
    ExprIndex expr;
    ExprIndex parent;
    bool close;
  };
  // Tree's stack, kept between calls: one allocation, not one per tree.
  std::vector<TreeStep> tree_stack_;
};

std::string XmlWriter::Run(std::string_view comment) {
  // Generated plans take 300 to 400 bytes of XML per goal, plus their
  // names; a reservation that is too large costs only address space (the
  // pages are not touched), one that is too small a copy of everything.
  size_t names = plan_.name.size();
  for (const Goal& g : plan_.goals) names += g.name.size();
  p_.Reserve(4096 + 512 * plan_.goals.size() + 2 * names);
  Document(comment);
  return p_.Take();
}

void XmlWriter::Run(std::string_view comment, const Printer::Sink& sink) {
  p_.SetSink(&sink);
  Document(comment);
  p_.Flush();
}

void XmlWriter::Document(std::string_view comment) {
  p_.PushDeclaration(R"(xml version="1.0" encoding="UTF-8")");
  if (!comment.empty()) p_.PushComment(fmt::format(" {} ", comment).c_str());
  p_.OpenElement("plan");
  Attr("name", plan_.name);
  Int("format", plan_.format);
  Int("id-bits", plan_.id_bits);
  GeoOrigin();
  Definitions();
  World();
  Fleet();
  if (plan_.targets && plan_.targets->root < plan_.goals.size()) {
    p_.OpenElement("targets");
    Int("max-per-vehicle", plan_.targets->max_per_vehicle);
    Int("priority", plan_.targets->priority);
    Goals(plan_.targets->root);
    p_.CloseElement();
  }
  if (!plan_.goals.empty()) Goals(0);
  p_.CloseElement();
}

void XmlWriter::GeoOrigin() {
  if (!plan_.geo_origin) return;
  p_.OpenElement("geo-origin");
  Attr("lat", plan_.geo_origin->lat);
  Attr("lon", plan_.geo_origin->lon);
  Attr("height", plan_.geo_origin->height);
  p_.CloseElement();
}

void XmlWriter::Definitions() {
  if (plan_.definitions.empty()) return;
  p_.OpenElement("definitions");
  for (const Definition& d : plan_.definitions) {
    bool number = d.kind == Definition::Kind::kNumber;
    p_.OpenElement(number ? "number" : "coordinate");
    Attr("name", d.name);
    if (number) {
      Attr("value", d.number);
    } else {
      Xyz(d.coordinate, d.geo);
    }
    p_.CloseElement();
  }
  p_.CloseElement();
}

void XmlWriter::World() {
  if (!plan_.has_world) return;
  p_.OpenElement("world");
  for (const WorldVariable& v : plan_.variables) {
    bool boolean = v.type == VarType::kBool;
    p_.OpenElement("variable");
    Attr("name", v.name);
    Attr("type", boolean ? "bool" : "number");
    if (v.min) Attr("min", *v.min);
    if (v.max) Attr("max", *v.max);
    if (v.initial) {
      if (boolean) {
        Attr("initial", *v.initial != 0 ? "true" : "false");
      } else {
        Attr("initial", *v.initial);
      }
    }
    if (!v.source.empty()) Attr("source", v.source);
    p_.CloseElement();
  }
  p_.CloseElement();
}

void XmlWriter::Fleet() {
  if (!plan_.has_fleet) return;
  p_.OpenElement("fleet");
  for (const Vehicle& v : plan_.fleet) {
    p_.OpenElement("vehicle");
    Attr("name", v.name);
    Int("id", v.id);
    Attr("speed", v.speed);
    if (!v.capabilities.empty())
      Attr("capabilities", fmt::format("{}", fmt::join(v.capabilities, " ")));
    Xyz(v.start, v.start_geo);
    p_.CloseElement();
  }
  p_.CloseElement();
}

// The goal tree under `root`, iteratively: a goal's element stays open
// while its sub-goals are written.
void XmlWriter::Goals(GoalIndex root) {
  struct Step {
    GoalIndex goal;
    size_t next_child;
  };
  std::vector<Step> stack;
  OpenGoal(root);
  stack.push_back({root, 0});
  while (!stack.empty()) {
    Step& top = stack.back();
    const Goal& g = plan_.goals[top.goal];
    if (top.next_child == g.children.size()) {
      p_.CloseElement();
      stack.pop_back();
      continue;
    }
    GoalIndex child = g.children[top.next_child++];
    if (child >= plan_.goals.size() || child <= top.goal) continue;
    OpenGoal(child);
    stack.push_back({child, 0});
  }
}

void XmlWriter::OpenGoal(GoalIndex i) {
  p_.MaybeFlush();
  const Goal& g = plan_.goals[i];
  p_.OpenElement("goal");
  Attr("name", g.name);
  if (g.explicit_id) Int("id", g.id);
  if (g.priority != 5) Int("priority", g.priority);
  if (g.floating) Attr("floating", "true");
  if (g.execution_lock) Attr("execution-lock", "true");
  if (g.completion_lock) Attr("completion-lock", "true");
  if (!g.suppressed.empty()) {
    std::vector<std::string> codes;
    for (Code c : g.suppressed) codes.push_back(CodeName(c));
    Attr("suppress", fmt::format("{}", fmt::join(codes, " ")));
  }
  GoalBody(i);
}

void XmlWriter::GoalBody(GoalIndex i) {
  const Goal& g = plan_.goals[i];
  for (ExprIndex d : g.dependencies) {
    p_.OpenElement("dependency");
    const Expr* e = d < plan_.exprs.size() ? &plan_.exprs[d] : nullptr;
    if (e && e->implicit && e->kind == ExprKind::kCompleted && !e->is_this &&
        e->children.empty()) {
      Attr("ref", GoalName(e->goal));
    } else {
      Tree(d);
    }
    p_.CloseElement();
  }
  for (ExprIndex c : g.constraints) {
    p_.OpenElement("constraint");
    Tree(c);
    p_.CloseElement();
  }
  if (g.condition < plan_.exprs.size()) {
    p_.OpenElement("condition");
    Tree(g.condition);
    p_.CloseElement();
  }
  if (g.operation) Operation(*g.operation);
}

// Pre-order with explicit close steps: no recursion on expression depth.
void XmlWriter::Tree(ExprIndex root) {
  std::vector<TreeStep>& stack = tree_stack_;
  stack.assign(1, {root, kNone, false});
  while (!stack.empty()) {
    TreeStep s = stack.back();
    stack.pop_back();
    if (s.close) {
      p_.CloseElement();
      continue;
    }
    if (s.expr >= plan_.exprs.size() ||
        (s.parent != kNone && s.expr <= s.parent))
      continue;
    const Expr& e = plan_.exprs[s.expr];
    OpenNode(e);
    stack.push_back({s.expr, kNone, true});
    for (size_t k = e.children.size(); k > 0; --k) {
      stack.push_back({e.children[k - 1], s.expr, false});
    }
  }
}

void XmlWriter::OpenNode(const Expr& e) {
  switch (e.kind) {
    case ExprKind::kCompleted:
      p_.OpenElement("completed");
      if (e.is_this) {
        Attr("ref", "this");
      } else {
        Attr("ref", GoalName(e.goal));
      }
      return;
    case ExprKind::kMessage:
      p_.OpenElement("message");
      Attr("type", e.text);
      if (!e.source.empty()) Attr("source", e.source);
      return;
    case ExprKind::kAnd:
      return p_.OpenElement("and");
    case ExprKind::kOr:
      return p_.OpenElement("or");
    case ExprKind::kAtLeast:
      p_.OpenElement("atleast");
      Int("n", e.n);
      return;
    case ExprKind::kNot:
      return p_.OpenElement("not");
    case ExprKind::kVar: {
      p_.OpenElement("var");
      bool known = e.variable < plan_.variables.size();
      Attr("name", known ? plan_.variables[e.variable].name : e.ref);
      Attr("op", kOpNames[static_cast<size_t>(e.op) % 6]);
      bool boolean =
          known && plan_.variables[e.variable].type == VarType::kBool;
      if (boolean) {
        Attr("value", e.value != 0 ? "true" : "false");
      } else {
        Attr("value", e.value);
      }
      return;
    }
  }
}

// ---------------------------------------------------------- operations

void XmlWriter::Operation(const biimaps::Operation& op) {
  p_.OpenElement("operation");
  // XMLPrinter keeps the name pointer until CloseElement: OpKindName views
  // a NUL-terminated literal of compiler/operations.def.
  p_.OpenElement(OpKindName(op.kind).data());
  const OperationExtra& x = op.extra();
  switch (op.kind) {
    case OpKind::kWaypoint:
      if (!x.enable.empty()) Attr("enable", x.enable);
      if (x.absolute) Attr("absolute", *x.absolute ? "true" : "false");
      if (x.local) Attr("local", *x.local ? "true" : "false");
      if (x.mode) Int("mode", *x.mode);
      break;
    case OpKind::kLawnmower:
      Int("legs", op.legs);
      Attr("leg-length", op.leg_length);
      Attr("spacing", op.spacing);
      Attr("heading", op.heading ? op.heading->value : 0.0);
      break;
    case OpKind::kLoiter:
    case OpKind::kInspect:
    case OpKind::kAction:
      if (op.kind == OpKind::kAction) {
        Attr("type", x.action_type);
        if (!x.capability.empty()) Attr("capability", x.capability);
      }
      if (op.duration) Attr("duration", *op.duration);
      if (op.radius) Attr("radius", *op.radius);
      break;
    case OpKind::kSidescan:
    case OpKind::kCamera:
    case OpKind::kVideo:
      if (x.range) Attr("range", *x.range);
      break;
    case OpKind::kSurface:
    case OpKind::kAbort:
      break;
  }
  OperationBody(op);
  p_.CloseElement();
  p_.CloseElement();
}

void XmlWriter::OperationBody(const biimaps::Operation& op) {
  switch (op.kind) {
    case OpKind::kWaypoint:
      p_.OpenElement("request");
      if (op.position) Coord("coordinate", *op.position);
      if (op.heading) Num("heading", *op.heading);
      if (op.speed) Num("speed", *op.speed);
      p_.CloseElement();
      if (op.position_tolerance || op.extra().heading_tolerance) {
        p_.OpenElement("tolerance");
        if (op.position_tolerance) Coord("coordinate", *op.position_tolerance);
        if (op.extra().heading_tolerance)
          Num("heading", *op.extra().heading_tolerance);
        p_.CloseElement();
      }
      return;
    case OpKind::kLawnmower:
      if (op.position) Coord("origin", *op.position);
      if (op.speed) Num("speed", *op.speed);
      return;
    case OpKind::kLoiter:
    case OpKind::kInspect:
      if (op.position) Coord("coordinate", *op.position);
      return;
    case OpKind::kAction:
      for (const ActionParam& param : op.extra().params) {
        p_.OpenElement("param");
        Attr("name", param.name);
        Attr("value", param.value);
        p_.CloseElement();
      }
      return;
    case OpKind::kSidescan:
    case OpKind::kCamera:
    case OpKind::kVideo:
    case OpKind::kSurface:
    case OpKind::kAbort:
      return;
  }
}

void XmlWriter::Coord(const char* element, const Coordinate& c) {
  p_.OpenElement(element);
  if (c.target) {
    Attr("ref", "target");
  } else if (c.definition != kNone) {
    Attr("ref", c.definition < plan_.definitions.size()
                    ? plan_.definitions[c.definition].name
                    : std::string());
  } else {
    Xyz(c.value, c.geo);
  }
  p_.CloseElement();
}

void XmlWriter::Num(const char* element, const Number& n) {
  p_.OpenElement(element);
  if (n.definition != kNone) {
    Attr("ref", n.definition < plan_.definitions.size()
                    ? plan_.definitions[n.definition].name
                    : std::string());
  } else {
    Attr("value", n.value);
  }
  p_.CloseElement();
}

}  // namespace

std::string XmlNumber(double value) { return NumberText(value).c_str(); }

std::string WritePlanXml(const Plan& plan, std::string_view comment) {
  return XmlWriter(plan).Run(comment);
}

void WritePlanXml(const Plan& plan, std::string_view comment,
                  const std::function<void(std::string_view)>& sink) {
  XmlWriter(plan).Run(comment, sink);
}

}  // namespace biimaps
