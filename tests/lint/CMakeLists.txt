# Tests for lint/: one file per analysis family, plus the framework
# (registry, suppression, --disable) and plans of 100,000 goals.
biimaps_test(lint_test
  SOURCES
    achievability_test.cc
    compact_structures_test.cc
    constraint_domain_test.cc
    cycle_check_test.cc
    floating_rules_test.cc
    goal_rules_test.cc
    linter_test.cc
    lock_rules_test.cc
    operation_rules_test.cc
    scale_test.cc
  LIBS biimaps_lint biimaps_schema)

biimaps_test(lint_config_test
  SOURCES config_test.cc
  LIBS biimaps_config)
