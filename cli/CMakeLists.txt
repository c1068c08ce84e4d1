# cli/ is the only user of CLI11 and the only place that chains phases.
# Every command is one <name>_command.cc; add yours to biimaps_cli and its
# library to the target_link_libraries line.
biimaps_library(biimaps_cli
  app.cc
  binary_plan_io.cc
  commands.cc
  compile_command.cc
  decompile_command.cc
  diagnostic_printer.cc
  explain_command.cc
  inspect_command.cc
  json_output.cc
  lint_command.cc
  lint_pipeline.cc
  lint_report.cc
  render_command.cc
  rule_docs.cc
  rules_command.cc
  sarif_output.cc
  schema_command.cc
  sim_command.cc
  sim_plan_io.cc
  source_cache.cc
  sweep_command.cc
  terminal.cc
)
target_link_libraries(biimaps_cli PUBLIC
  CLI11::CLI11
  biimaps_compiler
  biimaps_schema
  biimaps_lint
  biimaps_render
  biimaps_executor
  biimaps_sim
  nlohmann_json::nlohmann_json
)
target_compile_definitions(biimaps_cli PRIVATE
  BIIMAPS_VERSION="${PROJECT_VERSION}")

# One main, three installed names. A fixed-command executable behaves as
# `biimaps <command> ARGS...`.
add_executable(biimaps main.cc)
add_executable(biimaps-lint main.cc)
add_executable(biimaps-compile main.cc)
target_compile_definitions(biimaps-lint PRIVATE BIIMAPS_FIXED_COMMAND="lint")
target_compile_definitions(biimaps-compile PRIVATE
  BIIMAPS_FIXED_COMMAND="compile")
foreach(exe biimaps biimaps-lint biimaps-compile)
  target_link_libraries(${exe} PRIVATE biimaps_cli)
  target_compile_options(${exe} PRIVATE ${BIIMAPS_WARNINGS})
endforeach()
install(TARGETS biimaps biimaps-lint biimaps-compile
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
