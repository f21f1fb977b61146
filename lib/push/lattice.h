// The (x, y, theta) pushing lattice: lattice-aligned headings and motion primitives.
//
// Headings are the directions of small integer vectors (for 16: (1,0), (2,1), (1,1),
// (1,2), (0,1), ... as in SBPL), so a straight move along a heading ends exactly on a
// cell. They are closed under 90-degree rotation and reflection, which makes the four
// pushed sides rotations of one primitive set and every primitive reversible.
//
// Primitives are defined in the *motion* frame: motion heading m is the direction the
// object's centre travels. Pushing side s from object heading k moves along
// m = k + s K/4. Per motion heading and turning radius R:
//  * Straight: one step of heading m's integer vector; length h |v|.
//  * Left: straight L1 along m, arc of radius exactly R from m to m+1, straight L2 along
//    m+1, with L1, L2 >= 0 chosen (shortest) so that it ends exactly on a cell centre.
//  * Right from m: the exact reversal of the left turn from m + K/2 - 1, so that reversing
//    a push (pushing on the opposite side) retraces the same object poses.
// Only the K/4 left turns of the first quadrant are searched; the rest are rotations.
// Cost = exact length of the centre's path (floating point).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace pgb {

enum class PrimitiveKind : int { Straight = 0, Left = 1, Right = 2 };
constexpr int kNumPrimitives = 3;
const char* toString(PrimitiveKind k);

struct Primitive {
  int di = 0, dj = 0;  ///< end cell minus start cell
  int dk = 0;          ///< heading change in lattice steps (0, +1, -1)
  double length_m = 0.0;
  /// Evenly spaced samples (x, y, motion heading) of the path relative to the start cell
  /// centre, both end points included; spacing <= the requested sample spacing.
  std::vector<Eigen::Vector3d> samples;
};

class Lattice {
 public:
  /// radius_m[0] for the +-x sides, radius_m[1] for the +-y sides.
  Lattice(double resolution_m, int num_headings, std::array<double, 2> radius_m,
          double sample_spacing_m);

  int numHeadings() const { return num_headings_; }
  double resolution() const { return resolution_m_; }
  /// Heading angle of index k, in [0, 2 pi), increasing with k.
  double angle(int k) const { return angle_[wrap(k)]; }
  const Eigen::Vector2i& step(int k) const { return step_[wrap(k)]; }
  int wrap(int k) const { return ((k % num_headings_) + num_headings_) % num_headings_; }
  /// Motion heading of side s (0..3) at object heading k.
  int motionHeading(int k, int side) const { return wrap(k + side * num_headings_ / 4); }
  /// The primitive side s executes from object heading k.
  const Primitive& primitive(int k, int side, PrimitiveKind p) const {
    return prims_[side % 2][motionHeading(k, side) * kNumPrimitives + static_cast<int>(p)];
  }
  double radius(int side) const { return radius_m_[side % 2]; }
  /// Shortest primitive length (bounds the bucket width of the search).
  double minLength() const;

 private:
  double resolution_m_;
  int num_headings_;
  std::array<double, 2> radius_m_;
  std::vector<double> angle_;
  std::vector<Eigen::Vector2i> step_;
  std::array<std::vector<Primitive>, 2> prims_;
};

/// The K lattice heading vectors (K a multiple of 8), counter-clockwise from (1, 0).
std::vector<Eigen::Vector2i> latticeHeadingVectors(int num_headings);

}  // namespace pgb
