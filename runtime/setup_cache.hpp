// newton's set-ups kept by shape (newton_setup.hpp has what one holds), for callers that solve
// many cases of the same network with other numbers: batch (one cache per batch, shared by
// its threads) and KeptSolver. A case whose shape differs (another topology variant, a node
// kind, a path) gets a set-up of its own; an equal one (compared whole, not by hash) reuses
// the kept one, and its solve is bit-identical to solve_case's. No Eigen here.
#pragma once
#include <cstddef>
#include <memory>
#include <optional>

#include "ir/model.hpp"
#include "runtime/solve.hpp"

namespace sinew::runtime {

struct Model;
struct NewtonSetup;

class SetupCache {
 public:
  /// Keeps up to `capacity` shapes; a set-up built beyond them serves its solve only.
  explicit SetupCache(size_t capacity = 64);
  ~SetupCache();
  SetupCache(const SetupCache&) = delete;
  SetupCache& operator=(const SetupCache&) = delete;

  /// The kept set-up of `model`'s shape, or one built now (and kept). Thread-safe; the
  /// set-up handed out is immutable and may be used by any number of solvers at once.
  std::shared_ptr<const NewtonSetup> setup(const Model& model, Factorization mode);

  size_t built() const;   ///< set-ups built (one per distinct shape while below capacity)
  size_t reused() const;  ///< set-ups handed out again
  size_t shapes() const;  ///< shapes kept

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// solve_case (solve.hpp) with newton's set-up taken from `setups` (nullptr: built for this
/// solve, as solve_case does). The result is the same, bit for bit.
CaseResult solve_case(const ir::Model& model, std::optional<ir::CaseId> which,
                      const SolverOptions& options, SetupCache* setups);

}  // namespace sinew::runtime
