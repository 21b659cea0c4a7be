// newton's shape-only set-up (newton_setup.hpp): the pattern every element's node blocks
// and every contact's normal spring fill, its ordering and symbolic factorisation, and the
// slots the assembly scatters into. Moved here from newton.cpp unchanged in what it computes.
#include "runtime/newton_setup.hpp"

#include <algorithm>
#include <functional>

namespace sinew::runtime {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

template <class Fn>
void for_each_dof_of_node(const Model& model, size_t node, Fn&& fn) {
  for (size_t k = 0; k < 2; ++k) {
    const auto p = static_cast<size_t>(model.source[node][k]);
    if (model.weight[node][k] == 0 || model.dof_offset[p] < 0) continue;
    for (uint8_t j = 0; j < model.dof_count[p]; ++j) fn(model.dof_offset[p] + j);
  }
}

/// Visits the (row dof, column dof) entries of node block (i, j) in the assembly's order.
template <class Fn>
void for_each_entry(const Model& model, size_t i, size_t j, Fn&& fn) {
  for (size_t ki = 0; ki < 2; ++ki) {
    const auto pi = static_cast<size_t>(model.source[i][ki]);
    if (model.weight[i][ki] == 0 || model.dof_offset[pi] < 0) continue;
    for (size_t kj = 0; kj < 2; ++kj) {
      const auto pj = static_cast<size_t>(model.source[j][kj]);
      if (model.weight[j][kj] == 0 || model.dof_offset[pj] < 0) continue;
      for (uint8_t a = 0; a < model.dof_count[pi]; ++a)
        for (uint8_t b = 0; b < model.dof_count[pj]; ++b)
          fn(model.dof_offset[pi] + a, model.dof_offset[pj] + b);
    }
  }
}

/// Every (row, column) pair the Hessian can hold, both triangles, in generalized coordinates.
Triplets pattern_pairs(const Model& model) {
  Triplets pairs;
  for (int i = 0; i < model.dof; ++i) pairs.emplace_back(i, i, 1.0);
  for (size_t e = 0; e < model.elements(); ++e)
    for (uint32_t a = model.path_begin[e]; a < model.path_begin[e + 1]; ++a)
      for (uint32_t b = model.path_begin[e]; b < model.path_begin[e + 1]; ++b)
        for_each_dof_of_node(model, static_cast<size_t>(model.path_nodes[a]), [&](int r) {
          for_each_dof_of_node(model, static_cast<size_t>(model.path_nodes[b]),
                               [&](int c) { pairs.emplace_back(r, c, 1.0); });
        });
  // A contact's normal spring couples its node's coordinates even where no element meets the
  // node (coeffRef would insert and move the values that the solver's diagonal points into).
  for (const auto& contact : model.contacts) {
    const auto node = static_cast<size_t>(contact.node);
    for_each_dof_of_node(model, node, [&](int r) {
      for_each_dof_of_node(model, node, [&](int c) { pairs.emplace_back(r, c, 1.0); });
    });
  }
  return pairs;
}

/// Index of entry (r, c), r <= c, in the compressed upper Hessian's values.
int32_t value_index(const Eigen::SparseMatrix<double>& h, int r, int c) {
  const int* inner = h.innerIndexPtr();
  const int* first = inner + h.outerIndexPtr()[c];
  const int* last = inner + h.outerIndexPtr()[c + 1];
  return static_cast<int32_t>(std::lower_bound(first, last, r) - inner);
}

void build_slots(const Model& model, NewtonSetup& s) {
  s.pair_base.assign(model.elements() + 1, 0);
  for (size_t e = 0; e < model.elements(); ++e) {
    const uint32_t count = model.path_begin[e + 1] - model.path_begin[e];
    s.pair_base[e + 1] = s.pair_base[e] + count * count;
  }
  s.pair_slot.assign(s.pair_base.back(), 0);
  for (size_t e = 0; e < model.elements(); ++e) {
    const uint32_t begin = model.path_begin[e], count = model.path_begin[e + 1] - begin;
    for (uint32_t a = 0; a < count; ++a)
      for (uint32_t b = 0; b < count; ++b) {
        s.pair_slot[s.pair_base[e] + a * count + b] = static_cast<uint32_t>(s.slots.size());
        for_each_entry(model, static_cast<size_t>(model.path_nodes[begin + a]),
                       static_cast<size_t>(model.path_nodes[begin + b]), [&](int r, int c) {
                         const int pr = s.perm[static_cast<size_t>(r)];
                         const int pc = s.perm[static_cast<size_t>(c)];
                         s.slots.push_back(pr <= pc ? value_index(s.hessian, pr, pc) : -1);
                       });
      }
  }
}

void build_pattern(const Model& model, Factorization mode, NewtonSetup& s) {
  const int n = model.dof;
  const Triplets pairs = pattern_pairs(model);
  Eigen::SparseMatrix<double> full(n, n);
  full.setFromTriplets(pairs.begin(), pairs.end());
  s.perm = s.factor.ordering(full, mode);
  Triplets upper;
  for (const auto& t : pairs) {
    const int r = s.perm[static_cast<size_t>(t.row())], c = s.perm[static_cast<size_t>(t.col())];
    if (r <= c) upper.emplace_back(r, c, 0.0);
  }
  s.hessian.resize(n, n);
  s.hessian.setFromTriplets(upper.begin(), upper.end());
  s.hessian.makeCompressed();
  s.diag.assign(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i) s.diag[static_cast<size_t>(i)] = value_index(s.hessian, i, i);
  s.factor.analyze(s.hessian);
}

void mix(size_t& h, size_t v) { h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2); }

template <class T>
void mix_all(size_t& h, const std::vector<T>& values) {
  mix(h, values.size());
  for (const T& v : values) mix(h, std::hash<T>{}(v));
}

}  // namespace

Shape shape_of(const Model& model, Factorization mode) {
  Shape s;
  s.dof = model.dof;
  s.mode = mode;
  s.dof_offset = model.dof_offset;
  s.dof_count = model.dof_count;
  s.sources.reserve(2 * model.nodes());
  for (size_t i = 0; i < model.nodes(); ++i)
    for (size_t k = 0; k < 2; ++k)
      s.sources.push_back(model.weight[i][k] == 0 ? -1 : model.source[i][k]);
  s.path_begin = model.path_begin;
  s.path_nodes = model.path_nodes;
  for (const Contact& c : model.contacts) s.contact_nodes.push_back(c.node);
  size_t h = std::hash<int32_t>{}(s.dof);
  mix(h, static_cast<size_t>(mode));
  mix_all(h, s.dof_offset);
  mix_all(h, s.dof_count);
  mix_all(h, s.sources);
  mix_all(h, s.path_begin);
  mix_all(h, s.path_nodes);
  mix_all(h, s.contact_nodes);
  s.hash = h;
  return s;
}

std::shared_ptr<const NewtonSetup> build_setup(const Model& model, Factorization mode) {
  auto s = std::make_shared<NewtonSetup>();
  s->shape = shape_of(model, mode);
  build_pattern(model, mode, *s);
  build_slots(model, *s);
  return s;
}

}  // namespace sinew::runtime
