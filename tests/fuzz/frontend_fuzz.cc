// libFuzzer target: the XML front end and, for documents it accepts, the
// whole lint pipeline. Any crash, hang, sanitizer report or leak is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "compiler/diagnostic.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view xml(reinterpret_cast<const char*>(data), size);
  biimaps::DiagnosticList list;
  auto plan = biimaps::ParsePlan(xml, "fuzz.xml", biimaps::schema::ValidatingOptions(), list);
  if (plan && !list.HasErrors()) {
    biimaps::lint::Lint(*plan, biimaps::lint::LintOptions{}, list);
  }
  return 0;
}
