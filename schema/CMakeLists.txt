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
biimaps_library(biimaps_schema plan_schema.cc stoplight_schema.cc
  ${BIIMAPS_XSD_CC} ${BIIMAPS_SCRIPT_XSD_CC})
target_link_libraries(biimaps_schema PUBLIC biimaps_compiler)
