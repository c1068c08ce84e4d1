# The linter: every static analysis of an accepted plan (issue 3). One
# file per analysis family; the table of checks is in linter.cc.
biimaps_library(biimaps_lint
  achievability.cc
  constraint_domain.cc
  constraint_rules.cc
  cycle_check.cc
  cycle_rules.cc
  dependency_graph.cc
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
