# Install rules (ATMOSPHERE_INSTALL): the public headers, the libraries, a CMake
# package (find_package(atmosphere CONFIG [COMPONENTS headless])) and pkg-config
# files (atmosphere, atmosphere-headless). Everything is relocatable: the package
# and the .pc files find the prefix from their own location, so
# `cmake --install build --prefix DIR` works for any DIR.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ATMOSPHERE_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/atmosphere)
get_target_property(ATMOSPHERE_LIBRARY_TYPE atmosphere TYPE)

# Components of `cmake --install --component`: the shared libraries alone
# (atmosphere_runtime) and what building against them needs (atmosphere_development).
install(TARGETS atmosphere EXPORT atmosphere-targets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT atmosphere_runtime
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT atmosphere_runtime
                NAMELINK_COMPONENT atmosphere_development
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT atmosphere_development)
install(FILES ${ATMOSPHERE_PUBLIC_HEADERS} ${ATMOSPHERE_GENERATED_INCLUDE_DIR}/atmosphere/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/atmosphere COMPONENT atmosphere_development)
install(EXPORT atmosphere-targets NAMESPACE atmosphere:: FILE atmosphere-targets.cmake
        DESTINATION ${ATMOSPHERE_CMAKE_INSTALL_DIR} COMPONENT atmosphere_development)

# The headless target is its own export set, loaded by the package only when the
# headless component is asked for, so that find_package(atmosphere) alone never
# searches OSMesa or OpenEXR.
if(TARGET atmosphere_headless)
  install(TARGETS atmosphere_headless EXPORT atmosphere-headless-targets
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT atmosphere_runtime
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT atmosphere_runtime
                  NAMELINK_COMPONENT atmosphere_development
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT atmosphere_development)
  install(FILES ${ATMOSPHERE_HEADLESS_HEADERS}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/atmosphere COMPONENT atmosphere_development)
  install(EXPORT atmosphere-headless-targets NAMESPACE atmosphere::
          FILE atmosphere-headless-targets.cmake DESTINATION ${ATMOSPHERE_CMAKE_INSTALL_DIR}
          COMPONENT atmosphere_development)
endif()

configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/atmosphereConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/atmosphereConfig.cmake
  INSTALL_DESTINATION ${ATMOSPHERE_CMAKE_INSTALL_DIR})
# 0.x: every minor version may break the API and ABI, so a request for 0.1 accepts
# 0.1.y only; from 1.0 on, any later version of the same major.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(ATMOSPHERE_VERSION_COMPATIBILITY SameMinorVersion)
else()
  set(ATMOSPHERE_VERSION_COMPATIBILITY SameMajorVersion)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/atmosphereConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY ${ATMOSPHERE_VERSION_COMPATIBILITY})
install(FILES ${PROJECT_BINARY_DIR}/package/atmosphereConfig.cmake
              ${PROJECT_BINARY_DIR}/package/atmosphereConfigVersion.cmake
        DESTINATION ${ATMOSPHERE_CMAKE_INSTALL_DIR} COMPONENT atmosphere_development)

# pkg-config. The prefix is found from the .pc file's own directory (pkg-config's
# ${pcfiledir}), so the files stay right wherever the prefix is. A static library
# needs its dependencies on every link line, so they are in Requires/Libs; a
# shared one carries them itself (Requires.private/Libs.private, for --static).
set(ATMOSPHERE_PKGCONFIG_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(ATMOSPHERE_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH _atmosphere_up /${ATMOSPHERE_PKGCONFIG_INSTALL_DIR} /)
  string(REGEX REPLACE "/$" "" _atmosphere_up "${_atmosphere_up}")
  set(ATMOSPHERE_PC_PREFIX "\${pcfiledir}/${_atmosphere_up}")
endif()
foreach(dir LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
    set(ATMOSPHERE_PC_${dir} "${CMAKE_INSTALL_${dir}}")
  else()
    set(ATMOSPHERE_PC_${dir} "\${prefix}/${CMAKE_INSTALL_${dir}}")
  endif()
endforeach()
if(ATMOSPHERE_LIBRARY_TYPE STREQUAL "STATIC_LIBRARY")
  set(ATMOSPHERE_PC_LIBS "-pthread")
  set(ATMOSPHERE_PC_LIBS_PRIVATE_LINE "")
  set(ATMOSPHERE_HEADLESS_PC_REQUIRES ", osmesa, OpenEXR >= 3.1")
  set(ATMOSPHERE_HEADLESS_PC_REQUIRES_PRIVATE_LINE "")
else()
  set(ATMOSPHERE_PC_LIBS "")
  set(ATMOSPHERE_PC_LIBS_PRIVATE_LINE "Libs.private: -pthread\n")
  set(ATMOSPHERE_HEADLESS_PC_REQUIRES "")
  set(ATMOSPHERE_HEADLESS_PC_REQUIRES_PRIVATE_LINE "Requires.private: osmesa, OpenEXR >= 3.1\n")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/atmosphere.pc.in
               ${PROJECT_BINARY_DIR}/package/atmosphere.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/atmosphere.pc
        DESTINATION ${ATMOSPHERE_PKGCONFIG_INSTALL_DIR} COMPONENT atmosphere_development)
if(TARGET atmosphere_headless)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/atmosphere-headless.pc.in
                 ${PROJECT_BINARY_DIR}/package/atmosphere-headless.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/package/atmosphere-headless.pc
          DESTINATION ${ATMOSPHERE_PKGCONFIG_INSTALL_DIR} COMPONENT atmosphere_development)
endif()
