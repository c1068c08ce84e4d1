# Tests for compiler/. One biimaps_test per concept; add yours below.
find_package(Threads REQUIRED)
biimaps_test(compiler_frontend_test
  SOURCES xml_frontend_test.cc plan_builder_test.cc source_loc_test.cc
          diagnostic_test.cc atomic_file_test.cc frontend_cache_test.cc
          overlapped_load_test.cc xml_scan_test.cc spelling_test.cc
          plan_files_test.cc byte_hash_test.cc position_map_test.cc
  LIBS biimaps_schema biimaps_compiler Threads::Threads)

# The binary plan format, fingerprint and status frame (docs/binary-format.md).
biimaps_test(compiler_binary_test
  SOURCES binary_roundtrip_test.cc binary_golden_test.cc binary_hostile_test.cc
          fingerprint_test.cc status_frame_test.cc binary_rule_help_test.cc
          binary_bitstream_test.cc operations_table_test.cc binary_v3_test.cc
          operation_extra_test.cc
  LIBS biimaps_lint biimaps_schema biimaps_compiler)
# Signed plans: Ed25519 trailer, key files, the trusted loader.
biimaps_test(compiler_plan_signature_test
  SOURCES plan_signature_test.cc
  LIBS biimaps_lint biimaps_schema biimaps_compiler)
# Keyed status frames: fleet key file, tag, stamp, the receiver's gate.
biimaps_test(compiler_frame_auth_test
  SOURCES frame_auth_test.cc
  LIBS biimaps_lint biimaps_schema biimaps_compiler)

# Hostile and edge-case documents through the front end, and the paper's
# Figure 2 plan.
biimaps_test(frontend_hostile_test
  SOURCES frontend_hostile_test.cc
  LIBS biimaps_schema biimaps_lint Threads::Threads)

# The rest of the hostile corpus: numbers, invalid UTF-8, huge inputs,
# each through the front end and linter, the clean ones on through the
# binary format, DOT and a simulated run (tests/cli/hostile_cli_test.cc
# runs the corpus through the executable).
biimaps_test(hostile_corpus_test
  SOURCES hostile_corpus_test.cc
  LIBS biimaps_schema biimaps_lint biimaps_render biimaps_sim)

# The second round of hostile shapes: cancellation, the diagnostic cap,
# escaping, the one id and name rule, DOCTYPEs anywhere, the deep check's
# budget.
biimaps_test(hostile_round2_test
  SOURCES hostile_round2_test.cc
  LIBS biimaps_schema biimaps_report biimaps_executor Threads::Threads)

# Effective priority: ranks against the definition, deep plans.
biimaps_test(compiler_effective_priority_test
  SOURCES effective_priority_test.cc
  LIBS biimaps_compiler)

# Status and StatusOr, the one type for failures of the environment.
biimaps_test(compiler_status_test
  SOURCES status_test.cc
  LIBS biimaps_compiler)

# The one XML escaper the hand-built writers share.
biimaps_test(compiler_xml_escape_test
  SOURCES xml_escape_test.cc
  LIBS biimaps_compiler)

# The lean IR's value types (compiler/compact.h).
biimaps_test(compiler_compact_test
  SOURCES compact_test.cc
  LIBS biimaps_compiler)

# compiler/geodesy.h against GeographicLib's CartConvert (geographiclib-tools).
biimaps_test(compiler_geodesy_test
  SOURCES geodesy_test.cc
  LIBS biimaps_compiler)

# Georeferenced plans: front end, binary geo section, decompile.
biimaps_test(compiler_geo_plan_test
  SOURCES geo_plan_test.cc
  LIBS biimaps_lint biimaps_schema biimaps_compiler)

# libcurl on demand (compiler/curl_on_demand.h): only in a build that
# links xerces statically (cmake/xerces.cmake), where it replaces libcurl.
if(BIIMAPS_STATIC_XERCES)
  biimaps_test(compiler_curl_on_demand_test
    SOURCES curl_on_demand_test.cc
    LIBS biimaps_compiler)
endif()

# The plan schema's grammar serialised at build time: read at start-up,
# reporting what the parsed grammar reports, and never used when it was
# made from another schema text or is damaged.
biimaps_test(compiler_serialized_grammar_test
  SOURCES serialized_grammar_test.cc
  LIBS biimaps_schema biimaps_compiler)
