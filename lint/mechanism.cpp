// W1016: a mechanism found before solving. Rows of the compatibility matrix R (dofs.hpp) say
// how each element's length changes, to first order, as the free coordinates move; a motion d
// with R d = 0 stretches nothing, so no stiffness resists it (the transpose of R is the
// linearised equilibrium matrix: rank(R) < #coordinates means some loads cannot be carried).
// First each node alone (exact, and names the node and direction), then each grounded part as
// a whole (dense elimination, parts up to kMaxPartCols coordinates) for motions that need
// several nodes. Tension (geometric stiffness) can still hold a first-order mechanism at
// equilibrium; the message says so.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "lint/dofs.hpp"
#include "lint/graph.hpp"
#include "lint/rules.hpp"

namespace sinew::lint {
namespace {

constexpr size_t kMaxPartCols = 600;
constexpr size_t kMaxReportsPerPart = 3;

std::string format_dir(const ir::Vec3& v) {
  auto c = [](double x) { return std::abs(x) < 5e-4 ? 0.0 : x; };
  return fmt::format("({:.3g}, {:.3g}, {:.3g})", c(v[0]), c(v[1]), c(v[2]));
}

ir::Vec3 world(const std::vector<ir::Vec3>& basis, const Vector& coef, size_t offset) {
  ir::Vec3 w{0, 0, 0};
  for (size_t k = 0; k < basis.size(); ++k)
    for (size_t c = 0; c < 3; ++c) w[c] += coef[offset + k] * basis[k][c];
  return w;
}

class MechanismCheck {
 public:
  explicit MechanismCheck(Context& cx)
      : cx_(cx), m_(cx.model()), d_(build_dofs(cx)), parts_(connected_parts(m_)) {
    col_rows_.resize(d_.cols);
    for (size_t r = 0; r < d_.rows.size(); ++r)
      for (const auto& [col, v] : d_.rows[r]) col_rows_[col].push_back(r);
    part_held_.assign(static_cast<size_t>(parts_.count), false);
    part_nodes_.resize(static_cast<size_t>(parts_.count));
    node_modes_.resize(m_.nodes.size());
    local_of_.assign(d_.cols, SIZE_MAX);
    for (size_t i = 0; i < m_.nodes.size(); ++i) {
      auto part = static_cast<size_t>(parts_.part_of[i]);
      part_nodes_[part].push_back(i);
      if (cx.held(ir::NodeId(static_cast<int32_t>(i)))) part_held_[part] = true;
    }
  }

  void run() {
    for (size_t i = 0; i < m_.nodes.size(); ++i) check_node(i);
    report_alone();
    for (int32_t p = 0; p < parts_.count; ++p) check_part(p);
  }

 private:
  bool checked(size_t node) const {
    return part_held_[static_cast<size_t>(parts_.part_of[node])] &&
           !cx_.elements_at(ir::NodeId(static_cast<int32_t>(node))).empty();
  }

  // Motions of node i alone that no element at it resists.
  void check_node(size_t i) {
    size_t k = d_.basis[i].size();
    if (k == 0 || !checked(i)) return;
    size_t c0 = d_.first_col[i];
    std::vector<Vector> rows;
    for (size_t c = c0; c < c0 + k; ++c)
      for (size_t r : col_rows_[c]) {
        Vector v(k, 0.0);
        for (size_t j = 0; j < k; ++j)
          if (auto it = d_.rows[r].find(c0 + j); it != d_.rows[r].end()) v[j] = it->second;
        rows.push_back(std::move(v));
      }
    std::vector<Vector> basis;
    extend_basis(basis, rows, 1e-9);
    size_t rank = basis.size();
    std::vector<Vector> units;
    for (size_t j = 0; j < k; ++j) {
      units.emplace_back(k, 0.0);
      units.back()[j] = 1;
    }
    extend_basis(basis, units, 1e-9);
    std::vector<ir::Vec3> free_dirs;
    for (size_t j = rank; j < basis.size(); ++j) {
      free_dirs.push_back(world(d_.basis[i], basis[j], 0));
      node_modes_[i].push_back(basis[j]);
    }
    if (free_dirs.empty()) return;
    std::string how = free_dirs.size() == 1   ? "along " + format_dir(free_dirs[0])
                      : free_dirs.size() == 2 ? "in the plane of " + format_dir(free_dirs[0]) +
                                                    " and " + format_dir(free_dirs[1])
                                              : "in any direction";
    alone_[{parts_.part_of[i], how}].push_back(i);
  }

  // One finding per part and kind of motion: a chain of nodes each free the same way is one
  // mistake (a planar chain in 3D, a missing row of elements), not one warning per node.
  void report_alone() {
    for (const auto& [key, nodes] : alone_) {
      const std::string& how = key.second;
      const size_t first = nodes.front();
      const std::string name = quoted(m_.nodes[first].name, first);
      if (nodes.size() == 1) {
        report(first,
               fmt::format("node {} is a mechanism: it can move {} without stretching any element",
                           name, how),
               "free to move " + how);
        continue;
      }
      std::string others;
      constexpr size_t kListed = 8;
      for (size_t k = 1; k < nodes.size() && k <= kListed; ++k)
        others += (k > 1 ? ", " : "") + quoted(m_.nodes[nodes[k]].name, nodes[k]);
      if (nodes.size() > kListed + 1)
        others += fmt::format(" and {} more", nodes.size() - 1 - kListed);
      report(first,
             fmt::format("node {} and {} other node{} of its part are mechanisms: each can move "
                         "{} without stretching any element",
                         name, nodes.size() - 1, nodes.size() == 2 ? "" : "s", how),
             "free to move " + how, "the others: " + others);
    }
  }

  // Motions of a whole grounded part beyond the single-node ones already reported.
  void check_part(int32_t p) {
    if (!part_held_[static_cast<size_t>(p)]) return;
    const std::vector<size_t>& nodes = part_nodes_[static_cast<size_t>(p)];
    std::vector<size_t> cols;
    for (size_t i : nodes)
      if (checked(i))
        for (size_t k = 0; k < d_.basis[i].size(); ++k) cols.push_back(d_.first_col[i] + k);
    if (cols.empty() || cols.size() > kMaxPartCols) return;
    for (size_t j = 0; j < cols.size(); ++j) local_of_[cols[j]] = j;
    std::vector<size_t> rows;
    for (size_t c : cols) rows.insert(rows.end(), col_rows_[c].begin(), col_rows_[c].end());
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    std::vector<Vector> dense;
    for (size_t r : rows) {
      Vector v(cols.size(), 0.0);
      for (const auto& [col, val] : d_.rows[r])
        if (local_of_[col] != SIZE_MAX) v[local_of_[col]] = val;
      dense.push_back(std::move(v));
    }
    std::vector<Vector> known;  // single-node modes of this part, in local columns
    for (size_t i : nodes)
      for (const Vector& coef : node_modes_[i]) {
        Vector v(cols.size(), 0.0);
        for (size_t q = 0; q < coef.size(); ++q) v[local_of_[d_.first_col[i] + q]] = coef[q];
        known.push_back(std::move(v));
      }
    std::vector<Vector> basis;
    extend_basis(basis, known, 1e-9);
    size_t before = basis.size();
    extend_basis(basis, null_space(std::move(dense), cols.size(), 1e-9), 1e-6);
    size_t extra = basis.size() - before;
    for (size_t j = before; j < basis.size() && j < before + kMaxReportsPerPart; ++j)
      report_mode(nodes, basis[j], extra);
    for (size_t c : cols) local_of_[c] = SIZE_MAX;
  }

  // Reports one mode (over the part's local columns) at the node that moves most.
  void report_mode(const std::vector<size_t>& nodes, const Vector& mode, size_t total) {
    size_t best = nodes[0], moving = 0;
    double best_len = -1;
    ir::Vec3 best_dir{};
    std::vector<double> len;
    for (size_t i : nodes) {
      ir::Vec3 w{0, 0, 0};
      for (size_t k = 0; k < d_.basis[i].size(); ++k) {
        size_t col = local_of_[d_.first_col[i] + k];
        if (col == SIZE_MAX) continue;
        for (size_t c = 0; c < 3; ++c) w[c] += mode[col] * d_.basis[i][k][c];
      }
      len.push_back(distance(w, {0, 0, 0}));
      if (len.back() > best_len) best_len = len.back(), best = i, best_dir = w;
    }
    for (double l : len) moving += l > 1e-3 * best_len ? 1 : 0;
    for (double& c : best_dir) c /= best_len;
    report(best,
           fmt::format("node {} is part of a mechanism: it can move along {} together with {} "
                       "other node{} without stretching any element",
                       quoted(m_.nodes[best].name, best), format_dir(best_dir), moving - 1,
                       moving == 2 ? "" : "s"),
           "moves in the mechanism",
           total > kMaxReportsPerPart
               ? fmt::format("this part has {} such independent motions; the first {} are reported",
                             total, kMaxReportsPerPart)
               : std::string());
  }

  void report(size_t node, std::string message, std::string label, std::string extra = {}) {
    Finding f{.code = support::Code::lint_mechanism,
              .where = m_.nodes[node].prov,
              .message = std::move(message),
              .label = std::move(label),
              .notes = {"to first order nothing resists this motion: the equilibrium system is "
                        "rank-deficient, and only tension in the strands can hold it"},
              .help = "add an element that spans this direction, or ground or constrain the node"};
    if (d_.planar) f.notes.push_back("the network is planar: only motion in its plane is checked");
    if (!extra.empty()) f.notes.push_back(std::move(extra));
    cx_.report(f);
  }

  Context& cx_;
  const ir::Model& m_;
  Dofs d_;
  Parts parts_;
  std::vector<std::vector<size_t>> col_rows_;
  std::vector<bool> part_held_;
  std::vector<std::vector<size_t>> part_nodes_;
  std::vector<std::vector<Vector>> node_modes_;  ///< per node: its single-node mechanisms
  std::vector<size_t> local_of_;  ///< global column -> column within the part being checked
  /// (part, how it moves) -> the nodes free alone that way, in node order
  std::map<std::pair<int32_t, std::string>, std::vector<size_t>> alone_;
};

}  // namespace

void check_mechanisms(Context& cx) { MechanismCheck(cx).run(); }

}  // namespace sinew::lint
