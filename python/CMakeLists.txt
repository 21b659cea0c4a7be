# The Python module `sinew` (docs/python.md): python/sinew/ (pure Python) and its compiled
# core sinew._sinew (module.cpp), which links only the public API, sinew::sinew (libsinew.so),
# and sees only include/: an #include of anything under engine/ or runtime/ does not compile.
#
# Build tree: ${CMAKE_CURRENT_BINARY_DIR} is importable (PYTHONPATH=build/ci/python); the
# module finds libsinew.so through its build RPATH.
# Install: into ${CMAKE_INSTALL_PREFIX}/${SINEW_PYTHON_INSTALL_DIR}/sinew/, with an
# $ORIGIN-relative RPATH to ${CMAKE_INSTALL_LIBDIR}/libsinew.so, so the installed tree is
# relocatable: `PYTHONPATH=P/lib/python3/dist-packages python3 -c 'import sinew'`.
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "SINEW_PYTHON needs Python 3 with its headers and pybind11 "
                      "(apt-get install python3-dev pybind11-dev), or -DSINEW_PYTHON=OFF")
endif()

pybind11_add_module(sinew_python MODULE module.cpp)
set_target_properties(sinew_python PROPERTIES
  OUTPUT_NAME _sinew
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/sinew)
target_link_libraries(sinew_python PRIVATE sinew::sinew)
sinew_warnings(sinew_python)

# The pure-Python files beside the extension (copied again when they change).
set(sinew_python_files sinew/__init__.py)
foreach(f ${sinew_python_files})
  configure_file(${f} ${CMAKE_CURRENT_BINARY_DIR}/${f} COPYONLY)
endforeach()

# Debian's layout (/usr/lib/python3/dist-packages) relative to the prefix. Not
# ${CMAKE_INSTALL_LIBDIR}: under /usr that is lib/x86_64-linux-gnu, which no python searches.
set(SINEW_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where the package `sinew` is installed, relative to CMAKE_INSTALL_PREFIX")
foreach(dir SINEW_PYTHON_INSTALL_DIR CMAKE_INSTALL_LIBDIR)
  if(IS_ABSOLUTE "${${dir}}")
    set(sinew_abs_${dir} "${${dir}}")
  else()
    set(sinew_abs_${dir} "${CMAKE_INSTALL_PREFIX}/${${dir}}")
  endif()
endforeach()
file(RELATIVE_PATH sinew_python_to_lib ${sinew_abs_SINEW_PYTHON_INSTALL_DIR}/sinew
     ${sinew_abs_CMAKE_INSTALL_LIBDIR})
string(REGEX REPLACE "/$" "" sinew_python_to_lib "${sinew_python_to_lib}")
set_target_properties(sinew_python PROPERTIES INSTALL_RPATH "$ORIGIN/${sinew_python_to_lib}")
install(TARGETS sinew_python LIBRARY DESTINATION ${SINEW_PYTHON_INSTALL_DIR}/sinew
        COMPONENT python)
install(FILES ${sinew_python_files} DESTINATION ${SINEW_PYTHON_INSTALL_DIR}/sinew
        COMPONENT python)
