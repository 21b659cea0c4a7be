# runtime: packed solver model, laws, wrapping, relax and newton solvers.
# Depends on support and ir; Eigen stays inside (solve.hpp has none).
sinew_library(NAME runtime
  SOURCES laws.cpp packed.cpp wrap.cpp state.cpp relax.cpp newton.cpp unloaded.cpp solve.cpp
          generate.cpp
  DEPS sinew::support sinew::ir Eigen3::Eigen fmt::fmt)
