# runtime: packed solver model, laws, relax and newton solvers, sensitivities.
# Depends on support, ir and geometry (the wrap geometry); Eigen stays inside (solve.hpp has none).
sinew_library(NAME runtime
  SOURCES laws.cpp packed.cpp state.cpp surface_check.cpp relax.cpp newton.cpp unloaded.cpp
          solve.cpp kept.cpp newton_setup.cpp setup_cache.cpp generate.cpp factor.cpp floor.cpp
          equilibrium.cpp strategy.cpp arms.cpp arms_joints.cpp excursion.cpp posture_sweep.cpp
          sensitivity.cpp sensitivity_outputs.cpp stability.cpp
  DEPS sinew::support sinew::ir sinew::geometry Eigen3::Eigen fmt::fmt)

# CHOLMOD (SuiteSparse 5, Debian's libsuitesparse-dev: no CMake package, so found by hand):
# newton's supernodal factorisation of large meshes (factor.cpp). Optional: without it every
# system uses Eigen's simplicial LDL^T.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY AND SUITESPARSECONFIG_LIBRARY)
  # Compiled against cholmod.h, loaded at the first system that needs it (factor.cpp: dlopen
  # of libcholmod.so.<major>), so that CHOLMOD's 13 libraries cost start-up nothing; not
  # linked. Its OpenMP regions run on the calling thread: factor.cpp sets that thread's
  # max-active-levels to 0 around each CHOLMOD call (omp_* of the libgomp CHOLMOD links,
  # looked up through its handle), so the runtime itself needs no OpenMP.
  target_include_directories(sinew_runtime SYSTEM PUBLIC ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(sinew_runtime PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(sinew_runtime PUBLIC SINEW_HAVE_CHOLMOD=1)
  # For the programs that set SuiteSparse_config's allocators (test/runtime/alloc_test.cpp,
  # bench/heap_meter.cpp): the one instance the loaded CHOLMOD will use too.
  set(SINEW_SUITESPARSECONFIG_LIBRARY ${SUITESPARSECONFIG_LIBRARY} CACHE INTERNAL "")
  message(STATUS "CHOLMOD: ${CHOLMOD_LIBRARY}, loaded when first needed (supernodal "
                 "factorisation of large systems)")
else()
  message(STATUS "CHOLMOD not found: newton factorises every system with Eigen's simplicial "
                 "LDL^T (apt-get install libsuitesparse-dev)")
endif()
