biimaps_library(biimaps_compiler
  atomic_file.cc
  binary_reader.cc
  binary_writer.cc
  bit_stream.cc
  diagnostic.cc
  fingerprint.cc
  plan_builder.cc
  plan.cc
  rule_help.cc
  source_loc.cc
  stoplight_script_file.cc
  status_frame.cc
  xml_frontend.cc
  xml_scan.cc
  xml_writer.cc
)
target_link_libraries(biimaps_compiler PUBLIC fmt::fmt PRIVATE XercesC::XercesC tinyxml2::tinyxml2)
