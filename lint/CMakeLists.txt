# The linter: every static analysis of an accepted plan (issue 3).
biimaps_library(biimaps_lint
  linter.cc
  lock_rules.cc
  plan_facts.cc
  reporter.cc
)
target_link_libraries(biimaps_lint PUBLIC biimaps_compiler)
