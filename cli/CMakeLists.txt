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
  adversary_options.cc
  app.cc
  compile_command.cc
  decompile_command.cc
  estimate_command.cc
  explain_command.cc
  export_command.cc
  generate_command.cc
  inspect_command.cc
  keygen_command.cc
  lint_command.cc
  lsp_command.cc
  manual.cc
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
  draw_module_loader.cc
  exit_keep.cc
  lint_config.cc
  output_paths.cc
  sim_plan_io.cc
  slurm_array.cc
  stoplight_script_io.cc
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
  biimaps_config
  biimaps_render
  biimaps_executor
  biimaps_sim
  biimaps_gis
  biimaps_report
  biimaps_map
  biimaps_lsp
  nlohmann_json::nlohmann_json
)
target_link_libraries(biimaps_cli PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(biimaps_cli PRIVATE
  BIIMAPS_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")

# The drawing module (cli/draw_module_abi.h): Graphviz for SVG and PNG of
# the tree, librsvg and cairo for PNG of the map, in a shared module that
# `biimaps render` loads with dlopen, so the other commands start without
# those libraries and the ~70 they pull in (docs/performance.md,
# "Start-up"). Installed in <libdir>/biimaps/modules (a directory of its
# own: CPack's Debian generator adds an ldconfig postinst for any shared
# object in /usr/lib or a directory right below it, which a private
# module does not need); the executables find it at
# the same path relative to themselves, and the build tree puts it at
# that path relative to cli/, so both trees work unchanged.
file(RELATIVE_PATH BIIMAPS_DRAW_MODULE_DIR_RELATIVE
     "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}/biimaps/modules")
set(BIIMAPS_DRAW_MODULE_RELATIVE
    "${BIIMAPS_DRAW_MODULE_DIR_RELATIVE}/biimaps_draw.so")
cmake_path(ABSOLUTE_PATH BIIMAPS_DRAW_MODULE_DIR_RELATIVE
           BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" NORMALIZE
           OUTPUT_VARIABLE BIIMAPS_DRAW_MODULE_BUILD_DIR)
target_compile_definitions(biimaps_cli PRIVATE
  BIIMAPS_DRAW_MODULE_RELATIVE="${BIIMAPS_DRAW_MODULE_RELATIVE}")
add_library(biimaps_draw MODULE draw_module.cc)
target_link_libraries(biimaps_draw PRIVATE biimaps_render biimaps_map)
target_include_directories(biimaps_draw PRIVATE
  ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_compile_options(biimaps_draw PRIVATE ${BIIMAPS_WARNINGS})
# Only biimaps_draw_api is exported; the static libraries' symbols stay
# inside the module.
target_link_options(biimaps_draw PRIVATE LINKER:--exclude-libs,ALL)
if(NOT BIIMAPS_SANITIZE AND NOT BIIMAPS_FUZZ)
  # A sanitizer's runtime lives in the executable: the module leaves its
  # symbols undefined there.
  target_link_options(biimaps_draw PRIVATE LINKER:--no-undefined)
endif()
set_target_properties(biimaps_draw PROPERTIES
  PREFIX ""
  OUTPUT_NAME biimaps_draw
  SUFFIX ".so"
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY "${BIIMAPS_DRAW_MODULE_BUILD_DIR}")
install(TARGETS biimaps_draw
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/biimaps/modules)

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
  # The static libraries name Graphviz, librsvg and cairo for their
  # drawing code, which only the module calls: --as-needed leaves those
  # libraries out of the executables (tests/cli/startup_libs_test.sh
  # checks their NEEDED entries).
  target_link_options(${exe} PRIVATE LINKER:--as-needed)
  add_dependencies(${exe} biimaps_draw)
endforeach()
install(TARGETS biimaps biimaps-lint biimaps-compile
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Man pages and shell completions, generated from the command tree at
# build time (cli/manual.h) into share/ of the build tree, and installed
# where man, bash-completion, zsh and fish look.
add_executable(biimaps-docgen docgen_main.cc)
target_link_libraries(biimaps-docgen PRIVATE biimaps_cli)
target_compile_options(biimaps-docgen PRIVATE ${BIIMAPS_WARNINGS})
set(BIIMAPS_DOCGEN_DIR ${PROJECT_BINARY_DIR}/share)
set(BIIMAPS_DOCGEN_STAMP ${BIIMAPS_DOCGEN_DIR}/docgen.stamp)
add_custom_command(OUTPUT ${BIIMAPS_DOCGEN_STAMP}
  COMMAND biimaps-docgen ${BIIMAPS_DOCGEN_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${BIIMAPS_DOCGEN_STAMP}
  DEPENDS biimaps-docgen
  COMMENT "Generating man pages and shell completions")
add_custom_target(biimaps_manual ALL DEPENDS ${BIIMAPS_DOCGEN_STAMP})
install(DIRECTORY ${BIIMAPS_DOCGEN_DIR}/man/man1
        DESTINATION ${CMAKE_INSTALL_MANDIR})
install(DIRECTORY ${BIIMAPS_DOCGEN_DIR}/completions/bash/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES ${BIIMAPS_DOCGEN_DIR}/completions/zsh/_biimaps
        DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)
install(DIRECTORY ${BIIMAPS_DOCGEN_DIR}/completions/fish/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d)
