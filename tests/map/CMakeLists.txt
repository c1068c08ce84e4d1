# Tests for map/ (`render --view map` and `sim --replay` themselves are
# tested in tests/cli/map_command_test.cc). Golden SVGs of the example
# plans are in golden/ (BIIMAPS_UPDATE_GOLDEN=1 rewrites them).
biimaps_test(map_unit_test
  SOURCES graticule_test.cc map_view_test.cc png_test.cc replay_test.cc
  LIBS biimaps_map biimaps_schema biimaps_lint tinyxml2::tinyxml2)

# The HTML replay in a real browser: headless chromium loads it, runs its
# script without errors, shows different things at two times, and takes
# the screenshot docs/executor.md shows (skipped, saying so, without
# chromium).
add_test(NAME map_replay_browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay_browser_test.sh
                 $<TARGET_FILE:biimaps> ${PROJECT_SOURCE_DIR})
set_tests_properties(map_replay_browser PROPERTIES SKIP_RETURN_CODE 77
                     TIMEOUT 240)
