biimaps_library(biimaps_compiler
  atomic_file.cc
  attribute_values.cc
  binary_reader.cc
  binary_writer.cc
  prefix_code.cc
  bit_stream.cc
  byte_hash.cc
  diagnostic.cc
  effective_priority.cc
  file_io.cc
  fingerprint.cc
  frame_auth.cc
  key_file.cc
  geodesy.cc
  input_screen.cc
  plan_builder.cc
  plan_geo.cc
  plan_resolve.cc
  plan_files.cc
  plan.cc
  position_map.cc
  plan_signature.cc
  rule_help.cc
  schema_hints.cc
  source_loc.cc
  spelling.cc
  stoplight_script_file.cc
  text_scan.cc
  status_frame.cc
  xerces_reader.cc
  xml_frontend.cc
  xml_escape.cc
  xml_scan.cc
  xml_writer.cc
)
target_link_libraries(biimaps_compiler PUBLIC fmt::fmt PRIVATE biimaps_xerces tinyxml2::tinyxml2
  PkgConfig::SODIUM PkgConfig::GEOGRAPHICLIB)

# The docs' address in SARIF helpUri and the language server's links
# (compiler/rule_help.h): where the Debian package installs them unless a
# build points at a hosted copy.
set(BIIMAPS_DOCS_URL "file:///usr/share/doc/biimaps" CACHE STRING
    "Base URI of the installed docs/ pages, for links to rule docs")
set_property(SOURCE rule_help.cc APPEND PROPERTY COMPILE_DEFINITIONS
             BIIMAPS_DOCS_URL="${BIIMAPS_DOCS_URL}")
