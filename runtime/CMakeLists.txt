# runtime: packed solver model, laws, wrapping, relax and newton solvers.
