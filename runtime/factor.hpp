// The sparse symmetric factorisation behind newton's steps (internal to runtime/). Two
// backends behind one interface: Eigen's simplicial LDL^T (AMD ordering) for small or
// chain-like systems, and CHOLMOD's supernodal LL^T (its best of AMD and METIS nested
// dissection) for large ones with much fill (2D/3D meshes), when sinew is built with
// SuiteSparse. The matrix is given already permuted (by `ordering()`), upper triangle,
// compressed; every factorisation after analyze() runs in place without a heap allocation.
#pragma once
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "runtime/solve.hpp"

namespace sinew::runtime {

class SparseFactor {
 public:
  using Sparse = Eigen::SparseMatrix<double>;
  enum class Backend { simplicial, supernodal };

  /// Systems with fewer coordinates stay on the simplicial backend (measured crossover).
  static constexpr int kSupernodalMinDof = 3000;
  /// ... and so do those with fewer flops per entry of L (chains, trees): CHOLMOD's own switch.
  static constexpr double kSupernodalMinFlopsPerEntry = 40;

  SparseFactor();
  ~SparseFactor();
  SparseFactor(const SparseFactor&) = delete;
  SparseFactor& operator=(const SparseFactor&) = delete;

  /// A fill-reducing ordering of `full` (both triangles): perm[dof] = its row. Chooses the
  /// backend too (automatic: by size and flops per entry of L, see the constants above).
  std::vector<int> ordering(const Sparse& full, Factorization mode = Factorization::automatic);
  /// Symbolic analysis of the permuted upper matrix (allocates; once).
  void analyze(const Sparse& upper);
  /// Numeric factorisation in place; false when a pivot is not positive (supernodal) or zero.
  bool factorize(const Sparse& upper);
  /// Pivots d_j of H = L D L^T (unit L); the supernodal LL^T gives d_j = L_jj^2.
  double min_pivot(Eigen::Index* at = nullptr) const;
  double max_abs_pivot() const;
  /// rhs := H^-1 rhs (permuted space).
  void solve_in_place(Eigen::VectorXd& rhs);
  /// z := L^-T z, with L the unit factor (simplicial) or the Cholesky factor (supernodal):
  /// the same direction for a null vector (L^T z = e_k).
  void solve_lt_in_place(Eigen::VectorXd& z);
  /// The supernodal factor failed where the simplicial one would report a tiny pivot (a
  /// singular matrix): switch to the simplicial backend (allocates; outside the loop).
  void fall_back_to_simplicial(const Sparse& upper);
  /// Becomes what `from` was after ordering() and analyze() (its backend, ordering state and
  /// symbolic factor), dropping any numeric factor of its own: a factor analysed once for a
  /// shape serves every solver of it (newton_setup.hpp). `from` must not have been factorised.
  /// Allocates; `from` is only read (safe from many threads at once).
  void copy_analysis(const SparseFactor& from);

  Backend backend() const { return backend_; }

 private:
  /// Eigen's factorize() copies the matrix into a fresh temporary (a heap allocation per
  /// call); the matrix is already ordered and upper, so factorize it in place.
  class Ldlt : public Eigen::SimplicialLDLT<Sparse, Eigen::Upper, Eigen::NaturalOrdering<int>> {
   public:
    void factorize_in_place(const Sparse& a) { this->template factorize_preordered<true>(a); }
    /// D by reference: Eigen's vectorD() returns a copy (an aligned malloc per call, which
    /// counting operator new does not see).
    const Eigen::VectorXd& diagonal() const { return this->m_diag; }
    /// Sizes D with the pattern: the first factorisation would allocate it (inside an
    /// iteration) otherwise.
    void analyze_in_place(const Sparse& a) {
      this->analyzePattern(a);
      this->m_diag.resize(a.rows());
    }
    /// The analysis of `from` (Eigen's solvers are not copyable: every member by hand; the
    /// private "initialized" flag is set the one way Eigen allows, by analysing a 0 x 0
    /// matrix, whose state the copies below then replace).
    void copy_analysis(const Ldlt& from) {
      if (from.m_analysisIsOk) this->analyzePattern_preordered(Sparse(0, 0), true);
      this->m_info = from.m_info;
      this->m_factorizationIsOk = from.m_factorizationIsOk;
      this->m_analysisIsOk = from.m_analysisIsOk;
      this->m_matrix = from.m_matrix;
      this->m_diag = from.m_diag;
      this->m_parent = from.m_parent;
      this->m_nonZerosPerCol = from.m_nonZerosPerCol;
      this->m_P = from.m_P;
      this->m_Pinv = from.m_Pinv;
      this->m_shiftOffset = from.m_shiftOffset;
      this->m_shiftScale = from.m_shiftScale;
    }
  };
  struct Cholmod;
  std::vector<int> eigen_amd(const Sparse& full);  ///< sets the simplicial backend

  Backend backend_ = Backend::simplicial;
  Ldlt ldlt_;
  std::unique_ptr<Cholmod> cholmod_;
  Eigen::VectorXd pivots_;  ///< supernodal: L_jj^2
};

}  // namespace sinew::runtime
