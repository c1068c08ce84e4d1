# The linter: every static analysis of an accepted plan (docs/design.md,
# "Phases and exit codes"). One file per analysis family; the table of
# checks is in linter.cc.
biimaps_library(biimaps_lint
  achievability.cc
  constraint_domain.cc
  constraint_rules.cc
  cycle_check.cc
  cycle_rules.cc
  dependency_graph.cc
  filter.cc
  floating_rules.cc
  goal_rules.cc
  linter.cc
  lock_rules.cc
  operation_rules.cc
  plan_facts.cc
  fixes.cc
  reporter.cc
)
target_link_libraries(biimaps_lint PUBLIC biimaps_compiler)

# The project configuration file, biimaps.toml (lint/config.h): a library
# of its own, kept out of the installed ones, so that only the commands
# that read it link toml++.
find_package(tomlplusplus REQUIRED)
biimaps_library(biimaps_config config.cc)
target_link_libraries(biimaps_config
  PUBLIC biimaps_compiler
  PRIVATE tomlplusplus::tomlplusplus)
