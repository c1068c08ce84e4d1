# report/: what a lint run found, and its printers: text for terminals
# (with source snippets), JSON, SARIF 2.1.0, the rule docs behind `rules`
# and `explain`; and the lint chain that finds it (lint_run.h: front end
# with the schema, linter, deep check), run by cli/ and lsp/. On top of
# compiler/, schema/, lint/ and executor/; used by cli/, lsp/ and by
# programs that embed the linter.
biimaps_library(biimaps_report
  diagnostic_printer.cc
  json_output.cc
  lint_report.cc
  lint_run.cc
  rule_docs.cc
  sarif_output.cc
  source_cache.cc
  terminal.cc
)
target_link_libraries(biimaps_report
  PUBLIC biimaps_compiler biimaps_schema biimaps_lint biimaps_executor
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
