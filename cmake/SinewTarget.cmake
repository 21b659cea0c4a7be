# Warnings for sinew's own targets; dependencies are SYSTEM includes so theirs stay quiet.
function(sinew_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
  # GCC 12 at -O2 reports the payload of an engaged std::optional<std::array> as
  # maybe-uninitialized (a false positive of its flow analysis); ASan/UBSan runs stay the check.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
  if(SINEW_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Include paths state the architecture's arrows: a library sees only its own folder (through
# build/layers/<key>/<prefix>, a link to it) and the folders of the libraries it links, so an
# include of a layer it does not link does not compile. sinew_layer(target SCOPE prefix) makes
# the current source folder includable as "<prefix>/x.hpp" by `target`.
function(sinew_layer target scope prefix)
  string(REPLACE "/" "_" key ${prefix})
  set(dir ${PROJECT_BINARY_DIR}/layers/${key})
  if(NOT EXISTS ${dir}/${prefix})
    get_filename_component(parent ${dir}/${prefix} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${dir}/${prefix} SYMBOLIC)
  endif()
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${dir}>)
endfunction()

# sinew_library(NAME support SOURCES a.cpp b.cpp DEPS fmt::fmt PRIVATE_DEPS ... [LAYER prefix])
# LAYER: the include prefix of the folder (default: the folder's name).
function(sinew_library)
  cmake_parse_arguments(ARG "" "NAME;LAYER" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(sinew_${ARG_NAME} STATIC ${ARG_SOURCES})
  add_library(sinew::${ARG_NAME} ALIAS sinew_${ARG_NAME})
  if(NOT ARG_LAYER)
    get_filename_component(ARG_LAYER ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  endif()
  sinew_layer(sinew_${ARG_NAME} PUBLIC ${ARG_LAYER})
  target_link_libraries(sinew_${ARG_NAME} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  sinew_warnings(sinew_${ARG_NAME})
endfunction()

# sinew_test(NAME support_tests SOURCES ... DEPS ...): one Catch2 binary, one CTest per TEST_CASE.
function(sinew_test)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS} sinew_catch_main)
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR})  # test/common/
  sinew_warnings(${ARG_NAME})
  target_compile_definitions(${ARG_NAME} PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
