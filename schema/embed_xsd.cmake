# cmake -DINPUT=biimaps.xsd -DOUTPUT=plan_schema_data.cc -P embed_xsd.cmake
file(READ "${INPUT}" xsd)
string(FIND "${xsd}" ")xsd\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )xsd\"")
endif()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from schema/biimaps.xsd by schema/embed_xsd.cmake.\n"
  "namespace biimaps::schema::internal {\n"
  "extern const char kPlanXsd[];\n"
  "const char kPlanXsd[] = R\"xsd(${xsd})xsd\";\n"
  "}  // namespace biimaps::schema::internal\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
