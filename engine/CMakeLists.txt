# engine: the one pipeline (session, compile + verify, warning flags, lint config, solve
# reports) that every front end uses, and the public API (include/sinew/sinew.hpp) over the one pipeline.
# sinew_api is the shared library libsinew.so (exported as sinew::sinew): only SINEW_API
# symbols are visible; everything below it is linked in statically (position-independent).
sinew_library(NAME engine
  SOURCES session.cpp pipeline.cpp warning_flags.cpp solve_report.cpp surface_report.cpp
          documents.cpp document_index.cpp name_uses.cpp describe.cpp
          lint_config.cpp format.cpp sensitivity_params.cpp
  DEPS sinew::frontend sinew::lint sinew::runtime sinew::ir sinew::support
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(sinew_engine PRIVATE SINEW_VERSION="${PROJECT_VERSION}")

add_library(sinew_api SHARED api_version.cpp api_diagnostics.cpp api_model.cpp api_result.cpp
                             api_solver.cpp api_builder.cpp)
add_library(sinew::sinew ALIAS sinew_api)
set_target_properties(sinew_api PROPERTIES OUTPUT_NAME sinew VERSION ${PROJECT_VERSION}
                                           SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(sinew_api PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(sinew_api PRIVATE SINEW_VERSION="${PROJECT_VERSION}")
target_link_libraries(sinew_api PRIVATE sinew::engine)
sinew_warnings(sinew_api)
