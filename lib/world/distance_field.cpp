#include "world/distance_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unsupported/Eigen/BVH>

#include "core/error.h"
#include "core/mesh.h"

namespace pgb {
namespace {

// Largest grid accepted (4 bytes per voxel: 256 MiB); beyond this a typo in the
// bounds or the resolution is far more likely than a real need.
constexpr long long kMaxVoxels = 1LL << 26;
// Voxels per brick edge for the build's culling (see build()).
constexpr int kBrick = 4;
// Step of the central-difference gradient of the outside-grid fallback, m.
constexpr double kFallbackStep = 1e-5;
// Growth of each shape's bounding box before it bounds the distance from below, m.
constexpr double kBoxSlack = 1e-9;

[[noreturn]] void fail(const std::string& field, double value, const std::string& rule) {
  std::ostringstream os;
  os << "SdfOptions." << field << ": " << rule << ", got " << value;
  throw InputError(os.str());
}

// World-aligned box containing the shape (parent frame).
Eigen::AlignedBox3d shapeBounds(const Shape& s) {
  const Mat3 R = s.pose.linear();
  Vec3 half = Vec3::Zero();
  switch (s.type) {
    case Shape::Type::Box:
      half = R.cwiseAbs() * (0.5 * s.box_size);
      break;
    case Shape::Type::Sphere:
      half = Vec3::Constant(s.radius);
      break;
    case Shape::Type::Cylinder: {
      // Disc of radius r about axis a extends r*sqrt(1 - a_i^2) along axis i.
      const Vec3 a = R.col(2);
      for (int i = 0; i < 3; ++i)
        half[i] = std::abs(a[i]) * 0.5 * s.height +
                  s.radius * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
      break;
    }
    case Shape::Type::Mesh: {
      // The world-aligned box of the mesh's own box, turned and placed.
      const Vec3 centre = s.pose * s.mesh->box.center();
      half = R.cwiseAbs() * (0.5 * s.mesh->box.sizes());
      return Eigen::AlignedBox3d(centre - half, centre + half);
    }
  }
  const Vec3 c = s.pose.translation();
  return Eigen::AlignedBox3d(c - half, c + half);
}

// A shape prepared for many queries: the inverse pose is computed once, and the
// formulas are those of core's signedDistance(), inlined here so that the build's
// inner loop does not invert the pose per voxel.
struct Prepared {
  Shape::Type type;
  Mat3 R_inv;
  Vec3 t_inv;
  Vec3 half;  // box half extents; for a cylinder (radius, half height, -)
  double radius;

  explicit Prepared(const Shape& s)
      : type(s.type),
        R_inv(s.pose.linear().transpose()),
        t_inv(-(R_inv * s.pose.translation())),
        half(s.type == Shape::Type::Box ? Vec3(0.5 * s.box_size)
                                        : Vec3(s.radius, 0.5 * s.height, 0.0)),
        radius(s.radius) {}

  double distance(const Vec3& p_parent) const {
    const Vec3 p = R_inv * p_parent + t_inv;
    switch (type) {
      case Shape::Type::Box: {
        const Vec3 q = p.cwiseAbs() - half;
        return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
      }
      case Shape::Type::Sphere:
        return p.norm() - radius;
      case Shape::Type::Cylinder: {
        const double dr = std::hypot(p.x(), p.y()) - half.x();
        const double dz = std::abs(p.z()) - half.y();
        return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
      }
      case Shape::Type::Mesh:
        break;  // meshes are sampled by their triangles (MeshField)
    }
    return 0.0;
  }
};

// One mesh's triangles in the world frame, each a source of its (unsigned) distance.
struct TriangleSource {
  std::vector<Vec3> vertices;
  const std::vector<std::array<int, 3>>& triangles;
  double distance(int t, const Vec3& p) const {
    const auto& tri = triangles[static_cast<std::size_t>(t)];
    return (closestPointOnTriangle(p, vertices[static_cast<std::size_t>(tri[0])],
                                   vertices[static_cast<std::size_t>(tri[1])],
                                   vertices[static_cast<std::size_t>(tri[2])]) -
            p)
        .norm();
  }
};

}  // namespace

const OptionTable<SdfOptions>& SdfOptions::fields() {
  static const OptionTable<SdfOptions> table = {
      {"resolution_m", &SdfOptions::resolution_m, "m", 0.005, 0.05, false, false,
       "voxel edge of the distance fields"},
      {"padding_m", &SdfOptions::padding_m, "m", 0, std::numeric_limits<double>::infinity(), false,
       false, "padding of the grid around the objects"}};
  return table;
}

void SdfOptions::validate() const {
  validateFields(*this, fields(), "context.sdf");
  if (!bounds.isEmpty()) {
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(bounds.min()[i]) || !std::isfinite(bounds.max()[i]))
        fail("bounds", bounds.min()[i], "expected finite corners");
    }
  }
}

namespace {

// The voxels per axis of a grid over `box` at the options' resolution, at least 2 each; an
// InputError when there are more than kMaxVoxels in all.
Eigen::Vector3i gridSize(const Eigen::AlignedBox3d& box, const SdfOptions& options) {
  const double inv_res = 1.0 / options.resolution_m;
  Eigen::Vector3i n;
  long long total = 1;
  double voxels = 1.0;  // of the whole grid, not cut short, for the message
  for (int i = 0; i < 3; ++i) {
    const double cells = std::ceil(box.sizes()[i] * inv_res - 1e-9);
    n[i] = std::max(2, static_cast<int>(std::min(cells, 1e9)) + 1);
    voxels *= std::max(2.0, cells + 1.0);
    if (total <= kMaxVoxels) total *= n[i];
  }
  if (total <= kMaxVoxels) return n;
  std::ostringstream os;
  os << "expected objects whose distance field has at most " << kMaxVoxels
     << " voxels, got a bounding box of " << box.sizes().x() << " x " << box.sizes().y() << " x "
     << box.sizes().z() << " m";
  if (options.bounds.isEmpty()) os << " (padding " << options.padding_m << " m included)";
  os << ", " << voxels << " voxels at SdfOptions.resolution_m " << options.resolution_m
     << " (an object too large or too far away?)";
  // The key of the scene section these objects come from; the caller adds the file.
  throw InputError(SourceLocation{"", 0, 0, "world.collision_objects"}, os.str());
}

// The region of the grid: the options' bounds, else the shapes' bounds padded (empty for no
// shapes).
Eigen::AlignedBox3d gridBox(const std::vector<Shape>& shapes, const SdfOptions& options) {
  Eigen::AlignedBox3d box = options.bounds;
  if (!box.isEmpty()) return box;
  for (const auto& s : shapes) box.extend(shapeBounds(s));
  if (box.isEmpty()) return box;
  box.min().array() -= options.padding_m;
  box.max().array() += options.padding_m;
  return box;
}

// The voxels [lo, hi) of a grid of n voxels from `origin` at `res`, from the shapes that can be
// nearest anywhere in them, found by halving the region until it is at most a brick of kBrick^3
// voxels. Each shape's signed distance d_s is 1-Lipschitz, so within a region of centre c and
// half diagonal h it lies in [d_s(c) - h, d_s(c) + h]. With U = min_s d_s(c) + h over the
// region's candidates, a shape whose lower bound d_s(c) - h >= U can never be the minimum
// anywhere in it (nor in a part of it): dropping it leaves every voxel value exactly the min over
// all shapes. A region's candidates are its parent's that survive this test, so the work per
// region is its parent's candidates, and shapes far from a region are never looked at again.
class BrickSampler {
 public:
  BrickSampler(const std::vector<Prepared>& prims, const Eigen::Vector3i& n, const Vec3& origin,
               double res, std::vector<float>& values)
      : prims_(prims), n_(n), origin_(origin), res_(res), values_(values) {}

  void sample(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
              const std::vector<int>& parent) {
    const Vec3 span = (hi - lo - Eigen::Vector3i::Ones()).cast<double>() * res_;
    const Vec3 centre = origin_ + lo.cast<double>() * res_ + 0.5 * span;
    const double half_diag = 0.5 * span.norm();
    std::vector<double> centre_dist(parent.size());
    double upper = kInf;
    for (size_t k = 0; k < parent.size(); ++k) {
      centre_dist[k] = prims_[static_cast<size_t>(parent[k])].distance(centre);
      upper = std::min(upper, centre_dist[k] + half_diag);
    }
    std::vector<int> candidates;
    for (size_t k = 0; k < parent.size(); ++k)
      if (centre_dist[k] - half_diag < upper) candidates.push_back(parent[k]);
    const Eigen::Vector3i size = hi - lo;
    if ((size.array() <= kBrick).all()) return fill(lo, hi, candidates);
    // Halve every axis longer than a brick, at a multiple of the brick.
    std::array<std::array<int, 3>, 3> cuts{};  // per axis: lo, middle, hi
    std::array<int, 3> parts{};
    for (int a = 0; a < 3; ++a) {
      const int bricks = (size[a] + kBrick - 1) / kBrick;
      parts[static_cast<size_t>(a)] = bricks > 1 ? 2 : 1;
      cuts[static_cast<size_t>(a)] = {lo[a], lo[a] + (bricks / 2) * kBrick, hi[a]};
    }
    for (int i = 0; i < parts[0]; ++i)
      for (int j = 0; j < parts[1]; ++j)
        for (int k = 0; k < parts[2]; ++k) {
          const auto part = [&](int a, int w) {
            const auto& c = cuts[static_cast<size_t>(a)];
            return parts[static_cast<size_t>(a)] == 1
                       ? std::make_pair(c[0], c[2])
                       : std::make_pair(c[static_cast<size_t>(w)], c[static_cast<size_t>(w + 1)]);
          };
          const auto [x0, x1] = part(0, i);
          const auto [y0, y1] = part(1, j);
          const auto [z0, z1] = part(2, k);
          sample(Eigen::Vector3i(x0, y0, z0), Eigen::Vector3i(x1, y1, z1), candidates);
        }
  }

 private:
  void fill(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
            const std::vector<int>& candidates) {
    for (int k = lo.z(); k < hi.z(); ++k) {
      for (int j = lo.y(); j < hi.y(); ++j) {
        const size_t row = static_cast<size_t>(n_.x()) *
                           (static_cast<size_t>(j) + static_cast<size_t>(n_.y()) * k);
        for (int i = lo.x(); i < hi.x(); ++i) {
          const Vec3 p = origin_ + Vec3(i, j, k) * res_;
          double d = kInf;
          for (int s : candidates) d = std::min(d, prims_[static_cast<size_t>(s)].distance(p));
          values_[row + static_cast<size_t>(i)] = static_cast<float>(d);
        }
      }
    }
  }

  const std::vector<Prepared>& prims_;
  const Eigen::Vector3i n_;
  const Vec3 origin_;
  const double res_;
  std::vector<float>& values_;
};

// The voxels inside a closed mesh, over the voxels of its bounding box (empty when the box
// misses the grid).
struct InsideMask {
  Eigen::AlignedBox3i box;  // voxel indices, both corners included; empty by default
  std::vector<char> mask;
  std::size_t index(int i, int j, int k) const {
    const Eigen::Vector3i m = box.sizes() + Eigen::Vector3i::Ones();
    const Eigen::Vector3i d = Eigen::Vector3i(i, j, k) - box.min();
    return static_cast<std::size_t>(d.x()) +
           static_cast<std::size_t>(m.x()) *
               (static_cast<std::size_t>(d.y()) +
                static_cast<std::size_t>(m.y()) * static_cast<std::size_t>(d.z()));
  }
  bool inside(int i, int j, int k) const {
    return box.contains(Eigen::Vector3i(i, j, k)) && mask[index(i, j, k)] != 0;
  }
};

// A closed mesh's voxels inside it: along each grid row (the line through
// its voxel centres along x) the crossings with the triangles, found through 2-D bins over
// (y, z), mark where the row is inside (odd crossings to the left). The row is moved off the
// voxel centres by a few millionths of a voxel so that it passes through no edge or vertex of
// the mesh; a row whose crossings still do not pair up is classified voxel by voxel by the
// winding number instead.
InsideMask markInside(const TriangleSource& src, const TriangleMesh& mesh, const Iso3& pose,
                      const Eigen::Vector3i& n, const Vec3& origin, double res) {
  InsideMask out;
  Eigen::AlignedBox3d box;
  for (const Vec3& v : src.vertices) box.extend(v);
  const auto first = [&](int a) {
    return std::max(0, static_cast<int>(std::ceil((box.min()[a] - origin[a]) / res)));
  };
  const auto last = [&](int a) {
    return std::min(n[a] - 1, static_cast<int>(std::floor((box.max()[a] - origin[a]) / res)));
  };
  const int i0 = first(0), i1 = last(0), j0 = first(1), j1 = last(1), k0 = first(2), k1 = last(2);
  if (i0 > i1 || j0 > j1 || k0 > k1) return out;
  out.box = Eigen::AlignedBox3i(Eigen::Vector3i(i0, j0, k0), Eigen::Vector3i(i1, j1, k1));
  const int nj = j1 - j0 + 1, nk = k1 - k0 + 1;
  out.mask.assign(static_cast<std::size_t>(i1 - i0 + 1) * static_cast<std::size_t>(nj) *
                      static_cast<std::size_t>(nk),
                  0);
  std::vector<std::vector<int>> bins(static_cast<std::size_t>(nj) * static_cast<std::size_t>(nk));
  for (std::size_t t = 0; t < src.triangles.size(); ++t) {
    Eigen::AlignedBox3d tb;
    for (int v : src.triangles[t]) tb.extend(src.vertices[static_cast<std::size_t>(v)]);
    const int ja = std::max(j0, static_cast<int>(std::floor((tb.min().y() - origin.y()) / res)));
    const int jb = std::min(j1, static_cast<int>(std::ceil((tb.max().y() - origin.y()) / res)));
    const int ka = std::max(k0, static_cast<int>(std::floor((tb.min().z() - origin.z()) / res)));
    const int kb = std::min(k1, static_cast<int>(std::ceil((tb.max().z() - origin.z()) / res)));
    for (int k = ka; k <= kb; ++k)
      for (int j = ja; j <= jb; ++j)
        bins[static_cast<std::size_t>(j - j0) + static_cast<std::size_t>(nj) * (k - k0)].push_back(
            static_cast<int>(t));
  }
  const Iso3 local = pose.inverse();
  const double dy = 1.37e-6 * res, dz = 2.71e-6 * res;
  std::vector<double> xs;
  for (int k = k0; k <= k1; ++k) {
    for (int j = j0; j <= j1; ++j) {
      const double y = origin.y() + j * res + dy, z = origin.z() + k * res + dz;
      xs.clear();
      for (int t :
           bins[static_cast<std::size_t>(j - j0) + static_cast<std::size_t>(nj) * (k - k0)]) {
        const auto& tri = src.triangles[static_cast<std::size_t>(t)];
        const Vec3& a = src.vertices[static_cast<std::size_t>(tri[0])];
        const Vec3& b = src.vertices[static_cast<std::size_t>(tri[1])];
        const Vec3& c = src.vertices[static_cast<std::size_t>(tri[2])];
        const double v0y = b.y() - a.y(), v0z = b.z() - a.z();
        const double v1y = c.y() - a.y(), v1z = c.z() - a.z();
        const double v2y = y - a.y(), v2z = z - a.z();
        const double d = v0y * v1z - v1y * v0z;
        if (d == 0.0) continue;  // edge-on to the row
        const double wb = (v2y * v1z - v1y * v2z) / d;
        const double wc = (v0y * v2z - v2y * v0z) / d;
        const double wa = 1.0 - wb - wc;
        if (wa < 0.0 || wb < 0.0 || wc < 0.0) continue;
        xs.push_back(wa * a.x() + wb * b.x() + wc * c.x());
      }
      if (xs.size() % 2 != 0) {
        for (int i = i0; i <= i1; ++i) {
          const Vec3 p = origin + Vec3(i, j, k) * res;
          if (insideMesh(mesh, local * p)) out.mask[out.index(i, j, k)] = 1;
        }
        continue;
      }
      std::sort(xs.begin(), xs.end());
      std::size_t left = 0;  // crossings left of voxel i
      for (int i = i0; i <= i1; ++i) {
        const double x = origin.x() + i * res;
        while (left < xs.size() && xs[left] < x) ++left;
        if (left % 2 == 1) out.mask[out.index(i, j, k)] = 1;
      }
    }
  }
  return out;
}

// The nearest triangle to p among those nearer than `best` (Eigen's BVMinimize over a KdBVH of
// the triangles' boxes: a box no nearer than the best so far is not entered).
struct NearestTriangle {
  using Scalar = double;
  const TriangleSource& src;
  const std::vector<Eigen::AlignedBox3d>& boxes;
  Vec3 p;
  double best;
  int best_t;
  double minimumOnVolume(const Eigen::AlignedBox3d& b) const {
    const double d = b.exteriorDistance(p);
    return d < best ? d : kInf;  // kInf: not entered
  }
  double minimumOnObject(int t) {
    if (boxes[static_cast<std::size_t>(t)].exteriorDistance(p) >= best) return kInf;
    const double d = src.distance(t, p);
    if (d < best) {
      best = d;
      best_t = t;
    }
    return d;
  }
};

// One mesh into the field: at every voxel the minimum of its value and the mesh's signed
// distance (the exact distance to the nearest triangle, negative inside a closed mesh, less half
// the shell's thickness for an open one). A voxel outside the mesh asks only for triangles
// nearer than its value (plus the half thickness), so voxels near other shapes cost a box
// test; along a row, the previous voxel's nearest triangle starts the search.
void addMesh(const Shape& s, const Eigen::Vector3i& n, const Vec3& origin, double res,
             std::vector<float>& values) {
  const TriangleMesh& mesh = *s.mesh;
  TriangleSource src{{}, mesh.triangles};
  src.vertices.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) src.vertices.push_back(s.pose * v);
  std::vector<Eigen::AlignedBox3d> boxes(mesh.triangles.size());
  std::vector<int> ids(mesh.triangles.size());
  for (std::size_t t = 0; t < boxes.size(); ++t) {
    for (int v : mesh.triangles[t]) boxes[t].extend(src.vertices[static_cast<std::size_t>(v)]);
    ids[t] = static_cast<int>(t);
  }
  const Eigen::KdBVH<double, 3, int> tree(ids.begin(), ids.end(), boxes.begin(), boxes.end());
  const InsideMask inside =
      mesh.closed ? markInside(src, mesh, s.pose, n, origin, res) : InsideMask{};
  const double half_shell = mesh.closed ? 0.0 : 0.5 * kOpenMeshThickness;
  for (int k = 0; k < n.z(); ++k) {
    for (int j = 0; j < n.y(); ++j) {
      const std::size_t row = static_cast<std::size_t>(n.x()) *
                              (static_cast<std::size_t>(j) + static_cast<std::size_t>(n.y()) * k);
      int previous = 0;
      for (int i = 0; i < n.x(); ++i) {
        const std::size_t v = row + static_cast<std::size_t>(i);
        const bool in = inside.inside(i, j, k);
        const double bound = in ? kInf : static_cast<double>(values[v]) + half_shell;
        if (!(bound > 0.0)) continue;
        NearestTriangle q{src, boxes, origin + Vec3(i, j, k) * res, bound, -1};
        q.minimumOnObject(previous);
        Eigen::BVMinimize(tree, q);
        if (q.best_t < 0) continue;
        previous = q.best_t;
        const double d = in ? -q.best : q.best - half_shell;
        values[v] = std::min(values[v], static_cast<float>(d));
      }
    }
  }
}

}  // namespace

void DistanceField::checkSize(const std::vector<CollisionObject>& objects,
                              const SdfOptions& options) {
  options.validate();
  std::vector<Shape> shapes;
  for (const auto& o : objects) shapes.insert(shapes.end(), o.shapes.begin(), o.shapes.end());
  const Eigen::AlignedBox3d box = gridBox(shapes, options);
  if (!box.isEmpty()) gridSize(box, options);
}

Eigen::AlignedBox3d DistanceField::gridBounds(const std::vector<CollisionObject>& objects,
                                              const SdfOptions& options) {
  options.validate();
  std::vector<Shape> shapes;
  for (const auto& o : objects) shapes.insert(shapes.end(), o.shapes.begin(), o.shapes.end());
  const Eigen::AlignedBox3d box = gridBox(shapes, options);
  if (box.isEmpty()) return box;
  const Eigen::Vector3i n = gridSize(box, options);
  return Eigen::AlignedBox3d(
      box.min(), box.min() + (n - Eigen::Vector3i::Ones()).cast<double>() * options.resolution_m);
}

DistanceField DistanceField::minimum(const DistanceField& a, const DistanceField& b) {
  const bool same_bounds = a.bounds_.isEmpty() == b.bounds_.isEmpty() &&
                           (a.bounds_.isEmpty() || (a.bounds_.min() == b.bounds_.min() &&
                                                    a.bounds_.max() == b.bounds_.max()));
  if (a.n_ != b.n_ || a.res_ != b.res_ || !same_bounds)
    throw std::logic_error("DistanceField::minimum: the fields are not on one grid");
  DistanceField f = a;
  f.shapes_.insert(f.shapes_.end(), b.shapes_.begin(), b.shapes_.end());
  f.shape_boxes_.insert(f.shape_boxes_.end(), b.shape_boxes_.begin(), b.shape_boxes_.end());
  for (size_t i = 0; i < f.values_.size(); ++i) f.values_[i] = std::min(f.values_[i], b.values_[i]);
  return f;
}

DistanceField DistanceField::build(const std::vector<CollisionObject>& objects,
                                   const SdfOptions& options) {
  options.validate();
  DistanceField f;
  f.res_ = options.resolution_m;
  f.inv_res_ = 1.0 / options.resolution_m;
  for (const auto& o : objects)
    for (const auto& s : o.shapes) {
      f.shapes_.push_back(s);
      // Padded so that rounding in the box can never make its bound exceed the distance.
      Eigen::AlignedBox3d b = shapeBounds(s);
      b.min().array() -= kBoxSlack;
      b.max().array() += kBoxSlack;
      f.shape_boxes_.push_back(b);
    }

  const Eigen::AlignedBox3d box = gridBox(f.shapes_, options);
  if (box.isEmpty()) return f;  // nothing to sample: every query takes the exact path
  f.n_ = gridSize(box, options);
  f.bounds_ = Eigen::AlignedBox3d(
      box.min(), box.min() + (f.n_ - Eigen::Vector3i::Ones()).cast<double>() * f.res_);
  f.values_.assign(
      static_cast<size_t>(f.n_.x()) * static_cast<size_t>(f.n_.y()) * static_cast<size_t>(f.n_.z()),
      static_cast<float>(kInf));
  if (f.shapes_.empty()) return f;
  // Exact culling over halved regions down to bricks of kBrick^3 voxels (BrickSampler); each
  // mesh then by its triangles (addMesh), into the voxelwise minimum.
  std::vector<Prepared> prims;
  std::vector<const Shape*> meshes;
  for (const auto& s : f.shapes_) {
    if (s.type == Shape::Type::Mesh) {
      meshes.push_back(&s);
    } else {
      prims.emplace_back(s);
    }
  }
  if (!prims.empty()) {
    std::vector<int> all(prims.size());
    for (size_t s = 0; s < prims.size(); ++s) all[s] = static_cast<int>(s);
    BrickSampler(prims, f.n_, f.bounds_.min(), f.res_, f.values_)
        .sample(Eigen::Vector3i::Zero(), f.n_, all);
  }
  for (const Shape* s : meshes) addMesh(*s, f.n_, f.bounds_.min(), f.res_, f.values_);
  return f;
}

double DistanceField::voxel(int i, int j, int k) const {
  return values_[static_cast<size_t>(i) +
                 static_cast<size_t>(n_.x()) *
                     (static_cast<size_t>(j) + static_cast<size_t>(n_.y()) * k)];
}

double DistanceField::exactDistance(const Vec3& p) const {
  double d = kInf;
  for (size_t s = 0; s < shapes_.size(); ++s) {
    // Outside its box a shape is at least the box's distance away (a shape's signed
    // distance is then positive); such a shape cannot lower d. Inside, always evaluate.
    const Eigen::AlignedBox3d& b = shape_boxes_[s];
    if (!b.contains(p) && b.exteriorDistance(p) >= d) continue;
    d = std::min(d, signedDistance(shapes_[s], p));
  }
  return d;
}

double DistanceField::boxLowerBound(const Vec3& p) const {
  double lb = kInf;
  for (const Eigen::AlignedBox3d& b : shape_boxes_) {
    if (b.contains(p)) return -kInf;
    lb = std::min(lb, b.exteriorDistance(p));
  }
  return lb;
}

double DistanceField::distanceBelow(const Vec3& p, double cutoff, Vec3* gradient) const {
  const Vec3 g = gridCoordinates(p);
  if (!insideGrid(g)) {
    const double lb = boxLowerBound(p);
    if (lb >= cutoff) {
      if (gradient) gradient->setZero();
      return lb;
    }
  }
  return distanceAt(p, g, gradient);
}

double DistanceField::distance(const Vec3& p, Vec3* gradient) const {
  return distanceAt(p, gridCoordinates(p), gradient);
}

double DistanceField::distanceAt(const Vec3& p, const Vec3& g, Vec3* gradient) const {
  if (shapes_.empty()) {  // nothing to be near: infinitely far, no direction
    if (gradient) gradient->setZero();
    return kInf;
  }
  if (!insideGrid(g)) {
    const double d = exactDistance(p);
    if (gradient) {
      if (!std::isfinite(d)) {
        gradient->setZero();  // empty scene (or a NaN query): no direction to report
      } else {
        for (int a = 0; a < 3; ++a) {
          Vec3 e = Vec3::Zero();
          e[a] = kFallbackStep;
          (*gradient)[a] = (exactDistance(p + e) - exactDistance(p - e)) / (2 * kFallbackStep);
        }
      }
    }
    return d;
  }
  // The cell's lower corner, clamped so that the far face of the grid still has a cell.
  const int i = std::min(static_cast<int>(g.x()), n_.x() - 2);
  const int j = std::min(static_cast<int>(g.y()), n_.y() - 2);
  const int k = std::min(static_cast<int>(g.z()), n_.z() - 2);
  const double tx = g.x() - i, ty = g.y() - j, tz = g.z() - k;

  const size_t sx = 1, sy = static_cast<size_t>(n_.x());
  const size_t sz = sy * static_cast<size_t>(n_.y());
  const float* c = values_.data() + static_cast<size_t>(i) + sy * static_cast<size_t>(j) +
                   sz * static_cast<size_t>(k);
  const double c000 = c[0], c100 = c[sx], c010 = c[sy], c110 = c[sy + sx];
  const double c001 = c[sz], c101 = c[sz + sx], c011 = c[sz + sy], c111 = c[sz + sy + sx];

  // Interpolate along x, then y, then z; the gradient is the exact derivative of
  // this interpolant (continuous in the value, piecewise across cell faces).
  const double c00 = c000 + tx * (c100 - c000), c10 = c010 + tx * (c110 - c010);
  const double c01 = c001 + tx * (c101 - c001), c11 = c011 + tx * (c111 - c011);
  const double c0 = c00 + ty * (c10 - c00), c1 = c01 + ty * (c11 - c01);
  if (gradient) {
    const double dx0 = (c100 - c000) + ty * ((c110 - c010) - (c100 - c000));
    const double dx1 = (c101 - c001) + ty * ((c111 - c011) - (c101 - c001));
    const double dy0 = c10 - c00, dy1 = c11 - c01;
    *gradient = Vec3(dx0 + tz * (dx1 - dx0), dy0 + tz * (dy1 - dy0), c1 - c0) * inv_res_;
  }
  return c0 + tz * (c1 - c0);
}

}  // namespace pgb
