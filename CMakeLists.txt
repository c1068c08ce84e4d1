# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(biimaps VERSION 0.1.0
        DESCRIPTION "Toolchain for BIIMAPS multi-AUV mission plans"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BIIMAPS_BUILD_TESTS "Build the test suite" ON)
option(BIIMAPS_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(BIIMAPS_BUILD_BENCHMARKS "Build the Google Benchmark suite (bench/)" OFF)
option(BIIMAPS_WERROR
       "Warnings in biimaps' own code are errors (CI builds with it ON)" OFF)
option(BIIMAPS_UNOPTIMIZED_TESTS
       "Compile the test executables' own sources with -O0; the libraries they test keep the build type's flags (CI builds with it ON)"
       OFF)
set(BIIMAPS_SANITIZE "" CACHE STRING
    "Sanitizers to build with, e.g. address,undefined")

if(BIIMAPS_SANITIZE)
  add_compile_options(-fsanitize=${BIIMAPS_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${BIIMAPS_SANITIZE})
endif()

if(BIIMAPS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BIIMAPS_FUZZ needs clang (libFuzzer)")
  endif()
  # Coverage instrumentation for our code; the targets link the fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)

# The version, written once (project() above): <biimaps/version.h> for the
# code and for library users, --version, SARIF, the man pages and the .deb.
configure_file(cmake/version.h.in
               ${PROJECT_BINARY_DIR}/generated/biimaps/version.h @ONLY)

find_package(tinyxml2 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc libcgraph)
# Ed25519 plan signatures and frame MACs (compiler/plan_signature.h).
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
# Lat/lon <-> local metres (compiler/geodesy.h). Debian 12's
# libgeographiclib-dev ships no CMake package config, only a
# FindGeographicLib.cmake outside CMake's module path
# (/usr/share/cmake/geographiclib) and a pkg-config file: pkg-config, like
# libsodium.
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
# XXH64 (compiler/byte_hash.cc): libxxhash-dev's header, compiled in
# (XXH_INLINE_ALL), so nothing is linked.
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED)

# Warnings for our own code only (a switch over an enum that misses a
# value is an error: per-kind code of compiler/operations.def does not
# build until every kind is handled): the libraries (biimaps_library), the
# executables, tools/ and bench/ add them; no dependency's target does.
# Third-party headers come from system include directories, where
# compilers do not warn, so -Werror cannot fail on code that is not ours.
set(BIIMAPS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Werror=switch)
if(BIIMAPS_WERROR)
  list(APPEND BIIMAPS_WARNINGS -Werror)
endif()

# xerces-c, static where Debian's archive links (biimaps_xerces).
include(cmake/xerces.cmake)

# biimaps_library(NAME SOURCES...): a static component library whose
# headers are included from the repository root ("compiler/plan.h").
function(biimaps_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/biimaps>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${name} PRIVATE ${BIIMAPS_WARNINGS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# The pipeline, bottom up.
add_subdirectory(compiler)
add_subdirectory(schema)
add_subdirectory(lint)
add_subdirectory(render)
add_subdirectory(executor)
add_subdirectory(gis)
add_subdirectory(report)
add_subdirectory(map)
add_subdirectory(lsp)
add_subdirectory(cli)
add_subdirectory(tools)
if(BIIMAPS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(BIIMAPS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# ------------------------------------------------------------ install
include(CMakePackageConfigHelpers)
set(BIIMAPS_LIBRARIES)
foreach(lib biimaps_compiler biimaps_schema biimaps_lint biimaps_render
            biimaps_executor biimaps_sim biimaps_report)
  if(TARGET ${lib})
    list(APPEND BIIMAPS_LIBRARIES ${lib})
  endif()
endforeach()
install(TARGETS ${BIIMAPS_LIBRARIES} EXPORT biimapsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
include(cmake/public_headers.cmake)
foreach(header ${BIIMAPS_PUBLIC_HEADERS})
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/biimaps/${dir})
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/biimaps/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/biimaps)
install(FILES schema/biimaps.xsd
        DESTINATION ${CMAKE_INSTALL_DATADIR}/biimaps)
install(EXPORT biimapsTargets NAMESPACE biimaps::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/biimaps)
configure_package_config_file(cmake/biimapsConfig.cmake.in
  ${PROJECT_BINARY_DIR}/biimapsConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/biimaps)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/biimapsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/biimapsConfig.cmake
              ${PROJECT_BINARY_DIR}/biimapsConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/biimaps)
include(cmake/packaging.cmake)
