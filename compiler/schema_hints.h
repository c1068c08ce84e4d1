// "Did you mean" for the schema's names in BIM002 messages: xerces-c says
// which element or attribute it did not expect, and this adds the closest
// allowed name as the diagnostic's help (compiler/spelling.h).
#ifndef BIIMAPS_COMPILER_SCHEMA_HINTS_H_
#define BIIMAPS_COMPILER_SCHEMA_HINTS_H_

#include <string>
#include <string_view>

#include "compiler/diagnostic.h"

namespace biimaps {

// The help for one BIM002 message, or "" when there is none:
//   element 'X' is not allowed for content model '(a,b*,...)'
//     -> the closest name of the content model;
//   attribute 'X' is not declared for element 'E'
//     -> the closest attribute name the schema `xsd` declares anywhere
//        (xerces does not list the element's own).
[[nodiscard]] std::string SchemaNameHint(std::string_view message,
                                         std::string_view xsd);

// Passes every diagnostic on to `next`, with SchemaNameHint as the help of
// each BIM002 that has none.
class SchemaHintSink : public DiagnosticSink {
 public:
  SchemaHintSink(std::string_view xsd, DiagnosticSink& next)
      : xsd_(xsd), next_(next) {}
  void Report(Diagnostic diagnostic) override;

 private:
  std::string_view xsd_;
  DiagnosticSink& next_;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_SCHEMA_HINTS_H_
