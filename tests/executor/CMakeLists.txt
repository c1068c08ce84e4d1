# Tests for executor/ and executor/sim/.
biimaps_test(executor_test
  SOURCES blackboard_test.cc
  LIBS biimaps_executor biimaps_schema)

biimaps_test(sim_test
  SOURCES sim_test.cc
  LIBS biimaps_sim biimaps_schema)

biimaps_test(sweep_test
  SOURCES sweep_test.cc
  LIBS biimaps_sim biimaps_schema)

biimaps_test(sim_command_test
  SOURCES sim_command_test.cc
  LIBS biimaps_cli)
