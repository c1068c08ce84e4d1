# pre-commit hooks provided by biimaps (https://pre-commit.com).
# The hook runs the installed `biimaps-lint` on the staged plan files; see
# docs/ci-integration.md for how to install it and restrict it to plans.
- id: biimaps-lint
  name: biimaps lint
  description: >-
    Check BIIMAPS mission plans: schema, names and ids, dependency cycles,
    goals that can never complete, constraints that can never hold, locks,
    floating goals, fleet capabilities and operation parameters.
  entry: biimaps-lint
  language: system
  files: \.xml$
  types: [file]
  require_serial: false
