// SPDX-License-Identifier: Apache-2.0
#include "schema/stoplight_schema.h"

namespace biimaps::schema {
namespace internal {
extern const char kStoplightScriptXsd[];
}  // namespace internal

std::string_view StoplightScriptSchema() {
  return internal::kStoplightScriptXsd;
}

StoplightScriptLoad LoadStoplightScript(const std::string& path,
                                        DiagnosticSink& sink) {
  return LoadStoplightScriptFile(path, StoplightScriptSchema(), sink);
}

}  // namespace biimaps::schema
