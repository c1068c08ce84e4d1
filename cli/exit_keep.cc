// SPDX-License-Identifier: Apache-2.0
#include "cli/exit_keep.h"

#include <utility>

namespace biimaps::cli {
namespace {

// Allocated once and never deleted, so no destructor runs at exit: a
// plan of 100,000 goals is millions of small blocks, and freeing them
// one by one cost `biimaps lint` tens of milliseconds after its work was
// done, time the kernel's teardown of the address space spends anyway
// (docs/performance.md, "What was changed, before and after").
std::shared_ptr<const Plan>& Slot() {
  static auto* slot = new std::shared_ptr<const Plan>();
  return *slot;
}

}  // namespace

void KeepUntilExit(std::shared_ptr<const Plan> plan) {
  Slot() = std::move(plan);
}

void KeepUntilExit(Plan plan) {
  KeepUntilExit(std::make_shared<const Plan>(std::move(plan)));
}

const Plan* KeptUntilExit() { return Slot().get(); }

}  // namespace biimaps::cli
