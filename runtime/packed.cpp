#include "runtime/packed.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace sinew::runtime {
namespace {

using Eigen::Vector3d;

Vector3d to_eigen(const ir::Vec3& v) { return {v[0], v[1], v[2]}; }

/// Unit directions to the neighbours of node `n` along every element path through it.
std::vector<Vector3d> link_directions(const ir::Model& model, size_t n) {
  std::vector<Vector3d> dirs;
  const Vector3d x = to_eigen(model.nodes[n].position);
  for (const ir::Element& e : model.elements) {
    for (size_t k = 0; k < e.path.size(); ++k) {
      if (e.path[k].index() != n) continue;
      for (size_t j : {k - 1, k + 1}) {
        if (j >= e.path.size()) continue;  // k - 1 wraps around to a huge value at k == 0
        const Vector3d d = to_eigen(model.node(e.path[j]).position) - x;
        if (d.norm() > 0) dirs.push_back(d.normalized());
      }
    }
  }
  return dirs;
}

/// A hinge's axis when not given: the normal of the plane of the first two non-parallel links.
std::optional<Vector3d> derive_hinge_axis(const std::vector<Vector3d>& dirs) {
  for (size_t i = 0; i < dirs.size(); ++i)
    for (size_t j = i + 1; j < dirs.size(); ++j) {
      const Vector3d n = dirs[i].cross(dirs[j]);
      if (n.norm() > 1e-6) return n.normalized();
    }
  return std::nullopt;
}

/// Orthonormal basis of the plane normal to unit `axis`.
Eigen::Matrix3d plane_basis(const Vector3d& axis) {
  const Vector3d helper = std::abs(axis.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  const Vector3d u = axis.cross(helper).normalized();
  Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
  b.col(0) = u;
  b.col(1) = axis.cross(u);
  return b;
}

/// Nodes touched by a bone: held in ProblemMode::forces.
std::vector<uint8_t> bone_nodes(const ir::Model& model) {
  std::vector<uint8_t> held(model.nodes.size(), 0);
  for (const ir::Element& e : model.elements)
    if (e.kind == ir::ElementKind::bone)
      for (ir::NodeId n : e.path) held[n.index()] = 1;
  return held;
}

/// Sets dof_count and basis of node `i` from its kind (before offsets are assigned).
void set_freedom(const ir::Model& model, size_t i, bool held, Model& out) {
  const ir::Node& node = model.nodes[i];
  Eigen::Matrix3d& b = out.basis[i];
  b = Eigen::Matrix3d::Identity();
  uint8_t count = 3;
  const Vector3d axis = to_eigen(node.axis);
  if (held || node.kind == ir::NodeKind::grounded) {
    count = 0;
  } else if (node.kind == ir::NodeKind::hinge) {
    std::optional<Vector3d> a;
    if (axis.norm() > 0)
      a = axis.normalized();
    else
      a = derive_hinge_axis(link_directions(model, i));
    if (a) {  // no axis and no two non-parallel links: the node stays free (documented)
      b = plane_basis(*a);
      count = 2;
    }
  } else if (node.kind == ir::NodeKind::slider) {
    Vector3d d = axis;
    if (d.norm() == 0) {
      const auto dirs = link_directions(model, i);
      if (!dirs.empty()) d = dirs.front();
    }
    if (d.norm() > 0) {
      b = Eigen::Matrix3d::Zero();
      b.col(0) = d.normalized();
      count = 1;
    }
  }
  out.dof_count[i] = count;
}

void lower_nodes(const ir::Model& model, ir::ProblemMode mode, Model& out) {
  const size_t n = model.nodes.size();
  out.start.resize(3, static_cast<Eigen::Index>(n));
  out.load = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(n));
  out.dof_offset.assign(n, -1);
  out.dof_count.assign(n, 0);
  out.basis.assign(n, Eigen::Matrix3d::Identity());
  out.source.assign(n, {0, 0});
  out.weight.assign(n, {1.0, 0.0});
  out.is_primary.assign(n, 1);
  out.node_radius.assign(n, 0);
  const auto held = bone_nodes(model);
  for (size_t i = 0; i < n; ++i) {
    const ir::Node& node = model.nodes[i];
    out.start.col(static_cast<Eigen::Index>(i)) = to_eigen(node.position);
    out.node_radius[i] = node.radius;
    out.source[i] = {static_cast<int32_t>(i), static_cast<int32_t>(i)};
    if (node.kind == ir::NodeKind::insertion && node.bone) {
      const ir::Element& bone = model.element(*node.bone);
      const ir::NodeId a = bone.path.front(), b = bone.path.back();
      // Insertions on insertions are not chained: such a node stays free (documented limit).
      if (model.node(a).kind != ir::NodeKind::insertion &&
          model.node(b).kind != ir::NodeKind::insertion) {
        out.is_primary[i] = 0;
        out.source[i] = {a.value, b.value};
        out.weight[i] = {1 - node.t, node.t};
        continue;
      }
    }
    set_freedom(model, i, mode == ir::ProblemMode::forces && held[i], out);
  }
  int32_t next = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!out.is_primary[i] || out.dof_count[i] == 0) continue;
    out.dof_offset[i] = next;
    next += out.dof_count[i];
  }
  out.dof = next;
}

PackedLaw pack_law(const ir::Element& e, Model& out) {
  PackedLaw law;
  law.kind = e.law.kind;
  const double area = std::numbers::pi * e.radius * e.radius;
  law.ea = e.law.ea > 0 ? e.law.ea : e.modulus * area;
  law.rest_length = e.rest_length;
  for (size_t k = 0; k < e.law.params.size() && k < law.p.size(); ++k) law.p[k] = e.law.params[k];
  if (law.kind == ir::LawKind::force_source && !e.law.params.empty()) law.force = e.law.params[0];
  if (law.kind == ir::LawKind::hill && e.law.params.size() > 4) law.activation = e.law.params[4];
  law.constant_volume = e.law.constant_volume;
  law.table_begin = static_cast<uint32_t>(out.table_points.size());
  for (const auto& pt : e.law.points) out.table_points.push_back(pt);
  law.table_end = static_cast<uint32_t>(out.table_points.size());
  return law;
}

void lower_elements(const ir::Model& model, Model& out) {
  out.path_begin.assign(1, 0);
  for (size_t ei = 0; ei < model.elements.size(); ++ei) {
    const ir::Element& e = model.elements[ei];
    const size_t base = out.path_nodes.size();
    for (ir::NodeId id : e.path) out.path_nodes.push_back(id.value);
    out.path_begin.push_back(static_cast<uint32_t>(out.path_nodes.size()));
    out.seg_wrap.resize(out.path_nodes.size(), -1);
    out.seg_wraps.resize(out.path_nodes.size(), 0);
    // A segment's wraps are kept consecutive, in the order written (the order the path meets
    // them). verify() guarantees segments in range and valid surfaces.
    const auto by_segment = [](const ir::Wrap& x, const ir::Wrap& y) {
      return x.segment < y.segment;
    };
    std::vector<ir::Wrap> sorted;  // only when written out of segment order
    if (!std::is_sorted(e.wraps.begin(), e.wraps.end(), by_segment)) {
      sorted = e.wraps;
      std::stable_sort(sorted.begin(), sorted.end(), by_segment);
    }
    for (const ir::Wrap& w : sorted.empty() ? e.wraps : sorted) {
      if (w.segment + 1 >= e.path.size() || !w.surface.valid()) continue;  // verify() rejects
      if (out.seg_wrap[base + w.segment] < 0)
        out.seg_wrap[base + w.segment] = static_cast<int32_t>(out.wraps.size());
      ++out.seg_wraps[base + w.segment];
      out.wraps.push_back(
          {static_cast<int32_t>(ei), static_cast<int32_t>(w.segment), w.surface.value, w.side});
    }
    out.laws.push_back(pack_law(e, out));
    out.nominal_ea.push_back(out.laws.back().ea);
    out.compresses.push_back(law_compresses(e.law.kind) ? 1 : 0);
  }
}

void lower_surfaces(const ir::Model& model, Model& out) {
  for (const ir::Surface& s : model.surfaces) {
    PackedSurface p;
    p.kind = s.kind;
    p.center = to_eigen(s.center);
    const Vector3d axis = to_eigen(s.axis);
    if (axis.norm() > 0) p.axis = axis.normalized();
    p.radius = s.radius;
    if (s.anchor_a) p.anchor_a = s.anchor_a->value;
    if (s.anchor_b) p.anchor_b = s.anchor_b->value;
    out.surfaces.push_back(p);
  }
  for (size_t i = 0; i < model.nodes.size(); ++i)
    for (ir::SurfaceId s : model.nodes[i].contacts)
      out.contacts.push_back({static_cast<int32_t>(i), s.value});
}

void apply_case(const ir::LoadCase& c, Model& out) {
  for (const ir::MuscleSetting& m : c.muscles) {
    PackedLaw& law = out.laws.at(m.element.index());
    if (m.force) law.force = *m.force;
    if (m.rest_length) law.rest_length = *m.rest_length;
    if (m.activation) law.activation = *m.activation;
  }
  for (const ir::PointLoad& l : c.loads) out.load.col(l.node.value) += to_eigen(l.force);
}

}  // namespace

Model lower(const ir::Model& model, std::optional<ir::CaseId> which) {
  Model out;
  const ir::LoadCase* c = which ? &model.cases.at(which->index()) : nullptr;
  lower_nodes(model, c ? c->mode : ir::ProblemMode::posture, out);
  lower_elements(model, out);
  lower_surfaces(model, out);
  if (c) apply_case(*c, out);
  return out;
}

}  // namespace sinew::runtime
