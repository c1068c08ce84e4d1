# The XSDs are compiled into the library (loaded from memory, never from a
# schemaLocation hint). embed_xsd.cmake regenerates a source when its XSD
# changes.
set(BIIMAPS_XSD_CC ${PROJECT_BINARY_DIR}/generated/schema/plan_schema_data.cc)
add_custom_command(
  OUTPUT ${BIIMAPS_XSD_CC}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/biimaps.xsd
          -DOUTPUT=${BIIMAPS_XSD_CC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_xsd.cmake
  DEPENDS biimaps.xsd embed_xsd.cmake
  COMMENT "Embedding schema/biimaps.xsd")
set(BIIMAPS_SCRIPT_XSD_CC
    ${PROJECT_BINARY_DIR}/generated/schema/stoplight_schema_data.cc)
add_custom_command(
  OUTPUT ${BIIMAPS_SCRIPT_XSD_CC}
  COMMAND ${CMAKE_COMMAND}
          -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/stoplight-script.xsd
          -DOUTPUT=${BIIMAPS_SCRIPT_XSD_CC} -DSYMBOL=kStoplightScriptXsd
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_xsd.cmake
  DEPENDS stoplight-script.xsd embed_xsd.cmake
  COMMENT "Embedding schema/stoplight-script.xsd")
# The plan schema's grammar, loaded as the front end loads it and
# serialised at build time by serialize_grammar, which links xerces-c as
# biimaps does: start-up reads it instead of parsing the XSD
# (compiler/xerces_reader.h, SerializeGrammar). Regenerated when the XSD
# or the tool changes; the tool leaves the source untouched when its bytes
# are the same. A cross build cannot run the tool: it embeds no grammar,
# and start-up parses the XSD. The stoplight script's schema is read only
# by `biimaps sim` with a script, whose simulation dwarfs its load: not
# serialised.
set(BIIMAPS_GRAMMAR_CC ${PROJECT_BINARY_DIR}/generated/schema/plan_grammar_data.cc)
if(CMAKE_CROSSCOMPILING)
  file(WRITE ${BIIMAPS_GRAMMAR_CC}
    "// No serialised grammar in a cross build (schema/CMakeLists.txt).\n"
    "#include <cstddef>\n"
    "namespace biimaps::schema::internal {\n"
    "extern const unsigned char kPlanGrammar[];\n"
    "extern const std::size_t kPlanGrammarSize;\n"
    "const unsigned char kPlanGrammar[] = {0};\n"
    "const std::size_t kPlanGrammarSize = 0;\n"
    "}  // namespace biimaps::schema::internal\n")
else()
  add_executable(serialize_grammar serialize_grammar.cc)
  target_link_libraries(serialize_grammar PRIVATE biimaps_compiler
                        biimaps_xerces)
  target_compile_options(serialize_grammar PRIVATE ${BIIMAPS_WARNINGS})
  add_custom_command(
    OUTPUT ${BIIMAPS_GRAMMAR_CC}
    COMMAND serialize_grammar ${CMAKE_CURRENT_SOURCE_DIR}/biimaps.xsd
            kPlanGrammar ${BIIMAPS_GRAMMAR_CC}
    DEPENDS serialize_grammar biimaps.xsd
    COMMENT "Serialising the grammar of schema/biimaps.xsd")
endif()
biimaps_library(biimaps_schema plan_schema.cc stoplight_schema.cc
  ${BIIMAPS_XSD_CC} ${BIIMAPS_SCRIPT_XSD_CC} ${BIIMAPS_GRAMMAR_CC})
target_link_libraries(biimaps_schema PUBLIC biimaps_compiler)
