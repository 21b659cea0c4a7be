#include "lint/linalg.hpp"

#include <cmath>
#include <utility>

namespace sinew::lint {

double dot(const Vector& a, const Vector& b) {
  double s = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) s += a[i] * b[i];
  return s;
}

void project_out(Vector& v, const std::vector<Vector>& basis) {
  for (int pass = 0; pass < 2; ++pass)  // twice: classical Gram-Schmidt loses orthogonality
    for (const auto& b : basis) {
      double c = dot(v, b);
      for (size_t i = 0; i < v.size(); ++i) v[i] -= c * b[i];
    }
}

size_t extend_basis(std::vector<Vector>& basis, const std::vector<Vector>& vs, double tol) {
  size_t added = 0;
  for (Vector v : vs) {
    double before = std::sqrt(dot(v, v));
    if (before == 0) continue;
    project_out(v, basis);
    double after = std::sqrt(dot(v, v));
    if (after <= tol * before) continue;
    for (double& x : v) x /= after;
    basis.push_back(std::move(v));
    ++added;
  }
  return added;
}

std::vector<Vector> null_space(std::vector<Vector> rows, size_t cols, double tol) {
  // Reduced row echelon form; pivot columns are bound, the others span the null space.
  std::vector<size_t> pivot_col;
  size_t r = 0;
  for (size_t c = 0; c < cols && r < rows.size(); ++c) {
    size_t best = r;
    for (size_t i = r + 1; i < rows.size(); ++i)
      if (std::abs(rows[i][c]) > std::abs(rows[best][c])) best = i;
    if (std::abs(rows[best][c]) <= tol) continue;
    std::swap(rows[r], rows[best]);
    double p = rows[r][c];
    for (double& x : rows[r]) x /= p;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (i == r || rows[i][c] == 0) continue;
      double f = rows[i][c];
      for (size_t k = c; k < cols; ++k) rows[i][k] -= f * rows[r][k];
    }
    pivot_col.push_back(c);
    ++r;
  }
  std::vector<bool> bound(cols, false);
  for (size_t c : pivot_col) bound[c] = true;
  std::vector<Vector> raw;
  for (size_t c = 0; c < cols; ++c) {
    if (bound[c]) continue;
    Vector v(cols, 0.0);
    v[c] = 1;
    for (size_t i = 0; i < pivot_col.size(); ++i) v[pivot_col[i]] = -rows[i][c];
    raw.push_back(std::move(v));
  }
  std::vector<Vector> basis;
  extend_basis(basis, raw, 1e-12);
  return basis;
}

}  // namespace sinew::lint
