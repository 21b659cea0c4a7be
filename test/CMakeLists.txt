# One Catch2 main shared by every test binary.
add_library(sinew_catch_main STATIC catch_main.cpp)
target_link_libraries(sinew_catch_main PUBLIC Catch2::Catch2)

# Each folder under test/ is owned by one layer and adds its own binaries.
foreach(dir layering support grammar frontend ir lint runtime api python cli lsp studio golden examples compare extensor batch fuzz hostile mutation install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
