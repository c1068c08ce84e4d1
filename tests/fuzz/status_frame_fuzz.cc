// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the status frame decoder, for the layouts of a few
// plans (chosen by the first byte). A frame that decodes must encode back
// to the same bytes. The keyed gate (compiler/frame_auth.h) gets the bytes
// as a keyed frame, and sealed with the fleet key as content: a sealed
// frame opens exactly when its content decodes for the keyed layout, and
// a second time it is a replay.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <span>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/frame_auth.h"
#include "compiler/status_frame.h"
#include "schema/plan_schema.h"

namespace {

constexpr const char* kPlans[] = {
    R"(<plan name="one" format="1" id-bits="8"><goal name="a"><operation><surface/></operation></goal></plan>)",
    R"(<plan name="fleet" format="1">
  <fleet><vehicle name="A" id="1" speed="2" capabilities="sidescan"/>
         <vehicle name="B" id="2" speed="1" capabilities="camera hover"/>
         <vehicle name="C" id="3" speed="1" capabilities="camera hover"/></fleet>
  <targets max-per-vehicle="16"><goal name="Target"><operation><inspect/></operation></goal></targets>
  <goal name="Mission"><operation><sidescan/></operation>
    <goal name="Leg 1"><operation><lawnmower legs="1" leg-length="200"><origin x="0" y="0"/></lawnmower></operation></goal>
    <goal name="Leg 2"><operation><lawnmower legs="1" leg-length="200"><origin x="25" y="0"/></lawnmower></operation></goal>
  </goal></plan>)",
};

// Unkeyed layouts, then keyed ones, in kPlans order.
const std::vector<biimaps::FrameLayout>& Layouts() {
  static const std::vector<biimaps::FrameLayout> layouts = [] {
    std::vector<biimaps::FrameLayout> out;
    for (uint32_t reserved : {0u, biimaps::kKeyedFrameOverheadBytes}) {
      for (const char* xml : kPlans) {
        biimaps::DiagnosticList list;
        auto plan = biimaps::ParsePlan(
            xml, "seed.xml", biimaps::schema::ValidatingOptions(), list);
        if (!plan || list.HasErrors()) std::abort();
        auto layout = biimaps::FrameLayout::ForPlan(*plan, reserved);
        if (!layout.ok()) std::abort();
        out.push_back(*layout);
      }
    }
    return out;
  }();
  return layouts;
}

biimaps::FleetKey Key() {
  std::array<uint8_t, biimaps::kFleetKeyBytes> bytes{};
  bytes.fill(0x5a);
  return biimaps::FleetKey(bytes);
}

void Keyed(std::span<const uint8_t> frame, const biimaps::FrameLayout& layout) {
  static const biimaps::FleetKey key = Key();
  biimaps::StatusReport report;
  biimaps::FrameGate raw(layout, key);
  (void)raw.Open(frame, 100, &report);  // whatever it is: no crash
  biimaps::FrameGate gate(layout, key, {.max_age_s = 10, .max_ahead_s = 1});
  const std::vector<uint8_t> sealed =
      biimaps::SealFrame(frame, 100, layout.fingerprint(), key);
  const bool decodes = !frame.empty() &&
                       frame.size() <= layout.content_bytes() &&
                       biimaps::DecodeFrame(frame, layout).ok();
  const biimaps::FrameVerdict first = gate.Open(sealed, 100, &report);
  if ((first == biimaps::FrameVerdict::kAccepted) != decodes) std::abort();
  if (decodes &&
      gate.Open(sealed, 100, &report) != biimaps::FrameVerdict::kReplayed) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const auto& layouts = Layouts();
  const size_t plans = std::size(kPlans);
  const biimaps::FrameLayout& layout = layouts[data[0] % plans];
  std::span<const uint8_t> frame(data + 1, size - 1);
  Keyed(frame, layouts[plans + data[0] % plans]);
  auto report = biimaps::DecodeFrame(frame, layout);
  if (!report.ok()) {
    // a refusal always says why
    if (report.status().message().empty()) std::abort();
    return 0;
  }
  auto again = biimaps::EncodeFrame(*report, layout);
  if (!again.ok()) std::abort();
  auto back = biimaps::DecodeFrame(*again, layout);
  if (!back.ok() || *back != *report) std::abort();
  return 0;
}
