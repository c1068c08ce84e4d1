// SPDX-License-Identifier: Apache-2.0
#include "lint/constraint_domain.h"

#include <cmath>
#include <optional>
#include <utility>

namespace biimaps::lint {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Interval Intersect(const Interval& a, const Interval& b) {
  Interval r;
  if (a.lo > b.lo || (a.lo == b.lo && a.lo_open)) {
    r.lo = a.lo;
    r.lo_open = a.lo_open;
  } else {
    r.lo = b.lo;
    r.lo_open = b.lo_open;
  }
  if (a.hi < b.hi || (a.hi == b.hi && a.hi_open)) {
    r.hi = a.hi;
    r.hi_open = a.hi_open;
  } else {
    r.hi = b.hi;
    r.hi_open = b.hi_open;
  }
  return r;
}

Interval Hull(const Interval& a, const Interval& b) {
  Interval r;
  if (a.lo < b.lo || (a.lo == b.lo && !a.lo_open)) {
    r.lo = a.lo;
    r.lo_open = a.lo_open;
  } else {
    r.lo = b.lo;
    r.lo_open = b.lo_open;
  }
  if (a.hi > b.hi || (a.hi == b.hi && !a.hi_open)) {
    r.hi = a.hi;
    r.hi_open = a.hi_open;
  } else {
    r.hi = b.hi;
    r.hi_open = b.hi_open;
  }
  return r;
}

// Both boxes at once; nullopt when some variable has no value left.
std::optional<Box> MeetBoxes(const Box& a, const Box& b) {
  Box r;
  r.reserve(a.size() + b.size());
  size_t i = 0;
  size_t j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i].variable < b[j].variable)) {
      r.push_back(a[i++]);
    } else if (i == a.size() || b[j].variable < a[i].variable) {
      r.push_back(b[j++]);
    } else {
      Interval both = Intersect(a[i].range, b[j].range);
      if (both.Empty()) return std::nullopt;
      r.push_back({a[i].variable, both});
      ++i;
      ++j;
    }
  }
  return r;
}

// Either box: only variables both constrain stay constrained.
Box HullBoxes(const Box& a, const Box& b) {
  Box r;
  size_t i = 0;
  size_t j = 0;
  while (i < a.size() && j < b.size()) {
    if (a[i].variable < b[j].variable) {
      ++i;
    } else if (b[j].variable < a[i].variable) {
      ++j;
    } else {
      r.push_back({a[i].variable, Hull(a[i].range, b[j].range)});
      ++i;
      ++j;
    }
  }
  return r;
}

// Keeps at most kMaxBoxes alternatives: the tail is merged into its hull.
void Compact(Domain& d) {
  if (d.boxes.size() <= kMaxBoxes) return;
  Box merged = std::move(d.boxes[kMaxBoxes - 1]);
  for (size_t i = kMaxBoxes; i < d.boxes.size(); ++i) {
    merged = HullBoxes(merged, d.boxes[i]);
  }
  d.boxes.resize(kMaxBoxes - 1);
  d.boxes.push_back(std::move(merged));
}

Domain Single(uint32_t variable, Interval range) {
  if (range.Empty()) return {};
  return Domain{{Box{Bound{variable, range}}}};
}

CompareOp Negated(CompareOp op) {
  switch (op) {
    case CompareOp::kEq:
      return CompareOp::kNe;
    case CompareOp::kNe:
      return CompareOp::kEq;
    case CompareOp::kLt:
      return CompareOp::kGe;
    case CompareOp::kLe:
      return CompareOp::kGt;
    case CompareOp::kGt:
      return CompareOp::kLe;
    case CompareOp::kGe:
      return CompareOp::kLt;
  }
  return op;
}

Domain NumberComparison(uint32_t v, CompareOp op, double c,
                        const Interval& declared) {
  auto bounded = [&](Interval range) {
    return Single(v, Intersect(range, declared));
  };
  switch (op) {
    case CompareOp::kLt:
      return bounded({-kInf, c, false, true});
    case CompareOp::kLe:
      return bounded({-kInf, c, false, false});
    case CompareOp::kGt:
      return bounded({c, kInf, true, false});
    case CompareOp::kGe:
      return bounded({c, kInf, false, false});
    case CompareOp::kEq:
      return bounded({c, c, false, false});
    case CompareOp::kNe:
      return Join(bounded({-kInf, c, false, true}),
                  bounded({c, kInf, true, false}));
  }
  return AlwaysDomain();
}

// One comparison, under `positive` (false: below an odd number of nots).
Domain Comparison(const Plan& plan, const Expr& expr, bool positive,
                  bool use_ranges) {
  if (expr.variable >= plan.variables.size()) return AlwaysDomain();
  const WorldVariable& var = plan.variables[expr.variable];
  CompareOp op = positive ? expr.op : Negated(expr.op);
  if (std::isnan(expr.value)) {
    // Every comparison with NaN is false, except ne.
    return (expr.op == CompareOp::kNe) == positive ? AlwaysDomain() : Domain{};
  }
  if (var.type == VarType::kBool &&
      (op == CompareOp::kEq || op == CompareOp::kNe)) {
    double b = expr.value != 0 ? 1 : 0;
    double point = op == CompareOp::kEq ? b : 1 - b;
    return Single(expr.variable, {point, point, false, false});
  }
  Interval declared;
  if (var.type == VarType::kBool) {
    declared = {0, 1, false, false};
  } else if (use_ranges) {
    if (var.min) declared.lo = *var.min;
    if (var.max) declared.hi = *var.max;
  }
  return NumberComparison(expr.variable, op, expr.value, declared);
}

// An and/or/not node's behaviour once negations are pushed down.
bool ActsAsAnd(ExprKind kind, bool positive) {
  if (kind == ExprKind::kOr) return !positive;
  if (kind == ExprKind::kAnd) return positive;
  return true;  // not: its single child passes through
}

}  // namespace

Domain AlwaysDomain() { return Domain{{Box{}}}; }

Domain Meet(const Domain& a, const Domain& b) {
  if (a.Always()) return b;
  if (b.Always()) return a;
  Domain r;
  for (const Box& x : a.boxes) {
    for (const Box& y : b.boxes) {
      if (std::optional<Box> m = MeetBoxes(x, y))
        r.boxes.push_back(std::move(*m));
    }
  }
  Compact(r);
  return r;
}

Domain Join(Domain a, Domain b) {
  if (a.Always() || b.Never()) return a;
  if (b.Always() || a.Never()) return b;
  for (Box& box : b.boxes) a.boxes.push_back(std::move(box));
  Compact(a);
  return a;
}

Domain EvaluateConstraint(const Plan& plan, ExprIndex root, bool use_ranges) {
  struct Item {
    ExprIndex expr;
    uint32_t parent;  // position in `order`, kNone for the root
    bool positive;
  };
  std::vector<Item> order;
  std::vector<Item> stack{{root, kNone, true}};
  while (!stack.empty()) {
    Item item = stack.back();
    stack.pop_back();
    if (item.expr >= plan.exprs.size()) continue;
    auto position = static_cast<uint32_t>(order.size());
    order.push_back(item);
    const Expr& expr = plan.exprs[item.expr];
    bool child_positive =
        expr.kind == ExprKind::kNot ? !item.positive : item.positive;
    // Pushed last to first, so the first child is visited first.
    for (size_t i = expr.children.size(); i-- > 0;) {
      ExprIndex c = expr.children[i];
      if (c > item.expr) stack.push_back({c, position, child_positive});
    }
  }
  if (order.empty()) return AlwaysDomain();
  // Pre-order positions: children come after their parent, so walking
  // backwards finishes every child before folding it into its parent.
  std::vector<Domain> values(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    const Expr& expr = plan.exprs[order[i].expr];
    if (expr.kind == ExprKind::kVar) {
      values[i] = Comparison(plan, expr, order[i].positive, use_ranges);
    } else if (ActsAsAnd(expr.kind, order[i].positive)) {
      values[i] = AlwaysDomain();
    }
  }
  for (size_t i = order.size(); i-- > 1;) {
    Domain value = std::move(values[i]);
    uint32_t p = order[i].parent;
    const Expr& parent = plan.exprs[order[p].expr];
    values[p] = ActsAsAnd(parent.kind, order[p].positive)
                    ? Meet(values[p], value)
                    : Join(std::move(values[p]), std::move(value));
  }
  return std::move(values[0]);
}

Domain OwnDomain(const Plan& plan, GoalIndex g, bool use_ranges) {
  Domain own = AlwaysDomain();
  for (ExprIndex root : plan.goals[g].constraints) {
    own = Meet(own, EvaluateConstraint(plan, root, use_ranges));
    if (own.Never()) break;
  }
  return own;
}

ConstraintChains::ConstraintChains(const Plan& plan, const PlanFacts& facts) {
  const size_t goals = plan.goals.size();
  domain_start_.push_back(0);
  box_start_.push_back(0);
  Store(AlwaysDomain());  // id 0
  own_.assign(goals, 0);
  chain_.assign(goals, 0);
  for (GoalIndex g = 0; g < goals; ++g) {
    if (!plan.goals[g].constraints.empty()) {
      own_[g] = Store(OwnDomain(plan, g, true));
    }
    GoalIndex parent = facts.parent[g];
    uint32_t above = parent != kNone && parent < g ? chain_[parent] : 0;
    if (own_[g] == 0 || BoxCount(above) == 0) {
      chain_[g] = above;  // nothing added, or impossible already
      continue;
    }
    if (above == 0) {
      chain_[g] = own_[g];
      continue;
    }
    chain_[g] = Store(Meet(Stored(above), Stored(own_[g])));
  }
}

uint32_t ConstraintChains::Store(const Domain& domain) {
  const auto id = static_cast<uint32_t>(domain_start_.size() - 1);
  for (const Box& box : domain.boxes) {
    for (const Bound& b : box) {
      bounds_.push_back({b.range.lo, b.range.hi, b.variable, b.range.lo_open,
                         b.range.hi_open});
    }
    box_start_.push_back(static_cast<uint32_t>(bounds_.size()));
  }
  domain_start_.push_back(static_cast<uint32_t>(box_start_.size() - 1));
  return id;
}

Domain ConstraintChains::Stored(uint32_t id) const {
  Domain domain;
  domain.boxes.resize(BoxCount(id));
  for (uint32_t i = 0; i < domain.boxes.size(); ++i) {
    const uint32_t box = domain_start_[id] + i;
    Box& out = domain.boxes[i];
    out.reserve(box_start_[box + 1] - box_start_[box]);
    for (uint32_t j = box_start_[box]; j < box_start_[box + 1]; ++j) {
      const StoredBound& b = bounds_[j];
      out.push_back({b.variable, {b.lo, b.hi, b.lo_open, b.hi_open}});
    }
  }
  return domain;
}

// !Meet(Chain(a), Chain(b)).Never() without building either domain (BIM404
// asks this of many pairs): some box of one meets some box of the other.
bool ConstraintChains::Compatible(GoalIndex a, GoalIndex b) const {
  const uint32_t da = chain_[a];
  const uint32_t db = chain_[b];
  for (uint32_t x = domain_start_[da]; x < domain_start_[da + 1]; ++x) {
    for (uint32_t y = domain_start_[db]; y < domain_start_[db + 1]; ++y) {
      if (BoxesMeet(x, y)) return true;
    }
  }
  return false;
}

bool ConstraintChains::BoxesMeet(uint32_t x, uint32_t y) const {
  uint32_t i = box_start_[x];
  uint32_t j = box_start_[y];
  while (i < box_start_[x + 1] && j < box_start_[y + 1]) {
    const StoredBound& a = bounds_[i];
    const StoredBound& b = bounds_[j];
    if (a.variable < b.variable) {
      ++i;
    } else if (b.variable < a.variable) {
      ++j;
    } else {
      if (Intersect({a.lo, a.hi, a.lo_open, a.hi_open},
                    {b.lo, b.hi, b.lo_open, b.hi_open})
              .Empty()) {
        return false;
      }
      ++i;
      ++j;
    }
  }
  return true;
}

}  // namespace biimaps::lint
