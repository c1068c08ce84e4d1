# Tests for executor/ and executor/sim/.
biimaps_test(executor_test
  SOURCES blackboard_test.cc priority_test.cc
  LIBS biimaps_executor biimaps_schema)

biimaps_test(explorer_test
  SOURCES explorer_test.cc
  LIBS biimaps_executor biimaps_sim biimaps_schema)

biimaps_test(sim_test
  SOURCES sim_test.cc
  LIBS biimaps_sim biimaps_schema)

# HalfLanes' index against the pairwise search it replaced.
biimaps_test(survey_test
  SOURCES survey_test.cc
  LIBS biimaps_sim)

# The executor's invariants on every step (executor/sim/invariants.h).
biimaps_test(invariants_test
  SOURCES invariants_test.cc
  LIBS biimaps_sim biimaps_schema)

biimaps_test(stoplight_test
  SOURCES stoplight_test.cc
  LIBS biimaps_sim biimaps_schema)

biimaps_test(sweep_test
  SOURCES sweep_test.cc
  LIBS biimaps_sim biimaps_schema)

# Keyed frames against the simulated adversary: keyed it changes nothing,
# unkeyed its forged completions cost efficiency.
biimaps_test(adversary_test
  SOURCES adversary_test.cc
  LIBS biimaps_sim biimaps_schema)

# The generated MCM family (every member through the real front end and
# linter) and the study across plans.
biimaps_test(mcm_family_test
  SOURCES mcm_family_test.cc
  LIBS biimaps_sim biimaps_schema biimaps_lint)

biimaps_test(study_test
  SOURCES study_test.cc
  LIBS biimaps_sim biimaps_schema)

# The parts of a sharded sweep and their merge.
biimaps_test(sweep_parts_test
  SOURCES sweep_parts_test.cc
  LIBS biimaps_sim)

# The parts of a sharded study and their merge.
biimaps_test(study_parts_test
  SOURCES study_parts_test.cc
  LIBS biimaps_sim)
# Mission-cost selection (biimaps-opt): the planner, the rules held in
# real agents on repository and generated plans, determinism.
biimaps_test(opt_selection_test
  SOURCES opt_selection_test.cc
  LIBS biimaps_sim biimaps_schema)

# The simulator's speed: a benchmark, not a test.
if(BIIMAPS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(sweep_benchmark sweep_benchmark.cc)
  target_link_libraries(sweep_benchmark PRIVATE biimaps_sim biimaps_schema
                        benchmark::benchmark)
  target_compile_options(sweep_benchmark PRIVATE ${BIIMAPS_WARNINGS})
  target_compile_definitions(sweep_benchmark PRIVATE
    BIIMAPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The dirty-set evaluation against full evaluation: goal states after
# every input, and whole simulated runs byte for byte.
biimaps_test(dirty_set_test
  SOURCES dirty_set_test.cc
  LIBS biimaps_sim biimaps_schema)

# Copies of a goal state sharing its graph until one instantiates a target
# (copy on write) against states built alone, after every input.
biimaps_test(shared_shape_test
  SOURCES shared_shape_test.cc
  LIBS biimaps_sim biimaps_schema)
