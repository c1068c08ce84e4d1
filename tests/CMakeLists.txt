include(GoogleTest)

# biimaps_test(NAME SOURCES... LIBS libs...): a GoogleTest executable, with
# gmock's matchers (EXPECT_THAT(text, HasSubstr(...))), whose tests CTest
# discovers. Tests run with the repository root as working
# directory, so paths like plans/loch-earn.xml resolve.
function(biimaps_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # Compiling the tests' own sources is most of a CI build, and halves at
  # -O0 (the libraries under test are not affected: they are other targets).
  if(BIIMAPS_UNOPTIMIZED_TESTS)
    target_compile_options(${name} PRIVATE -O0)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest
                        GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    BIIMAPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BIIMAPS_BINARY_DIR="${PROJECT_BINARY_DIR}"
    BIIMAPS_DRAW_MODULE_FILE="$<TARGET_FILE:biimaps_draw>")
  # Commands run in-process find the drawing module by this path
  # (tests/cli/cli_test_util.h), not beside the test executable.
  add_dependencies(${name} biimaps_draw)
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(compiler)
add_subdirectory(schema)
add_subdirectory(lint)
add_subdirectory(render)
add_subdirectory(executor)
add_subdirectory(report)
add_subdirectory(map)
add_subdirectory(cli)
add_subdirectory(lsp)
add_subdirectory(install)
# The libFuzzer targets (BIIMAPS_FUZZ=ON) and, in every build, the replay
# of their corpora.
add_subdirectory(fuzz)

# The tables of docs/experiment.md come from scripts/experiment_tables.py.
add_test(NAME experiment_tables
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/experiment_tables_test.sh
                 ${PROJECT_SOURCE_DIR})

# The paired mission-time table of docs/experiment.md ("Mission-cost
# selection") comes from scripts/paired_time.py.
add_test(NAME paired_time
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/paired_time_test.sh
                 ${PROJECT_SOURCE_DIR})

# The pairing core of the benchmark scripts (docs/performance.md, "How the
# figures are taken").
add_test(NAME pairing
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/pairing_test.sh
                 ${PROJECT_SOURCE_DIR})

# Style: every C++ source is clang-format clean. The sources are the same
# in every build, so a sanitizer build (which runs the suite a second time
# in CI) leaves the check to the normal one.
if(NOT BIIMAPS_SANITIZE)
  add_test(NAME clang_format_clean
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/style/check_format.sh
                   ${PROJECT_SOURCE_DIR})
endif()

# The content keys by which scripts/tidy.sh skips files known clean.
add_test(NAME tidy_keys
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tidy_keys_test.sh
                 ${PROJECT_SOURCE_DIR})

# The Slurm recipe of docs/experiment.md against a throwaway single-node
# Slurm (slurm-wlm and munge from scripts/install-deps.sh); skipped, with
# a message, only when those are not installed.
add_test(NAME slurm_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/slurm_test.sh
                 $<TARGET_FILE:biimaps> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)

# The GNU parallel recipe of docs/experiment.md; skipped, with a message,
# only when parallel is not installed.
add_test(NAME parallel_shards
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/parallel_test.sh
                 $<TARGET_FILE:biimaps> ${PROJECT_SOURCE_DIR})
set_tests_properties(parallel_shards PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 150)

# Every source file carries its licence line (LICENSE, scripts/spdx.py).
add_test(NAME spdx_headers
  COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/spdx.py --check
          ${PROJECT_SOURCE_DIR})
set_tests_properties(spdx_headers PROPERTIES SKIP_RETURN_CODE 77)
