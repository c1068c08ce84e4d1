# SPDX-License-Identifier: Apache-2.0
# biimaps_xerces: xerces-c for every target that uses it (the compiler
# library, and through it every executable, test and fuzz target).
#
# With BIIMAPS_STATIC_XERCES (the default where it works): Debian's own
# archive, libxerces-c.a from libxerces-c-dev, linked statically, with
# ICU and pthread, and biimaps_curl_on_demand (compiler/curl_on_demand.h)
# for the sixteen libcurl functions the archive's network accessor names.
# The shared libxerces-c-3.2.so links libcurl-gnutls, and with it ~30
# libraries that every process maps and relocates at start-up although
# biimaps never lets xerces fetch anything; the archive plus the lazy
# loader links none of them, and loads libcurl only if a fetch is ever
# made (docs/performance.md, "Start-up"; docs/design.md,
# "Dependencies").
#
# Without it (no archive, or the check below fails to link): the shared
# library, XercesC::XercesC, as before.
find_package(XercesC REQUIRED)
find_package(Threads REQUIRED)
find_library(BIIMAPS_XERCES_ARCHIVE NAMES libxerces-c.a
             DOC "xerces-c's static archive (libxerces-c-dev)")
find_package(ICU COMPONENTS uc data)

set(BIIMAPS_STATIC_XERCES_DEFAULT OFF)
if(BIIMAPS_XERCES_ARCHIVE AND ICU_FOUND)
  # A program that initializes xerces and validates nothing, linked the
  # way biimaps_xerces links: the archive, the lazy loader, ICU, with
  # the configured compiler and CMAKE_CXX_FLAGS.
  set(_check_dir ${PROJECT_BINARY_DIR}/CMakeFiles/static_xerces_check)
  file(WRITE ${_check_dir}/main.cc [=[
#include <xercesc/util/PlatformUtils.hpp>
int main() {
  xercesc::XMLPlatformUtils::Initialize();
  xercesc::XMLPlatformUtils::Terminate();
  return 0;
}
]=])
  try_compile(BIIMAPS_STATIC_XERCES_LINKS ${_check_dir}/build
    SOURCES ${_check_dir}/main.cc
            ${PROJECT_SOURCE_DIR}/compiler/curl_on_demand.cc
    CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${PROJECT_SOURCE_DIR};${XercesC_INCLUDE_DIRS}"
    LINK_LIBRARIES ${BIIMAPS_XERCES_ARCHIVE} ICU::uc ICU::data
                   Threads::Threads ${CMAKE_DL_LIBS}
    CXX_STANDARD 20
    OUTPUT_VARIABLE _check_output)
  if(BIIMAPS_STATIC_XERCES_LINKS)
    set(BIIMAPS_STATIC_XERCES_DEFAULT ON)
  else()
    message(STATUS "libxerces-c.a does not link here; using the shared "
                   "library:\n${_check_output}")
  endif()
endif()
option(BIIMAPS_STATIC_XERCES
       "Link Debian's libxerces-c.a, with libcurl loaded only on use (compiler/curl_on_demand.h)"
       ${BIIMAPS_STATIC_XERCES_DEFAULT})
if(BIIMAPS_STATIC_XERCES AND NOT BIIMAPS_STATIC_XERCES_DEFAULT)
  message(FATAL_ERROR "BIIMAPS_STATIC_XERCES is ON, but libxerces-c.a "
                      "(libxerces-c-dev) or ICU was not found, or does not link")
endif()
if(BIIMAPS_STATIC_XERCES)
  message(STATUS "xerces-c: static, ${BIIMAPS_XERCES_ARCHIVE}")
else()
  message(STATUS "xerces-c: shared (BIIMAPS_STATIC_XERCES is OFF)")
endif()

add_library(biimaps_xerces INTERFACE)
if(BIIMAPS_STATIC_XERCES)
  # After the archive on the link line, so that its undefined curl_*
  # symbols find the loader's definitions.
  add_library(biimaps_curl_on_demand STATIC
              ${PROJECT_SOURCE_DIR}/compiler/curl_on_demand.cc)
  target_include_directories(biimaps_curl_on_demand PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_compile_options(biimaps_curl_on_demand PRIVATE ${BIIMAPS_WARNINGS})
  target_link_libraries(biimaps_curl_on_demand PUBLIC ${CMAKE_DL_LIBS})
  set_target_properties(biimaps_curl_on_demand PROPERTIES
                        POSITION_INDEPENDENT_CODE ON)
  target_include_directories(biimaps_xerces SYSTEM INTERFACE
                             ${XercesC_INCLUDE_DIRS})
  target_link_libraries(biimaps_xerces INTERFACE
    ${BIIMAPS_XERCES_ARCHIVE} biimaps_curl_on_demand ICU::uc ICU::data
    Threads::Threads)
else()
  target_link_libraries(biimaps_xerces INTERFACE XercesC::XercesC)
endif()

# The installed static libraries carry biimaps_xerces in their link
# interface: installed and exported with them (cmake/biimapsConfig.cmake.in
# finds what it names).
install(TARGETS biimaps_xerces EXPORT biimapsTargets)
if(BIIMAPS_STATIC_XERCES)
  install(TARGETS biimaps_curl_on_demand EXPORT biimapsTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
