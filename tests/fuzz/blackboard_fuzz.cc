// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: arbitrary frame sequences into the blackboards of a
// three-vehicle plan with a target template. The input is a sequence of
// records: a control byte, a length byte, then that many bytes (at most
// 33) offered to the frame decoder. A frame that decodes is merged into
// every board but its sender's; then every vehicle decides (finishing its
// operation when the control byte says so) and the executor's invariants
// (executor/sim/invariants.h) must hold: a violation aborts. Whatever the
// frames claim, no board may hold more than vehicles x max-per-vehicle
// target instances.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <span>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/status_frame.h"
#include "executor/agent.h"
#include "executor/sim/invariants.h"
#include "schema/plan_schema.h"

namespace {

constexpr const char* kPlan = R"(<plan name="fleet" format="1">
  <fleet><vehicle name="A" id="1" speed="2" capabilities="sidescan"/>
         <vehicle name="B" id="2" speed="1" capabilities="camera hover"/>
         <vehicle name="C" id="3" speed="1" capabilities="camera hover"/></fleet>
  <targets max-per-vehicle="4"><goal name="Target" execution-lock="true">
    <goal name="Look"><operation><inspect/></operation></goal>
    <goal name="Again"><dependency ref="Look"/><operation><inspect/></operation></goal>
  </goal></targets>
  <goal name="Mission"><operation><sidescan/></operation>
    <goal name="Leg 1" completion-lock="true">
      <goal name="Leg 1a"><operation><lawnmower legs="1" leg-length="200"><origin x="0" y="0"/></lawnmower></operation></goal>
      <goal name="Leg 1b"><dependency ref="Leg 1a"/><operation><lawnmower legs="1" leg-length="200"><origin x="0" y="25"/></lawnmower></operation></goal>
    </goal>
    <goal name="Leg 2"><operation><lawnmower legs="1" leg-length="200"><origin x="25" y="0"/></lawnmower></operation></goal>
  </goal></plan>)";

const biimaps::Plan& ThePlan() {
  static const biimaps::Plan plan = [] {
    biimaps::DiagnosticList list;
    auto parsed = biimaps::ParsePlan(
        kPlan, "seed.xml", biimaps::schema::ValidatingOptions(), list);
    if (!parsed || list.HasErrors()) std::abort();
    return *parsed;
  }();
  return plan;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using biimaps::executor::Agent;
  const biimaps::Plan& plan = ThePlan();
  static const biimaps::FrameLayout layout =
      *biimaps::FrameLayout::ForPlan(plan);
  std::deque<Agent> agents;  // not movable: a deque grows in place
  for (uint32_t v = 0; v < 3; ++v)
    agents.emplace_back(plan, biimaps::executor::BlackboardOptions{.self = v});
  biimaps::executor::sim::InvariantChecker checker(plan, layout, 10, 1, -1);
  double now = 0;
  uint64_t step = 0;
  for (size_t at = 0; at + 2 <= size; ++step) {
    const uint8_t control = data[at];
    const size_t length = std::min<size_t>(data[at + 1] % 34, size - at - 2);
    std::span<const uint8_t> frame(data + at + 2, length);
    at += 2 + length;
    now += 1 + (control >> 4);
    biimaps::StatusOr<biimaps::StatusReport> report =
        biimaps::DecodeFrame(frame, layout);
    if (report.ok()) {
      for (Agent& agent : agents) {
        if (agent.self() != report->sender_index)
          agent.Receive(*report, now, (control & 1) != 0);
      }
    }
    std::vector<const biimaps::executor::Blackboard*> boards;
    for (Agent& agent : agents) {
      if ((control >> (1 + agent.self()) & 1) != 0 &&
          agent.board().CurrentOf(agent.self())) {
        agent.OperationDone(now);
      }
      agent.Decide(now, plan.fleet[agent.self()].start);
      boards.push_back(&agent.board());
    }
    if (checker.Check(boards, step, now)) std::abort();
  }
  return 0;
}
