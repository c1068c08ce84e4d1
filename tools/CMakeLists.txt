# Developer tools (not installed): plangen writes generated plans for
# benchmarks and scale tests.
add_executable(plangen plangen.cc)
target_compile_options(plangen PRIVATE ${BIIMAPS_WARNINGS})

# xsdcheck: xerces' validating parse alone, the yardstick scripts/bench.sh
# sets `biimaps lint` beside (docs/performance.md). It links xerces as
# biimaps does (cmake/xerces.cmake), so the two start the same library.
add_executable(xsdcheck xsdcheck.cc)
target_link_libraries(xsdcheck PRIVATE biimaps_xerces)
target_compile_options(xsdcheck PRIVATE ${BIIMAPS_WARNINGS})
