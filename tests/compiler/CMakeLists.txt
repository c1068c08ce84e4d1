# Tests for compiler/. One biimaps_test per concept; add yours below.
find_package(Threads REQUIRED)
biimaps_test(compiler_frontend_test
  SOURCES xml_frontend_test.cc plan_builder_test.cc source_loc_test.cc
          diagnostic_test.cc atomic_file_test.cc frontend_cache_test.cc
          overlapped_load_test.cc xml_scan_test.cc
  LIBS biimaps_schema biimaps_compiler Threads::Threads)

# The binary plan format, fingerprint and status frame (docs/binary-format.md).
biimaps_test(compiler_binary_test
  SOURCES binary_roundtrip_test.cc binary_golden_test.cc binary_hostile_test.cc
          fingerprint_test.cc status_frame_test.cc binary_rule_help_test.cc
          binary_bitstream_test.cc operations_table_test.cc
  LIBS biimaps_lint biimaps_schema biimaps_compiler)
# Signed plans: Ed25519 trailer, key files, the trusted loader.
biimaps_test(compiler_plan_signature_test
  SOURCES plan_signature_test.cc
  LIBS biimaps_lint biimaps_schema biimaps_compiler)

# Hostile and edge-case documents through the front end, and the paper's
# Figure 2 plan.
biimaps_test(frontend_hostile_test
  SOURCES frontend_hostile_test.cc
  LIBS biimaps_schema biimaps_lint Threads::Threads)

# Effective priority: ranks against the definition, deep plans.
biimaps_test(compiler_effective_priority_test
  SOURCES effective_priority_test.cc
  LIBS biimaps_compiler)

# The one XML escaper the hand-built writers share.
biimaps_test(compiler_xml_escape_test
  SOURCES xml_escape_test.cc
  LIBS biimaps_compiler)

# compiler/geodesy.h against GeographicLib's CartConvert (geographiclib-tools).
biimaps_test(compiler_geodesy_test
  SOURCES geodesy_test.cc
  LIBS biimaps_compiler)

# Georeferenced plans: front end, binary geo section, decompile.
biimaps_test(compiler_geo_plan_test
  SOURCES geo_plan_test.cc
  LIBS biimaps_lint biimaps_schema biimaps_compiler)
