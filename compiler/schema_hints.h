// SPDX-License-Identifier: Apache-2.0
// "Did you mean" for the schema's names in BIM002 messages: xerces-c says
// which element or attribute it did not expect, and this adds the closest
// allowed name as the diagnostic's help (compiler/spelling.h).
#ifndef BIIMAPS_COMPILER_SCHEMA_HINTS_H_
#define BIIMAPS_COMPILER_SCHEMA_HINTS_H_

#include <string>
#include <string_view>
#include <vector>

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

// Between the xerces-c error handler and the rest: passes every
// diagnostic on to `next`, with SchemaNameHint as the help of each BIM002
// that has none, and one BIM002 for one misplaced element. xerces-c
// reports an element that its parent's content model does not allow three
// ways at the same position: "no declaration found for element 'X'", then
// "attribute 'A' is not declared for element 'X'" for each attribute, then
// "element 'X' is not allowed for content model '...'". The first two are
// held, and dropped when the third follows for the same element at the
// same position; otherwise (an undeclared root, say) they are passed on
// unchanged, so no distinct error is hidden. Held diagnostics are passed
// on before any other and at Flush (or destruction).
class SchemaHintSink : public DiagnosticSink {
 public:
  SchemaHintSink(std::string_view xsd, DiagnosticSink& next)
      : xsd_(xsd), next_(next) {}
  SchemaHintSink(const SchemaHintSink&) = delete;
  SchemaHintSink& operator=(const SchemaHintSink&) = delete;
  ~SchemaHintSink() override { Flush(); }
  void Report(Diagnostic diagnostic) override;
  void Flush();

 private:
  // Whether `d` is a consequence of the held undeclared element.
  bool Holds(const Diagnostic& d);
  void Pass(Diagnostic d);

  std::string_view xsd_;
  DiagnosticSink& next_;
  std::vector<Diagnostic> held_;
  std::string held_element_;  // the element of held_.front()
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_SCHEMA_HINTS_H_
