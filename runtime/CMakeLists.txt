# runtime: packed solver model, laws, relax and newton solvers, sensitivities.
# Depends on support, ir and geometry (the wrap geometry); Eigen stays inside (solve.hpp has none).
sinew_library(NAME runtime
  SOURCES laws.cpp packed.cpp state.cpp surface_check.cpp relax.cpp newton.cpp unloaded.cpp
          solve.cpp kept.cpp newton_setup.cpp setup_cache.cpp generate.cpp factor.cpp floor.cpp
          equilibrium.cpp strategy.cpp arms.cpp arms_joints.cpp excursion.cpp posture_sweep.cpp
          sensitivity.cpp sensitivity_outputs.cpp
  DEPS sinew::support sinew::ir sinew::geometry Eigen3::Eigen fmt::fmt)

# CHOLMOD (SuiteSparse 5, Debian's libsuitesparse-dev: no CMake package, so found by hand):
# newton's supernodal factorisation of large meshes (factor.cpp). Optional: without it every
# system uses Eigen's simplicial LDL^T.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY AND SUITESPARSECONFIG_LIBRARY)
  target_include_directories(sinew_runtime SYSTEM PUBLIC ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(sinew_runtime PUBLIC ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
  target_compile_definitions(sinew_runtime PUBLIC SINEW_HAVE_CHOLMOD=1)
  message(STATUS "CHOLMOD: ${CHOLMOD_LIBRARY} (supernodal factorisation of large systems)")
  # CHOLMOD's OpenMP regions run on the calling thread: factor.cpp sets that thread's
  # max-active-levels to 0 around each CHOLMOD call (omp_* of the libgomp CHOLMOD links).
  # -fopenmp then reaches every runtime source: EIGEN_DONT_PARALLELIZE keeps Eigen's sparse
  # products serial and the same as in the targets compiled without it.
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(sinew_runtime PRIVATE OpenMP::OpenMP_CXX)
    target_compile_definitions(sinew_runtime PRIVATE SINEW_HAVE_OPENMP=1 EIGEN_DONT_PARALLELIZE)
  else()
    message(WARNING "OpenMP not found: CHOLMOD's regions keep their threads (slower on meshes)")
  endif()
else()
  message(STATUS "CHOLMOD not found: newton factorises every system with Eigen's simplicial "
                 "LDL^T (apt-get install libsuitesparse-dev)")
endif()
