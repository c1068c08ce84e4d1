# Tests for cli/. Unit tests of the printers and the command line, then the
# golden runner over tests/data and the checks that keep the diagnostics
# table, its tests and its docs in step.
biimaps_test(cli_unit_test
  SOURCES diagnostic_printer_test.cc json_output_test.cc sarif_output_test.cc
          app_test.cc habits_test.cc
  LIBS biimaps_cli)
target_compile_definitions(cli_unit_test PRIVATE
  BIIMAPS_VERSION="${PROJECT_VERSION}")

biimaps_test(cli_golden_test
  SOURCES golden_test.cc code_coverage_test.cc rule_help_examples_test.cc
          docs_test.cc sarif_schema_test.cc
  LIBS biimaps_cli)

# Every command that writes a file leaves an earlier file intact when it
# fails, when the write fails and when it is killed (runs the executable).
biimaps_test(cli_atomic_output_test
  SOURCES atomic_output_test.cc
  LIBS biimaps_cli)
add_dependencies(cli_atomic_output_test biimaps)

# A 100,000-deep plan through lint, DOT, the binary format, decompile and
# sim: no stage recurses on depth.
biimaps_test(cli_deep_plan_test
  SOURCES deep_plan_test.cc
  LIBS biimaps_cli)

# lint and compile on plans big enough to be validated on a second thread
# (LoadPlanFileThen): the same report and output as the reference path.
biimaps_test(cli_big_plan_test
  SOURCES big_plan_test.cc
  LIBS biimaps_cli)

# generate mcm and study end to end: determinism, option errors, the same
# study whatever --jobs and wherever its plans come from.
biimaps_test(cli_study_command_test
  SOURCES study_command_test.cc
  LIBS biimaps_cli)
