# SPDX-License-Identifier: Apache-2.0
# cmake -DINPUT=biimaps.xsd -DOUTPUT=plan_schema_data.cc
#       [-DSYMBOL=kPlanXsd] -P embed_xsd.cmake
if(NOT DEFINED SYMBOL)
  set(SYMBOL kPlanXsd)
endif()
get_filename_component(input_name "${INPUT}" NAME)
file(READ "${INPUT}" xsd)
string(FIND "${xsd}" ")xsd\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )xsd\"")
endif()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from schema/${input_name} by schema/embed_xsd.cmake.\n"
  "namespace biimaps::schema::internal {\n"
  "extern const char ${SYMBOL}[];\n"
  "const char ${SYMBOL}[] = R\"xsd(${xsd})xsd\";\n"
  "}  // namespace biimaps::schema::internal\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
