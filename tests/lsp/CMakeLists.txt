# Tests for lsp/: the pieces (framing, positions, the outline), the server
# in-process through streams, and the `biimaps lsp` executable through
# real pipes; then a real client, neovim, headless.
biimaps_test(lsp_test
  SOURCES lsp_unit_test.cc lsp_protocol_test.cc lsp_pipe_test.cc
          lsp_format_test.cc lsp_cancel_test.cc lsp_edit_speed_test.cc
          lsp_incremental_test.cc lsp_deep_stop_test.cc lsp_config_test.cc
          lsp_plan_patch_test.cc lsp_neutral_edit_test.cc
  LIBS biimaps_lsp)
add_dependencies(lsp_test biimaps)

add_test(NAME lsp_neovim
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/neovim_test.sh
                 $<TARGET_FILE:biimaps> ${PROJECT_SOURCE_DIR})
set_tests_properties(lsp_neovim PROPERTIES TIMEOUT 120
                     SKIP_REGULAR_EXPRESSION "SKIPPED: nvim is not installed")
