// SPDX-License-Identifier: Apache-2.0
// The stoplight script's XSD, compiled in (schema/stoplight-script.xsd;
// the format is in docs/stoplight.md).
#ifndef BIIMAPS_SCHEMA_STOPLIGHT_SCHEMA_H_
#define BIIMAPS_SCHEMA_STOPLIGHT_SCHEMA_H_

#include <string>
#include <string_view>

#include "compiler/stoplight_script_file.h"

namespace biimaps::schema {

// The text of schema/stoplight-script.xsd, as built into this binary.
std::string_view StoplightScriptSchema();

// LoadStoplightScriptFile with the embedded schema.
[[nodiscard]] StoplightScriptLoad LoadStoplightScript(const std::string& path,
                                                      DiagnosticSink& sink);

}  // namespace biimaps::schema

#endif  // BIIMAPS_SCHEMA_STOPLIGHT_SCHEMA_H_
