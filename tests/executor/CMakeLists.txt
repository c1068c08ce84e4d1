# Tests for executor/ and executor/sim/.
biimaps_test(executor_test
  SOURCES blackboard_test.cc
  LIBS biimaps_executor biimaps_schema)
