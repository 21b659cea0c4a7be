// Both backends of SparseFactor (factor.hpp). CHOLMOD works on views of Eigen's compressed
// arrays (no copies); its solve reuses its dense workspace (cholmod_solve2), and its numeric
// factorisation reuses the factor allocated by the analysis.
#include "runtime/factor.hpp"

#include <Eigen/OrderingMethods>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#ifdef SINEW_HAVE_CHOLMOD
#include <cholmod.h>
#include <dlfcn.h>

#include <optional>
#include <type_traits>
#endif

namespace sinew::runtime {

using Eigen::Index;

std::vector<int> SparseFactor::eigen_amd(const Sparse& full) {
  backend_ = Backend::simplicial;
  std::vector<int> perm(static_cast<size_t>(full.rows()), 0);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
  Eigen::AMDOrdering<int> amd;
  amd(full, pinv);
  for (Index i = 0; i < full.rows(); ++i)
    perm[static_cast<size_t>(pinv.indices()[i])] = static_cast<int>(i);
  return perm;
}

#ifdef SINEW_HAVE_CHOLMOD

namespace {

// CHOLMOD is loaded when a system first needs it (dlopen), not when a program starts: it
// brings 13 libraries (libgomp, LAPACK, OpenBLAS with its ~13 000 symbol relocations, METIS,
// ...) that cost every `sinew` command and every `import sinew` milliseconds of start-up,
// while only large meshes use it. The functions come from the library of the version whose
// header was compiled against (libcholmod.so.<CHOLMOD_MAIN_VERSION>); when it cannot be
// loaded every system uses Eigen's simplicial LDL^T, as in a build without CHOLMOD.
#define SINEW_STRINGIFY_(x) #x
#define SINEW_STRINGIFY(x) SINEW_STRINGIFY_(x)
constexpr const char* kCholmodLibrary = "libcholmod.so." SINEW_STRINGIFY(CHOLMOD_MAIN_VERSION);

struct CholmodApi {
  decltype(&cholmod_start) start = nullptr;
  decltype(&cholmod_finish) finish = nullptr;
  decltype(&cholmod_analyze) analyze = nullptr;
  decltype(&cholmod_factorize) factorize = nullptr;
  decltype(&cholmod_solve2) solve2 = nullptr;
  decltype(&cholmod_free_factor) free_factor = nullptr;
  decltype(&cholmod_free_dense) free_dense = nullptr;
  decltype(&cholmod_copy_factor) copy_factor = nullptr;
  // omp_{get,set}_max_active_levels of the libgomp CHOLMOD links (null: CHOLMOD without OpenMP)
  int (*get_levels)() = nullptr;
  void (*set_levels)(int) = nullptr;
};

std::optional<CholmodApi> load_cholmod() {
  void* library = dlopen(kCholmodLibrary, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) return std::nullopt;
  CholmodApi api;
  bool found = true;
  const auto take = [&](auto& function, const char* name) {
    function = reinterpret_cast<std::remove_reference_t<decltype(function)>>(dlsym(library, name));
    found = found && function != nullptr;
  };
  take(api.start, "cholmod_start");
  take(api.finish, "cholmod_finish");
  take(api.analyze, "cholmod_analyze");
  take(api.factorize, "cholmod_factorize");
  take(api.solve2, "cholmod_solve2");
  take(api.free_factor, "cholmod_free_factor");
  take(api.free_dense, "cholmod_free_dense");
  take(api.copy_factor, "cholmod_copy_factor");
  if (!found) {
    dlclose(library);
    return std::nullopt;
  }
  take(api.get_levels, "omp_get_max_active_levels");
  take(api.set_levels, "omp_set_max_active_levels");
  if (api.get_levels == nullptr || api.set_levels == nullptr) api.get_levels = nullptr;
  return api;  // never closed: factors may live until the process ends
}

/// CHOLMOD's functions, loaded on first use (thread-safe); nullptr when it cannot be loaded.
const CholmodApi* cholmod_api() {
  static const std::optional<CholmodApi> api = load_cholmod();
  return api ? &*api : nullptr;
}

/// For code that runs only once a Cholmod exists (it was loaded).
const CholmodApi& cholmod() { return *cholmod_api(); }

// Debian's CHOLMOD (built with OpenMP) opens an OpenMP region, for 4 threads, around several
// loops in every supernode: on the 2-core machine that was ~40 % of a 1e4-node mesh's CPU time
// in team start-up, spinning and futex calls, and more than the factorisation itself on smaller
// meshes. sinew runs its parallelism in batch's thread pool (one solve per thread), so each
// CHOLMOD call runs inside this guard: the calling thread's max-active-levels ICV is 0 for the
// call, so every region CHOLMOD opens is inactive (a team of one, on this thread), and the old
// value comes back after. In libgomp (GCC >= 11) that ICV belongs to the calling task: other
// threads, and the host program's own OpenMP regions, keep their parallelism.
class SerialOpenMP {
 public:
  SerialOpenMP() {
    if (cholmod().get_levels == nullptr) return;
    levels_ = cholmod().get_levels();
    cholmod().set_levels(0);
  }
  ~SerialOpenMP() {
    if (cholmod().get_levels != nullptr) cholmod().set_levels(levels_);
  }
  SerialOpenMP(const SerialOpenMP&) = delete;
  SerialOpenMP& operator=(const SerialOpenMP&) = delete;

 private:
  int levels_ = 0;
};

}  // namespace

struct SparseFactor::Cholmod {
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  cholmod_dense* x = nullptr;  ///< solve2's reused result and workspaces
  cholmod_dense* y = nullptr;
  cholmod_dense* e = nullptr;
  cholmod_dense b;  ///< a view of the caller's vector
  /// The supernodal factorisation reads the lower triangle (an upper one it transposes,
  /// allocating, at every call): a lower copy of the pattern, and where each upper value goes.
  Sparse lower;
  std::vector<int> to_lower;
  double lnz = 0;  ///< entries of L of the last order()

  Cholmod() {
    cholmod().start(&common);
    common.print = 0;
    common.error_handler = nullptr;
    b = cholmod_dense{};
  }
  ~Cholmod() {
    cholmod().free_factor(&factor, &common);
    cholmod().free_dense(&x, &common);
    cholmod().free_dense(&y, &common);
    cholmod().free_dense(&e, &common);
    cholmod().finish(&common);
  }
  Cholmod(const Cholmod&) = delete;
  Cholmod& operator=(const Cholmod&) = delete;

  double order(const Sparse& full, int method, std::vector<int>& perm);

  /// A view of an Eigen matrix's upper (stype 1) or lower (-1) triangle; CHOLMOD ignores
  /// the other part.
  static cholmod_sparse view(const Sparse& a, int stype = 1) {
    cholmod_sparse s{};
    s.nrow = static_cast<size_t>(a.rows());
    s.ncol = static_cast<size_t>(a.cols());
    s.nzmax = static_cast<size_t>(a.nonZeros());
    s.p = const_cast<int*>(a.outerIndexPtr());
    s.i = const_cast<int*>(a.innerIndexPtr());
    s.x = const_cast<double*>(a.valuePtr());
    s.stype = stype;
    s.itype = CHOLMOD_INT;
    s.xtype = CHOLMOD_REAL;
    s.dtype = CHOLMOD_DOUBLE;
    s.sorted = 1;
    s.packed = 1;
    return s;
  }

  cholmod_dense* view(Eigen::VectorXd& v) {
    b.nrow = static_cast<size_t>(v.size());
    b.ncol = 1;
    b.nzmax = b.nrow;
    b.d = b.nrow;
    b.x = v.data();
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    return &b;
  }

  /// The solve writes into x (allocated at the first call, reused); copy it back.
  void solve(int sys, Eigen::VectorXd& v) {
    const SerialOpenMP serial;
    if (!cholmod().solve2(sys, factor, view(v), nullptr, &x, nullptr, &y, &e, &common))
      throw std::runtime_error("cholmod_solve2 failed");
    std::copy_n(static_cast<const double*>(x->x), v.size(), v.data());
  }
};

/// CHOLMOD's symbolic analysis of `full` with one ordering method: fills perm (perm[dof] =
/// row) and returns the factorisation's flops (0 when the analysis failed).
double SparseFactor::Cholmod::order(const Sparse& full, int method, std::vector<int>& perm) {
  cholmod_common& c = common;
  c.nmethods = 1;
  c.method[0].ordering = method;
  c.postorder = 1;
  c.supernodal = CHOLMOD_SIMPLICIAL;  // symbolic only: the ordering and its counts
  cholmod_sparse a = view(full);
  const SerialOpenMP serial;
  cholmod_factor* f = cholmod().analyze(&a, &c);
  if (f == nullptr) return 0;
  const int* p = static_cast<const int*>(f->Perm);  // p[row] = dof
  for (size_t r = 0; r < perm.size(); ++r) perm[static_cast<size_t>(p[r])] = static_cast<int>(r);
  cholmod().free_factor(&f, &c);
  lnz = c.lnz;
  return c.fl;
}

std::vector<int> SparseFactor::ordering(const Sparse& full, Factorization mode) {
  const auto n = static_cast<size_t>(full.rows());
  std::vector<int> perm(n, 0);
  const bool automatic = mode == Factorization::automatic;
  if (n == 0 || mode == Factorization::simplicial ||
      (automatic && full.rows() < kSupernodalMinDof) || cholmod_api() == nullptr)
    return eigen_amd(full);
  cholmod_ = std::make_unique<Cholmod>();
  const double amd_flops = cholmod_->order(full, CHOLMOD_AMD, perm);
  if (amd_flops == 0) {
    cholmod_.reset();
    return eigen_amd(full);
  }
  // Chains and trees: few flops per entry of L, nothing for a supernodal method to gain.
  if (automatic && amd_flops < kSupernodalMinFlopsPerEntry * cholmod_->lnz) {
    cholmod_.reset();
    return perm;
  }
  std::vector<int> nd(n, 0);  // METIS nested dissection: fewer flops on large meshes
  const double nd_flops = cholmod_->order(full, CHOLMOD_METIS, nd);
  if (nd_flops > 0 && nd_flops < amd_flops) perm.swap(nd);
  backend_ = Backend::supernodal;
  return perm;
}

void SparseFactor::analyze(const Sparse& upper) {
  if (backend_ == Backend::simplicial) {
    ldlt_.analyze_in_place(upper);
    return;
  }
  cholmod_common& c = cholmod_->common;
  c.nmethods = 1;  // the matrix is already in its ordering: keep it
  c.method[0].ordering = CHOLMOD_NATURAL;
  c.postorder = 0;
  c.supernodal = CHOLMOD_SUPERNODAL;
  c.final_ll = 1;
  cholmod_->lower = upper.transpose();  // the same pattern mirrored
  cholmod_->lower.makeCompressed();
  Sparse index = upper;  // each upper entry's index, carried through the transpose
  for (Index k = 0; k < index.nonZeros(); ++k) index.valuePtr()[k] = static_cast<double>(k);
  const Sparse mirrored = index.transpose();
  cholmod_->to_lower.assign(static_cast<size_t>(upper.nonZeros()), 0);
  for (Index k = 0; k < mirrored.nonZeros(); ++k)
    cholmod_->to_lower[static_cast<size_t>(mirrored.valuePtr()[k])] = static_cast<int>(k);
  cholmod_sparse a = Cholmod::view(cholmod_->lower, -1);
  const SerialOpenMP serial;
  cholmod_->factor = cholmod().analyze(&a, &c);
  if (cholmod_->factor == nullptr) throw std::runtime_error("cholmod_analyze failed");
  pivots_ = Eigen::VectorXd::Zero(upper.rows());
}

bool SparseFactor::factorize(const Sparse& upper) {
  if (backend_ == Backend::simplicial) {
    ldlt_.factorize_in_place(upper);
    return ldlt_.info() == Eigen::Success;
  }
  cholmod_common& c = cholmod_->common;
  double* lower = cholmod_->lower.valuePtr();
  const double* values = upper.valuePtr();
  for (size_t k = 0; k < cholmod_->to_lower.size(); ++k) lower[cholmod_->to_lower[k]] = values[k];
  cholmod_sparse a = Cholmod::view(cholmod_->lower, -1);
  {
    const SerialOpenMP serial;
    cholmod().factorize(&a, cholmod_->factor, &c);
  }
  if (c.status != CHOLMOD_OK) return false;
  // Supernode s holds columns super[s]..super[s+1]-1 as a dense column-major block of
  // pi[s+1]-pi[s] rows starting at px[s]; its diagonal is the first rows of each column.
  const cholmod_factor& f = *cholmod_->factor;
  const auto* super = static_cast<const int*>(f.super);
  const auto* pi = static_cast<const int*>(f.pi);
  const auto* px = static_cast<const int*>(f.px);
  const auto* lx = static_cast<const double*>(f.x);
  for (size_t s = 0; s < f.nsuper; ++s) {
    const int rows = pi[s + 1] - pi[s];
    for (int j = super[s]; j < super[s + 1]; ++j) {
      const int k = j - super[s];
      const double l = lx[px[s] + k * rows + k];
      pivots_[j] = l * l;
    }
  }
  return true;
}

void SparseFactor::fall_back_to_simplicial(const Sparse& upper) {
  backend_ = Backend::simplicial;
  cholmod_.reset();
  ldlt_.analyze_in_place(upper);
}

void SparseFactor::copy_analysis(const SparseFactor& from) {
  backend_ = from.backend_;
  ldlt_.copy_analysis(from.ldlt_);
  pivots_ = from.pivots_;
  cholmod_.reset();
  if (from.cholmod_ == nullptr) return;
  cholmod_ = std::make_unique<Cholmod>();
  cholmod_common& c = cholmod_->common;
  const cholmod_common& given = from.cholmod_->common;
  // The settings analyze() left that factorize() reads.
  c.nmethods = given.nmethods;
  c.method[0].ordering = given.method[0].ordering;
  c.postorder = given.postorder;
  c.supernodal = given.supernodal;
  c.final_ll = given.final_ll;
  cholmod_->lower = from.cholmod_->lower;
  cholmod_->to_lower = from.cholmod_->to_lower;
  cholmod_->lnz = from.cholmod_->lnz;
  if (from.cholmod_->factor == nullptr) return;
  const SerialOpenMP serial;
  cholmod_->factor = cholmod().copy_factor(from.cholmod_->factor, &c);
  if (cholmod_->factor == nullptr) throw std::runtime_error("cholmod_copy_factor failed");
}

#else  // no CHOLMOD: the simplicial backend only

struct SparseFactor::Cholmod {};

std::vector<int> SparseFactor::ordering(const Sparse& full, Factorization) {
  return eigen_amd(full);
}
void SparseFactor::analyze(const Sparse& upper) { ldlt_.analyze_in_place(upper); }
bool SparseFactor::factorize(const Sparse& upper) {
  ldlt_.factorize_in_place(upper);
  return ldlt_.info() == Eigen::Success;
}
void SparseFactor::fall_back_to_simplicial(const Sparse&) {}
void SparseFactor::copy_analysis(const SparseFactor& from) {
  backend_ = from.backend_;
  ldlt_.copy_analysis(from.ldlt_);
  pivots_ = from.pivots_;
}

#endif

SparseFactor::SparseFactor() = default;
SparseFactor::~SparseFactor() = default;

double SparseFactor::min_pivot(Index* at) const {
  const Eigen::VectorXd& d = backend_ == Backend::simplicial ? ldlt_.diagonal() : pivots_;
  if (d.size() == 0) return 0;
  Index k = 0;
  const double v = d.minCoeff(&k);
  if (at != nullptr) *at = k;
  return v;
}

double SparseFactor::max_abs_pivot() const {
  const Eigen::VectorXd& d = backend_ == Backend::simplicial ? ldlt_.diagonal() : pivots_;
  return d.size() == 0 ? 0 : d.cwiseAbs().maxCoeff();
}

void SparseFactor::solve_in_place(Eigen::VectorXd& rhs) {
#ifdef SINEW_HAVE_CHOLMOD
  if (backend_ == Backend::supernodal) {
    cholmod_->solve(CHOLMOD_A, rhs);
    return;
  }
#endif
  ldlt_.matrixL().solveInPlace(rhs);
  rhs.array() /= ldlt_.diagonal().array();
  ldlt_.matrixU().solveInPlace(rhs);
}

void SparseFactor::solve_lt_in_place(Eigen::VectorXd& z) {
#ifdef SINEW_HAVE_CHOLMOD
  if (backend_ == Backend::supernodal) {
    cholmod_->solve(CHOLMOD_Lt, z);
    return;
  }
#endif
  ldlt_.matrixU().solveInPlace(z);
}

}  // namespace sinew::runtime
