# geometry: the wrap geometry of a segment over a sphere or a cylinder (Eigen only), shared by
# the runtime (the solvers) and lint (the mechanism check) so that neither copies it.
sinew_library(NAME geometry
  SOURCES wrap.cpp tangents.cpp
  DEPS Eigen3::Eigen)
