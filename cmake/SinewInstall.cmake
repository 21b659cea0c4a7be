# `cmake --install BUILD --prefix P`: the package (docs/install.md).
#   P/include/sinew/        the public API (include/sinew/ holds installed headers only)
#   P/lib/libsinew.so*      sinew::sinew; every internal library is linked into it statically
#   P/bin/sinew             the driver
#   P/bin/sinew-studio      the studio's server, which `sinew studio` runs from beside it
#   P/share/sinew/          stdlib/, diagnostics/ (sinew explain), guides/ (sinew help): found
#                           at run time relative to libsinew.so or bin/sinew (support/resources)
#   P/lib/cmake/sinew/      sinewConfig.cmake, sinewConfigVersion.cmake, sinewTargets.cmake
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SINEW_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/sinew)
set(SINEW_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/sinew)
# The installed binary and library find the library folder relative to themselves, so the
# prefix can be moved after installing.
file(RELATIVE_PATH _sinew_bin_to_lib /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/sinew DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")

if(TARGET sinew_api)
  # Exported as sinew::sinew. Its static internal libraries are PRIVATE to a shared library,
  # so the export set names none of them (nor fmt, CHOLMOD, ...: the loader finds those).
  set_target_properties(sinew_api PROPERTIES EXPORT_NAME sinew INSTALL_RPATH "$ORIGIN")
  install(TARGETS sinew_api EXPORT sinewTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT sinewTargets NAMESPACE sinew:: DESTINATION ${SINEW_INSTALL_CMAKEDIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sinewConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/sinewConfig.cmake
                                INSTALL_DESTINATION ${SINEW_INSTALL_CMAKEDIR})
  # 0.x: a minor version may change the API, so only the same major.minor is compatible.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/sinewConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/sinewConfig.cmake ${PROJECT_BINARY_DIR}/sinewConfigVersion.cmake
          DESTINATION ${SINEW_INSTALL_CMAKEDIR})
endif()

if(TARGET sinew)
  set_target_properties(sinew PROPERTIES INSTALL_RPATH "$ORIGIN/${_sinew_bin_to_lib}")
  install(TARGETS sinew RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
if(TARGET sinew-studio)
  set_target_properties(sinew-studio PROPERTIES INSTALL_RPATH "$ORIGIN/${_sinew_bin_to_lib}")
  install(TARGETS sinew-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/stdlib/ DESTINATION ${SINEW_INSTALL_DATADIR}/stdlib
        FILES_MATCHING PATTERN "*.sinew")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/diagnostics/
        DESTINATION ${SINEW_INSTALL_DATADIR}/diagnostics FILES_MATCHING PATTERN "*.md")
# The topics of `sinew help TOPIC` (kTopics in apps/sinew/explain.cpp; test/install checks each one).
install(FILES ${PROJECT_SOURCE_DIR}/docs/language.md ${PROJECT_SOURCE_DIR}/docs/tutorial.md
              ${PROJECT_SOURCE_DIR}/docs/lint.md ${PROJECT_SOURCE_DIR}/docs/ci.md
              ${PROJECT_SOURCE_DIR}/docs/extensor.md
        DESTINATION ${SINEW_INSTALL_DATADIR}/guides)
# `sinew completion`'s man page and shell completions (generated in the build tree).
if(TARGET sinew_shell_files)
  set(_share ${PROJECT_BINARY_DIR}/share)
  install(FILES ${_share}/man/man1/sinew.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES ${_share}/bash-completion/completions/sinew
          DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
  install(FILES ${_share}/zsh/site-functions/_sinew DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
  install(FILES ${_share}/fish/vendor_completions.d/sinew.fish
          DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d)
endif()
