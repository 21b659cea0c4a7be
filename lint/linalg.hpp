// Small dense linear algebra for the mechanism check (ir/ may not use Eigen): orthonormal
// bases and null spaces by Gram-Schmidt and Gaussian elimination with partial pivoting.
// Sizes are a few hundred at most; the caller splits the network into parts first.
#pragma once
#include <cstddef>
#include <vector>

namespace sinew::lint {

using Vector = std::vector<double>;

double dot(const Vector& a, const Vector& b);
/// Removes from `v` its components along the orthonormal `basis`.
void project_out(Vector& v, const std::vector<Vector>& basis);
/// Appends to the orthonormal `basis` each of `vs` not already in its span (relative
/// tolerance `tol`); returns how many were added.
size_t extend_basis(std::vector<Vector>& basis, const std::vector<Vector>& vs, double tol);
/// An orthonormal basis of {x : A x = 0} for the dense row-major `rows` (each of size `cols`).
std::vector<Vector> null_space(std::vector<Vector> rows, size_t cols, double tol);

}  // namespace sinew::lint
