// SPDX-License-Identifier: Apache-2.0
// The plan language's XSD, compiled in (schema/biimaps.xsd).
#ifndef BIIMAPS_SCHEMA_PLAN_SCHEMA_H_
#define BIIMAPS_SCHEMA_PLAN_SCHEMA_H_

#include <span>
#include <string>
#include <string_view>

#include "compiler/xml_frontend.h"

namespace biimaps::schema {

// The text of schema/biimaps.xsd, as built into this binary.
std::string_view PlanSchema();

// PlanSchema()'s grammar, serialised when this binary was built
// (SerializeGrammar, compiler/xerces_reader.h); empty in a cross build.
std::span<const unsigned char> PlanGrammar();

// Front-end options that validate against PlanSchema(), with
// PlanGrammar() as its grammar (FrontEndOptions::schema_grammar).
FrontEndOptions ValidatingOptions();

// LoadPlanFile with the embedded schema: what every command uses.
[[nodiscard]] LoadResult LoadPlan(const std::string& path,
                                  DiagnosticSink& sink);

}  // namespace biimaps::schema

#endif  // BIIMAPS_SCHEMA_PLAN_SCHEMA_H_
