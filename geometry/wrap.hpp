// Path geometry of one element segment a -> b: straight, or wrapped over a sphere or an
// infinite cylinder along the shortest path (straight, tangent arc or helix, straight).
// All lengths mm, angles rad.
#pragma once
#include <Eigen/Core>
#include <span>

namespace sinew::geometry {

/// Depth (mm) below which a point inside a surface of radius r (mm) counts as on it: the
/// geometry's rounding, relative to the radius. An end of a wrapped segment that near the
/// surface (inside or out) starts its wrap there; deeper inside, the segment is straight.
inline double surface_tolerance(double r) { return 1e-6 + 1e-6 * r; }

/// Distance (mm) of `x` from a sphere's centre, or from a cylinder's axis (unit `axis`).
inline double surface_distance(const Eigen::Vector3d& x, const Eigen::Vector3d& center,
                               const Eigen::Vector3d* axis) {
  Eigen::Vector3d d = x - center;
  if (axis) d -= d.dot(*axis) * *axis;
  return d.norm();
}

/// Which ends of a segment are nodes of the path (an end on the surface starts the wrap
/// there), rather than points where it leaves another surface of a sequence.
struct Ends {
  bool a_is_node = true, b_is_node = true;
};

struct SegmentGeometry {
  double length = 0;                                ///< mm, total path length a -> b
  Eigen::Vector3d dir_a = Eigen::Vector3d::Zero();  ///< unit: a pulled toward here (= -dL/da)
  Eigen::Vector3d dir_b = Eigen::Vector3d::Zero();  ///< unit: b pulled toward here (= -dL/db)
  double straight_a = 0, straight_b = 0;  ///< mm, straight parts at a and b (curvature terms)
  bool wrapped = false;                   ///< true when the path touches the surface
  double angle = 0;                       ///< rad, wrap angle about the centre / axis
  Eigen::Vector3d tangent_a = Eigen::Vector3d::Zero(), tangent_b = Eigen::Vector3d::Zero();
  // Cylinder wraps only (axis zero otherwise): the unrolled geometry, for the exact Hessian.
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  ///< unit cylinder axis
  double plane_length = 0;                         ///< mm, cross-section path length L2
  double plane_a = 0, plane_b = 0;                 ///< mm, cross-section straight parts
  // Sphere wraps only (sphere_radius 0 otherwise): the sphere, for the exact Hessian.
  Eigen::Vector3d sphere_center = Eigen::Vector3d::Zero();  ///< mm
  double sphere_radius = 0;                                 ///< mm
  double sphere_sense = 1;  ///< +1 the short way round the great circle, -1 the long way
};

/// Second derivatives of a cylinder-wrapped segment's length (1/mm), tangent points free:
/// d2l/da2, d2l/db2, d2l/dadb. False (nothing set) for other segments.
bool cylinder_length_hessian(const SegmentGeometry& g, Eigen::Matrix3d& aa, Eigen::Matrix3d& bb,
                             Eigen::Matrix3d& ab);

/// Second derivatives of a sphere-wrapped segment's length (1/mm) at ends a, b (mm), the
/// tangent points free (the great circle's plane turns with a and b): d2l/da2, d2l/db2,
/// d2l/dadb. False (nothing set) for other segments, and where a, b and the centre are
/// nearly collinear (the plane is undefined there).
bool sphere_length_hessian(const SegmentGeometry& g, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b, Eigen::Matrix3d& aa, Eigen::Matrix3d& bb,
                           Eigen::Matrix3d& ab);

/// Straight segment; a zero-length segment pulls nowhere (dir zero).
SegmentGeometry straight_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// Path over a sphere of centre `c`, radius `r` (mm), in the plane of a, b, c. side 0 / +1:
/// the short way (the positive sense about (a - c) x (b - c)), wrapping only when the straight
/// line would cross; -1: the long way round that great circle (it always wraps). An end on
/// the sphere (within surface_tolerance) is its own tangent point, and dir_a / dir_b there
/// point along the arc; an end deeper inside gives the straight segment.
SegmentGeometry sphere_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c, double r, int side = 0, Ends ends = {});

/// Shortest path over an infinite cylinder through `c` along unit `axis`, radius `r` (mm).
/// side 0: the shorter way round; +1 / -1: pass in the positive / negative sense about the
/// axis (right hand) going from a to b, wrapping only when the straight line would cross.
/// Ends on the cylinder and inside it as for sphere_segment.
SegmentGeometry cylinder_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& c, const Eigen::Vector3d& axis, double r,
                                 int side, Ends ends = {});

/// One surface of a segment's wrap list, placed where it is now (anchored surfaces move).
struct Obstacle {
  bool cylinder = false;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< mm
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit, cylinders
  double radius = 0;                                 ///< mm
  int side = 0;                                      ///< as in sphere_segment / cylinder_segment
};

/// The path a -> b over one obstacle (sphere_segment or cylinder_segment).
SegmentGeometry obstacle_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Obstacle& o, Ends ends = {});

/// Shortest path a -> b over `obstacles` in the order given, each touched or not (docs/
/// physics.md, "Several surfaces on one segment"). pieces[i] (same size) gets obstacle i's
/// part: `wrapped`, tangent points, angle, and dir_a / dir_b = unit vectors from its tangent
/// points toward the path's neighbouring points, so the surface's force on the strand is
/// T (dir_a + dir_b). The result is the whole segment: length, end directions, straight parts
/// at a and b, first and last tangent points. One obstacle: exactly obstacle_segment (with
/// the exact-Hessian data of its cylinder or sphere); several: that data only when one
/// obstacle alone is touched (else the Hessian holds the tangent points).
SegmentGeometry wrap_sequence(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              std::span<const Obstacle> obstacles,
                              std::span<SegmentGeometry> pieces);

}  // namespace sinew::geometry
