// SPDX-License-Identifier: Apache-2.0
// The plan builder's state (compiler/plan_builder.h): the element
// handlers that turn XML into IR are in compiler/plan_builder.cc, the
// resolve passes of phase 2 (names, references, ids, unused definitions)
// in compiler/plan_resolve.cc. Internal to those two files.
#ifndef BIIMAPS_COMPILER_PLAN_BUILDER_IMPL_H_
#define BIIMAPS_COMPILER_PLAN_BUILDER_IMPL_H_

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "compiler/attribute_values.h"
#include "compiler/diagnostic.h"
#include "compiler/memory_hint.h"
#include "compiler/plan.h"
#include "compiler/plan_builder.h"

namespace biimaps::plan_builder_internal {

// Where an element sits, as far as the builder cares.
enum class Ctx : uint8_t {
  kDocument,
  kPlan,
  kDefinitions,
  kWorld,
  kFleet,
  kTargets,
  kGoal,
  kDependency,
  kConstraint,
  kCondition,
  kExpr,
  kOperation,
  kOpBody,  // inside waypoint, lawnmower, loiter, inspect, action
  kRequest,
  kTolerance,
  kIgnore,  // content the schema reports on, or leaf values
};

struct Frame {
  Ctx ctx = Ctx::kDocument;
  uint32_t goal = kNone;  // enclosing goal (document-order index)
  uint32_t expr = kNone;  // kExpr: this node; kDependency: its shorthand
  bool has_expr = false;  // kDependency/kConstraint/kCondition: got one
  SourceLoc loc;
};

}  // namespace biimaps::plan_builder_internal

namespace biimaps {

class PlanBuilder::Impl {
  using Ctx = plan_builder_internal::Ctx;
  using Frame = plan_builder_internal::Frame;

 public:
  Impl(std::string file, const FrontEndLimits& limits, DiagnosticSink& sink)
      : limits_(limits), sink_(sink) {
    plan_.file = std::move(file);
    frames_.push_back(Frame{});
  }

  Status Start(std::string_view name, const Attributes& attrs,
               const ElementSite& site);
  void End();
  std::optional<Plan> Finish(bool phase1_clean);
  // Typical plans spend ~200 bytes of XML per goal and ~70 per expression
  // node; reserving for that avoids moving the big vectors as they grow.
  // The reserved storage is filled front to back; huge pages make that
  // one page fault per 2 MiB (compiler/memory_hint.h).
  void Reserve(size_t bytes) {
    size_t goals = std::min<size_t>(bytes / 200, limits_.max_goals);
    plan_.goals.reserve(goals);
    plan_.exprs.reserve(bytes / 70);
    AdviseHugePages(plan_.goals.data(), plan_.goals.capacity() * sizeof(Goal));
    AdviseHugePages(plan_.exprs.data(), plan_.exprs.capacity() * sizeof(Expr));
  }
  bool unsupported_format = false;

 private:
  // Dispatch: the handler of element `name` inside a `ctx` element.
  Status Dispatch(Ctx ctx, std::string_view name, const Attributes& attrs,
                  const ElementSite& site);
  Status StartInPlan(std::string_view name, const Attributes& attrs,
                     const ElementSite& site);
  Status StartInGoal(std::string_view name, const Attributes& attrs,
                     const ElementSite& site);
  Status StartInOperation(std::string_view name, const Attributes& attrs,
                          const ElementSite& site);
  // Skips an element the language does not have here (and its content).
  Status Ignore(const ElementSite& site);

  // Element handlers, one per construct.
  Status StartPlan(const Attributes& attrs, const ElementSite& site);
  void StartDefinition(std::string_view name, const Attributes& attrs,
                       const ElementSite& site);
  void StartVariable(const Attributes& attrs, const ElementSite& site);
  void StartVehicle(const Attributes& attrs, const ElementSite& site);
  void StartTargets(const Attributes& attrs, const ElementSite& site);
  Status StartGoal(const Attributes& attrs, const ElementSite& site);
  void ReadGoalAttributes(const Attributes& attrs, const ElementSite& site,
                          Goal& goal);
  void ReadSuppress(std::string_view list, Goal& goal);
  void StartDependency(const Attributes& attrs, const ElementSite& site);
  Status StartExpr(std::string_view name, const Attributes& attrs,
                   const ElementSite& site);
  // Fills `e` from an expression element; false when `name` is not one.
  bool ReadExpr(std::string_view name, const Attributes& attrs,
                const ElementSite& site, Expr& e);
  void ReadVarComparison(const Attributes& attrs, const ElementSite& site,
                         Expr& e);
  // Hangs the new node `index` on its parent (dependency, constraint,
  // condition or expression).
  void AttachExpr(ExprIndex index);
  void StartOperation(std::string_view name, const Attributes& attrs,
                      const ElementSite& site);
  void StartOperand(std::string_view name, const Attributes& attrs,
                    const ElementSite& site);
  void StartParam(const Attributes& attrs);

  // Phase 2 helpers.
  void AppendTemplateGoals();
  void CheckGoalNames();
  void ResolveGoalRefs();
  void CheckThisRefs();
  void AllocateIds();
  void CheckIdSpace();
  void CheckVehicles();
  void CheckUnusedDefinitions();

  void Push(Ctx ctx, const ElementSite& site, uint32_t expr = kNone) {
    Frame f;
    f.ctx = ctx;
    f.goal = frames_.back().goal;
    f.expr = expr;
    f.loc = site.loc();
    frames_.push_back(f);
  }
  // Template goals are built apart (they come before the root goal in the
  // document but after the static tree in the IR); their refs carry this
  // bit until AppendTemplateGoals.
  static constexpr uint32_t kTemplateBit = 0x80000000u;
  Goal& GoalAt(uint32_t ref) {
    return (ref & kTemplateBit) != 0 ? template_goals_[ref & ~kTemplateBit]
                                     : plan_.goals[ref];
  }
  Goal& CurrentGoal() { return GoalAt(frames_.back().goal); }
  Operation& CurrentOp() { return *CurrentGoal().operation; }
  template <Code C, typename... Args>
  void Later(SourceLoc loc, Args&&... args) {
    phase2_.Report(
        MakeDiagnostic<C>(plan_.file, loc, std::forward<Args>(args)...));
  }
  std::optional<Number> ParseNumber(std::string_view element,
                                    const Attributes& attrs,
                                    const ElementSite& site);
  Coordinate ParseCoordinate(std::string_view element, const Attributes& attrs,
                             const ElementSite& site, bool tolerance);
  // compiler/plan_geo.cc: <geo-origin>, and a point's x, y, z or lat, lon,
  // z (converted to metres; `geo` keeps what was written). `tolerance`: an
  // extent, which lat/lon cannot give (BIM113).
  void StartGeoOrigin(const Attributes& attrs, const ElementSite& site);
  void ReadPoint(std::string_view element, const Attributes& attrs,
                 const ElementSite& site, bool tolerance, Vec3& out,
                 HeapOptional<GeoPoint>& geo);
  bool ReadLatLon(std::string_view element, const Attributes& attrs,
                  const ElementSite& site, GeoPoint& out);
  void CheckRadius(std::string_view element, const Vec3& at,
                   const ElementSite& site);
  uint32_t ResolveDefinition(std::string_view ref, Definition::Kind want,
                             SourceLoc loc);
  // An operand that is wrong in another way still uses its definition: no
  // second finding (BIM107) for the same slip.
  void MarkUsed(std::string_view ref) {
    auto it = definition_by_name_.find(std::string(Trim(ref)));
    if (it != definition_by_name_.end()) definition_used_[it->second] = true;
  }

  void CheckText(std::string_view element, const Attributes& attrs,
                 const ElementSite& site);
  void CheckNameLengths(std::string_view element, const Attributes& attrs,
                        const ElementSite& site);

  FrontEndLimits limits_;
  DiagnosticSink& sink_;
  DiagnosticList phase2_;
  Plan plan_;
  std::vector<Frame> frames_;
  std::vector<Goal> template_goals_;
  uint32_t expr_nodes_ = 0;  // in the current goal, for the expression limit
  std::unordered_map<std::string, uint32_t> definition_by_name_;
  std::unordered_map<std::string, uint32_t> variable_by_name_;
  std::vector<bool> definition_used_;
  std::optional<GeoFrame> geo_frame_;  // set by a valid <geo-origin>
  bool seen_root_goal_ = false;
  uint64_t static_end_ = 0;  // S (docs/design.md, "Goal ids"), unclamped
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_PLAN_BUILDER_IMPL_H_
