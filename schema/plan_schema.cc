// SPDX-License-Identifier: Apache-2.0
#include "schema/plan_schema.h"

#include <cstddef>

namespace biimaps::schema {
namespace internal {
extern const char kPlanXsd[];
// schema/serialize_grammar.cc's output (schema/CMakeLists.txt).
extern const unsigned char kPlanGrammar[];
extern const std::size_t kPlanGrammarSize;
}  // namespace internal

std::string_view PlanSchema() { return internal::kPlanXsd; }

std::span<const unsigned char> PlanGrammar() {
  return {internal::kPlanGrammar, internal::kPlanGrammarSize};
}

FrontEndOptions ValidatingOptions() {
  FrontEndOptions options;
  options.schema_xsd = PlanSchema();
  options.schema_grammar = PlanGrammar();
  return options;
}

LoadResult LoadPlan(const std::string& path, DiagnosticSink& sink) {
  return LoadPlanFile(path, ValidatingOptions(), sink);
}

}  // namespace biimaps::schema
