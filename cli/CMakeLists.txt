# cli/ is the only user of CLI11 and the only place that chains phases.
# Every command is one <name>_command.cc; add yours to
# BIIMAPS_CLI11_SOURCES and its library to the target_link_libraries line.

# The files that include <CLI/CLI.hpp>. CLI11 is header-only and costs
# about 8 s of compile time in every file that includes it (code for its
# inline functions and validator objects; a precompiled header saves only
# a third of that), so these are compiled as one unity file and the other
# files on their own. The merged files share one anonymous namespace:
# their helpers need distinct names. -DCMAKE_UNITY_BUILD=OFF compiles them
# one by one again (cheaper when editing one command: the group
# recompiles whole).
set(BIIMAPS_CLI11_SOURCES
  app.cc
  compile_command.cc
  decompile_command.cc
  explain_command.cc
  generate_command.cc
  inspect_command.cc
  lint_command.cc
  plan_input.cc
  render_command.cc
  rules_command.cc
  schema_command.cc
  sim_command.cc
  study_command.cc
  sweep_command.cc
)
biimaps_library(biimaps_cli
  ${BIIMAPS_CLI11_SOURCES}
  binary_plan_io.cc
  commands.cc
  diagnostic_printer.cc
  json_output.cc
  lint_pipeline.cc
  lint_report.cc
  output_paths.cc
  rule_docs.cc
  sarif_output.cc
  sim_plan_io.cc
  source_cache.cc
  stoplight_script_io.cc
  terminal.cc
)
set_source_files_properties(${BIIMAPS_CLI11_SOURCES} PROPERTIES
  UNITY_GROUP cli11)
if(NOT DEFINED CMAKE_UNITY_BUILD OR CMAKE_UNITY_BUILD)
  set_target_properties(biimaps_cli PROPERTIES
    UNITY_BUILD ON
    UNITY_BUILD_MODE GROUP)
endif()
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
