# ARCHITECTURE.md's dependency arrows, checked on the #include lines (the link lines check the rest).
add_test(NAME layering_includes
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
