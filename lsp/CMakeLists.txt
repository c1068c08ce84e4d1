# The language server (docs/editors.md): on top of compiler/, schema/,
# lint/ and executor/ (the deep check), like cli/, and not on cli/; the
# lint chain is report/'s (lint_run.h), the same as `biimaps lint`'s.
find_package(Threads REQUIRED)
biimaps_library(biimaps_lsp
  analysis.cc
  document.cc
  features.cc
  format.cc
  incremental.cc
  json_rpc.cc
  name_index.cc
  plan_patch.cc
  project_config.cc
  schema_model.cc
  schema_shortcut.cc
  server.cc
  text_position.cc
  uri.cc
  xml_outline.cc
)
target_link_libraries(biimaps_lsp PUBLIC
  biimaps_compiler
  biimaps_schema
  biimaps_lint
  biimaps_config
  biimaps_executor
  biimaps_report
  nlohmann_json::nlohmann_json
  Threads::Threads
)
target_compile_definitions(biimaps_lsp PRIVATE
  BIIMAPS_VERSION="${PROJECT_VERSION}")
