// SPDX-License-Identifier: Apache-2.0
// The plan language's XSD, compiled in (schema/biimaps.xsd).
#ifndef BIIMAPS_SCHEMA_PLAN_SCHEMA_H_
#define BIIMAPS_SCHEMA_PLAN_SCHEMA_H_

#include <string>
#include <string_view>

#include "compiler/xml_frontend.h"

namespace biimaps::schema {

// The text of schema/biimaps.xsd, as built into this binary.
std::string_view PlanSchema();

// Front-end options that validate against PlanSchema().
FrontEndOptions ValidatingOptions();

// LoadPlanFile with the embedded schema: what every command uses.
[[nodiscard]] LoadResult LoadPlan(const std::string& path,
                                  DiagnosticSink& sink);

}  // namespace biimaps::schema

#endif  // BIIMAPS_SCHEMA_PLAN_SCHEMA_H_
