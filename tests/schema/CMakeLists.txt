# Tests for schema/.

# A second, independent validator: libxml2's xmllint must agree with the
# front end on the schema validity of every plan in plans/ and tests/data/.
biimaps_test(xmllint_agreement_test
  SOURCES xmllint_agreement_test.cc
  LIBS biimaps_schema)

# The example plans: clean, and what their comments say they are.
biimaps_test(example_plans_test
  SOURCES example_plans_test.cc
  LIBS biimaps_schema biimaps_lint)
