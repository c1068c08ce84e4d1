# The XSD is compiled into the library (loaded from memory, never from a
# schemaLocation hint). embed_xsd.cmake regenerates the source when the
# XSD changes.
set(BIIMAPS_XSD_CC ${PROJECT_BINARY_DIR}/generated/schema/plan_schema_data.cc)
add_custom_command(
  OUTPUT ${BIIMAPS_XSD_CC}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/biimaps.xsd
          -DOUTPUT=${BIIMAPS_XSD_CC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_xsd.cmake
  DEPENDS biimaps.xsd embed_xsd.cmake
  COMMENT "Embedding schema/biimaps.xsd")
biimaps_library(biimaps_schema plan_schema.cc ${BIIMAPS_XSD_CC})
target_link_libraries(biimaps_schema PUBLIC biimaps_compiler)
