// The rounding floor (floor.hpp). A tension T(l) computed from rounded positions is uncertain
// by tau = u (|T| + |dT/dl| dl) with dl = the rounding of the path length (each segment's ends
// and length carry a relative rounding u = kFloorUlps); it pulls each end along the segment's
// direction, whose own rounding moves the pull sideways by |T| u (|a| + |b|) / |b - a| (none is
// claimed for a segment shorter than 1e3 times that rounding of its ends). Loads
// and contact forces round relatively. Missed terms (surface reactions passed to anchors)
// only make the floor smaller: then a solve does not stop at it, never the other way.
#include "runtime/floor.hpp"

#include <cmath>

namespace sinew::runtime {
namespace {

using Eigen::Index;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Index col(size_t i) { return static_cast<Index>(i); }
Index col(int32_t i) { return static_cast<Index>(i); }

/// Adds a pull of rounding tau along u (and `across` N^2 sideways) at node j, passed to its
/// primary nodes through their weights and bases as the force itself is.
void add_end(const Model& model, size_t j, const Vector3d& u, double tau, double across,
             RoundingFloor& floor) {
  for (size_t k = 0; k < 2; ++k) {
    const double w = model.weight[j][k];
    const auto p = static_cast<size_t>(model.source[j][k]);
    if (w == 0 || model.dof_offset[p] < 0) continue;
    const Vector3d v = w * tau * (model.basis[p].transpose() * u);
    floor.along[p] += v * v.transpose();
    floor.across[p] += w * w * across;
  }
}

void add_element(const Model& model, const Workspace& ws, size_t e, bool with_stiffness,
                 RoundingFloor& floor) {
  const uint32_t begin = model.path_begin[e], end = model.path_begin[e + 1];
  const double dl = length_rounding(model, ws, e);
  const double t = std::abs(ws.tension[e]);
  const double tau = kFloorUlps * t + (with_stiffness ? std::abs(ws.tangent[e]) * dl : 0.0);
  for (uint32_t p = begin; p + 1 < end; ++p) {
    const SegmentGeometry& g = ws.seg[p];
    const auto a = static_cast<size_t>(model.path_nodes[p]);
    const auto b = static_cast<size_t>(model.path_nodes[p + 1]);
    const double reach = ws.x.col(col(a)).norm() + ws.x.col(col(b)).norm();
    // A segment not much longer than the rounding of its ends has no resolved direction at
    // all: no floor is claimed for it (a pull collapsing onto its anchor is no equilibrium).
    const double side = g.length > 1e3 * kFloorUlps * reach ? t * kFloorUlps * reach / g.length : 0;
    add_end(model, a, g.dir_a, tau, side * side, floor);
    add_end(model, b, g.dir_b, tau, side * side, floor);
  }
}

}  // namespace

double length_rounding(const Model& model, const Workspace& ws, size_t e) {
  double dl = 0;
  for (uint32_t p = model.path_begin[e]; p + 1 < model.path_begin[e + 1]; ++p)
    dl += ws.x.col(col(model.path_nodes[p])).norm() +
          ws.x.col(col(model.path_nodes[p + 1])).norm() + ws.seg[p].length;
  return kFloorUlps * dl;
}

void init_floor(const Model& model, RoundingFloor& floor) {
  floor.along.assign(model.nodes(), Matrix3d::Zero());
  floor.across.assign(model.nodes(), 0.0);
}

void compute_floor(const Model& model, const Workspace& ws, RoundingFloor& floor,
                   bool with_stiffness) {
  for (size_t i = 0; i < model.nodes(); ++i) {
    floor.along[i].setZero();
    const double load = kFloorUlps * model.load.col(col(i)).norm();
    floor.across[i] = 0;
    add_end(model, i, Vector3d::UnitX(), 0, load * load, floor);
  }
  for (size_t e = 0; e < model.elements(); ++e) add_element(model, ws, e, with_stiffness, floor);
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    if (!ws.contact_active[c]) continue;
    const double f = kFloorUlps * ws.contact_force[c];
    add_end(model, static_cast<size_t>(model.contacts[c].node), ws.contact_normal[c], f, 0, floor);
  }
}

NodeFloor floor_at(const Model& model, const Workspace& ws, const RoundingFloor& floor, size_t i) {
  const int32_t off = model.dof_offset[i];
  const uint8_t k = model.dof_count[i];
  if (off < 0 || k == 0) return {};
  Vector3d r = Vector3d::Zero();
  for (uint8_t j = 0; j < k; ++j) r[j] = ws.gen_force[off + j];
  const double norm = r.norm();
  if (norm == 0) return {};
  const Vector3d u = r / norm;
  return {norm, std::sqrt(u.dot(floor.along[i] * u) + floor.across[i])};
}

FloorCheck check_floor(const Model& model, const Workspace& ws, const RoundingFloor& floor) {
  FloorCheck out;
  for (size_t i = 0; i < model.nodes(); ++i) {
    const NodeFloor f = floor_at(model, ws, floor, i);
    if (f.residual == 0) continue;
    const double ratio = f.at > 0 ? f.residual / f.at : INFINITY;
    if (out.node < 0 || ratio > out.ratio) out = {ratio, static_cast<int32_t>(i), f.at};
  }
  return out;
}

}  // namespace sinew::runtime
