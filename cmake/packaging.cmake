# SPDX-License-Identifier: Apache-2.0
# The pkg-config file, the installed docs and the Debian package
# (`cpack -G DEB` in a build tree: biimaps_<version>_<arch>.deb).

# pkg-config: relocatable, next to the CMake package.
file(RELATIVE_PATH BIIMAPS_PC_TO_PREFIX
     "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" BIIMAPS_PC_TO_PREFIX "${BIIMAPS_PC_TO_PREFIX}")
configure_file(cmake/biimaps.pc.in ${PROJECT_BINARY_DIR}/biimaps.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/biimaps.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The docs the man pages and SARIF helpUri point at (BIIMAPS_DOCS_URL).
install(FILES README.md CHANGELOG.md LICENSE
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME copyright)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_PACKAGE_NAME biimaps)
set(CPACK_PACKAGE_VENDOR "the biimaps authors")
set(CPACK_PACKAGE_CONTACT "biimaps maintainers <biimaps@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
    "Parses, schema-validates and statically checks BIIMAPS mission plans,\n draws them with Graphviz, compiles them to compact binary plans and\n dry-runs them against simulated vehicles. Includes the static\n libraries, headers, CMake and pkg-config files for vehicle software.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
# Depends: computed by dpkg-shlibdeps from what the executables really
# link (xerces-c, tinyxml2, fmt, Graphviz, libstdc++ ...), so it cannot
# drift from the code. Linking the static libraries also needs the -dev
# packages of the same libraries, which the headers' users have anyway.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "libxerces-c-dev, libtinyxml2-dev, libfmt-dev, libgraphviz-dev, nlohmann-json3-dev, libgeographiclib-dev")
include(CPack)
