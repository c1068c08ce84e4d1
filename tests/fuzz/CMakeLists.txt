# The fuzz targets, two ways.
#
# With BIIMAPS_FUZZ=ON (clang): libFuzzer targets. The libraries are built
# with -fsanitize=fuzzer-no-link so coverage guides the search through our
# own code; Debian's xerces-c is not instrumented. scripts/fuzz.sh runs
# them.
#
# Always: TARGET_replay, the same entry point with tests/fuzz/
# replay_main.cc as its driver, and a test that replays the target's
# corpus (tests/fuzz/corpus/TARGET/) through it, so the normal suite keeps
# every input the fuzzers ever kept (docs/security.md, "Fuzzing that
# accumulates").
set(BIIMAPS_FUZZ_TARGETS frontend_fuzz binary_plan_fuzz status_frame_fuzz
    blackboard_fuzz)

# The libraries of fuzz target `name`, linked into executable `target`.
function(biimaps_fuzz_libs target name)
  if(name STREQUAL "blackboard_fuzz")
    # Frame sequences into blackboards, with the executor's invariants.
    target_link_libraries(${target} PRIVATE biimaps_sim biimaps_schema)
  else()
    target_link_libraries(${target} PRIVATE biimaps_lint biimaps_schema
                          biimaps_compiler)
  endif()
  # Plans the front end and linter accept go on through render's DOT writer.
  if(name STREQUAL "frontend_fuzz")
    target_link_libraries(${target} PRIVATE biimaps_render)
  endif()
endfunction()

foreach(target ${BIIMAPS_FUZZ_TARGETS})
  if(BIIMAPS_FUZZ)
    add_executable(${target} ${target}.cc)
    biimaps_fuzz_libs(${target} ${target})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endif()
  add_executable(${target}_replay ${target}.cc replay_main.cc)
  biimaps_fuzz_libs(${target}_replay ${target})
  target_compile_definitions(${target}_replay PRIVATE BIIMAPS_FUZZ_REPLAY)
  target_compile_options(${target}_replay PRIVATE ${BIIMAPS_WARNINGS})
  add_test(NAME fuzz_corpus_${target}
           COMMAND ${target}_replay
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
endforeach()
