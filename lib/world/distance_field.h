// Signed distance field over the workspace: a voxel grid of the exact signed
// distance to the scene's primitives, read by trilinear interpolation with its
// analytic gradient. Outside the grid the field falls back to the exact
// distance to the primitives (continuous at the grid boundary up to the
// interpolation error) with a central-difference gradient; distanceBelow() lets a
// caller with a cutoff (CHOMP's obstacle margin) skip that fallback far from every shape.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/geometry.h"
#include "core/option_table.h"

namespace pgb {

struct SdfOptions {
  double resolution_m = 0.02;  ///< voxel edge, m; 0.005..0.05
  /// Region covered by the grid (world frame, m). Empty box: the objects' bounds padded by
  /// padding_m.
  Eigen::AlignedBox3d bounds;
  double padding_m = 0.3;  ///< padding around the objects when bounds is empty, m
  /// resolution_m and padding_m, as the config's `context.sdf` map names them.
  static const OptionTable<SdfOptions>& fields();
  void validate() const;  ///< throws InputError naming the field
};

class DistanceField {
 public:
  DistanceField() = default;
  /// Exact signed distance at every voxel centre: min over the shapes of all objects. A grid
  /// of more than 2^26 voxels is an InputError with key world.collision_objects (no file: the
  /// caller that knows the scene file names it, core/error.h namingFile()).
  static DistanceField build(const std::vector<CollisionObject>& objects,
                             const SdfOptions& options);
  /// The InputError build() would throw for the size of the grid, without building it.
  static void checkSize(const std::vector<CollisionObject>& objects, const SdfOptions& options);
  /// The grid build() would make: bounds() of its field (empty for no shapes).
  static Eigen::AlignedBox3d gridBounds(const std::vector<CollisionObject>& objects,
                                        const SdfOptions& options);
  /// The field of the shapes of both: voxel by voxel the smaller value, which is the field
  /// build() would make of all of them (the minimum over shapes, rounded to float once either
  /// way). The two must be on one grid (built with the same bounds and resolution); a
  /// std::logic_error otherwise.
  static DistanceField minimum(const DistanceField& a, const DistanceField& b);

  /// Interpolated signed distance at p (m); gradient (unit-ish, m/m) when non-null. A field
  /// of no shapes is +infinity everywhere, with a zero gradient.
  double distance(const Vec3& p, Vec3* gradient = nullptr) const;
  /// As distance(), for a caller that needs the value only below `cutoff` (m): outside
  /// the grid, where a lower bound from the shapes' boxes already reaches the cutoff,
  /// returns that bound (>= cutoff, <= the distance) and a zero gradient without the
  /// exact evaluation. Elsewhere identical to distance(p, gradient).
  double distanceBelow(const Vec3& p, double cutoff, Vec3* gradient) const;
  /// Exact signed distance to the primitives (slow path; also the outside-grid fallback).
  /// Shapes whose bounding box is farther than the nearest shape so far are skipped,
  /// which leaves the minimum unchanged.
  double exactDistance(const Vec3& p) const;
  /// A lower bound of exactDistance(p) from the shapes' bounding boxes: -infinity inside
  /// any box, else the distance to the nearest box.
  double boxLowerBound(const Vec3& p) const;

  /// p lies within the grid (between its outermost voxel centres), where distance() is
  /// the trilinear interpolant; outside it is the exact distance.
  bool covers(const Vec3& p) const { return insideGrid(gridCoordinates(p)); }
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  double resolution() const { return res_; }
  Eigen::Vector3i size() const { return n_; }
  size_t bytes() const { return values_.size() * sizeof(float); }

 private:
  double voxel(int i, int j, int k) const;
  /// Grid coordinates of p: voxel centre (i, j, k) sits at (i, j, k).
  Vec3 gridCoordinates(const Vec3& p) const { return (p - bounds_.min()) * inv_res_; }
  bool insideGrid(const Vec3& g) const {
    return n_.x() > 0 && g.x() >= 0.0 && g.y() >= 0.0 && g.z() >= 0.0 && g.x() <= n_.x() - 1 &&
           g.y() <= n_.y() - 1 && g.z() <= n_.z() - 1;
  }
  /// distance() with p's grid coordinates g already computed.
  double distanceAt(const Vec3& p, const Vec3& g, Vec3* gradient) const;
  std::vector<Shape> shapes_;
  std::vector<Eigen::AlignedBox3d> shape_boxes_;  ///< world-aligned box of each shape, padded
  Eigen::AlignedBox3d bounds_;                    ///< bounds_.min() is the centre of voxel (0,0,0)
  double res_ = 0.02;
  double inv_res_ = 50.0;
  Eigen::Vector3i n_ = Eigen::Vector3i::Zero();
  std::vector<float> values_;
};

}  // namespace pgb
