# `cmake --install`: the arap executable (its shaders are compiled in) and its manual page, libarap with its public headers, and the CMake
# package that gives arap::arap to find_package(arap CONFIG); and `cpack -G DEB`, the same files as a Debian package.
include(CMakePackageConfigHelpers)

install(TARGETS arap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${ARAP_MAN_PAGE}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(TARGETS arap_core EXPORT arapTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The core's headers only: include/arap/pick/ belongs to the viewer's picker.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/arap DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h" PATTERN "pick" EXCLUDE)

set(ARAP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/arap)
install(EXPORT arapTargets NAMESPACE arap:: DESTINATION ${ARAP_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/arapConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/arapConfig.cmake INSTALL_DESTINATION ${ARAP_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/arapConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/arapConfig.cmake ${PROJECT_BINARY_DIR}/arapConfigVersion.cmake
        DESTINATION ${ARAP_CMAKE_DIR})

# The Debian package: its Depends come from the shared libraries the installed files link (dpkg-shlibdeps).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME arap)
set(CPACK_PACKAGE_VENDOR "The arap developers")
set(CPACK_PACKAGE_CONTACT "The arap developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "As-Rigid-As-Possible surface deformation: a viewer, a batch tool and a library")
set(CPACK_PACKAGE_DESCRIPTION "Deforms triangle meshes with As-Rigid-As-Possible (Sorkine & Alexa 2007): `arap view`
 pins and drags vertices interactively, `arap deform` runs a scene in batch, and libarap (with find_package(arap))
 embeds the solver in other programs.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)  # libarap's shlibs file, and the ldconfig trigger with it.
# The headers include Eigen's: a program built against them needs it.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.3)")
include(CPack)
