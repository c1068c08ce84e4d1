// SPDX-License-Identifier: Apache-2.0
#include "schema/plan_schema.h"

namespace biimaps::schema {
namespace internal {
extern const char kPlanXsd[];
}  // namespace internal

std::string_view PlanSchema() { return internal::kPlanXsd; }

FrontEndOptions ValidatingOptions() {
  FrontEndOptions options;
  options.schema_xsd = PlanSchema();
  return options;
}

LoadResult LoadPlan(const std::string& path, DiagnosticSink& sink) {
  return LoadPlanFile(path, ValidatingOptions(), sink);
}

}  // namespace biimaps::schema
