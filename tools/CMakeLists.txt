# Developer tools (not installed): plangen writes generated plans for
# benchmarks and scale tests.
add_executable(plangen plangen.cc)
target_compile_options(plangen PRIVATE ${BIIMAPS_WARNINGS})
