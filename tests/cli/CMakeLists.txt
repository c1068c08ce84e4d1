# Tests for cli/. Unit tests of the printers and the command line, then the
# golden runner over tests/data and the checks that keep the diagnostics
# table, its tests and its docs in step.
biimaps_test(cli_unit_test
  SOURCES app_test.cc config_command_test.cc exit_keep_test.cc
          habits_test.cc
  LIBS biimaps_cli)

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

# sweep --shard, --merge and --emit-slurm end to end: merged parts are the
# one-process CSV, bad sets of parts are refused naming the shard.
biimaps_test(cli_sweep_merge_test
  SOURCES sweep_merge_test.cc
  LIBS biimaps_cli)

# study --shard, --merge and --emit-slurm end to end: the merged study is
# the one-process study, byte for byte, in every file and the table.
biimaps_test(cli_study_merge_test
  SOURCES study_merge_test.cc
  LIBS biimaps_cli)

# biimaps estimate end to end: shapes, the interval, bad input.
biimaps_test(cli_estimate_command_test
  SOURCES estimate_command_test.cc
  LIBS biimaps_cli)

# Man pages and completions (cli/manual.h) against the binary's --help,
# groff, man, bash, zsh and fish.
add_test(NAME cli_manual
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/manual_test.sh ${PROJECT_BINARY_DIR})

# docs/tutorial.md, run: every command of it, its output as shown.
add_test(NAME cli_tutorial
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tutorial_test.py
                 ${PROJECT_SOURCE_DIR}/docs/tutorial.md ${PROJECT_BINARY_DIR}/cli)

# The commands that drive the other phases, end to end: compile, decompile
# and inspect; render; sim.
biimaps_test(compiler_binary_cli_test
  SOURCES binary_cli_test.cc
  LIBS biimaps_cli)
biimaps_test(render_command_test
  SOURCES render_command_test.cc
  LIBS biimaps_cli tinyxml2::tinyxml2)
biimaps_test(sim_command_test
  SOURCES sim_command_test.cc
  LIBS biimaps_cli)

# The hostile corpus through the executable: exit codes and located
# errors, damaged binaries, no control character on the terminal, output
# paths that are inputs, devices or links.
biimaps_test(cli_hostile_test
  SOURCES hostile_cli_test.cc
  LIBS biimaps_cli)
add_dependencies(cli_hostile_test biimaps)

# Keyed frames and the adversary: keygen --fleet, sim and sweep options.
biimaps_test(cli_adversary_test
  SOURCES adversary_command_test.cc
  LIBS biimaps_cli)

# biimaps export and sim --track, opened by GDAL's ogrinfo (gdal-bin).
add_test(NAME cli_gis_export
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gis_export_test.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_gis_export PROPERTIES
                     SKIP_REGULAR_EXPRESSION "SKIPPED: ogrinfo")

biimaps_test(map_command_test
  SOURCES map_command_test.cc
  LIBS biimaps_cli)

# The executables load no drawing library (Graphviz, librsvg, cairo) until
# `render` writes SVG or PNG through the drawing module; a missing module
# is a located error.
add_test(NAME cli_startup_libs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/startup_libs_test.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})

# With BIIMAPS_STATIC_XERCES the executables neither link nor load libcurl
# and its ~30 libraries (cmake/xerces.cmake); skipped, with a message, in
# a build with the shared xerces-c.
add_test(NAME cli_static_xerces
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/static_xerces_test.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${BIIMAPS_STATIC_XERCES})
set_tests_properties(cli_static_xerces PROPERTIES SKIP_RETURN_CODE 77)
