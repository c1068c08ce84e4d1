# Developer tools (not installed): plangen writes generated plans for
# benchmarks and scale tests.
add_executable(plangen plangen.cc)
target_compile_options(plangen PRIVATE ${BIIMAPS_WARNINGS})

# xsdcheck: xerces' validating parse alone, the yardstick scripts/bench.sh
# sets `biimaps lint` beside (docs/performance.md).
add_executable(xsdcheck xsdcheck.cc)
target_link_libraries(xsdcheck PRIVATE XercesC::XercesC)
target_compile_options(xsdcheck PRIVATE ${BIIMAPS_WARNINGS})
