#include "core/mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pgb {

using Eigen::Vector3d;

std::shared_ptr<const TriangleMesh> TriangleMesh::make(std::vector<Vector3d> vertices,
                                                       std::vector<std::array<int, 3>> triangles) {
  if (triangles.empty()) throw InvalidMesh("a mesh needs at least one triangle, it has none");
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite()) {
      throw InvalidMesh("vertex " + std::to_string(i) + " has a coordinate that is not finite");
    }
  }
  const long long n = static_cast<long long>(vertices.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    for (int v : tri) {
      if (v < 0 || v >= n) {
        throw InvalidMesh("triangle " + std::to_string(t) + " names vertex " + std::to_string(v) +
                          ", not one of the " + std::to_string(n) + " vertices");
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      throw InvalidMesh("triangle " + std::to_string(t) + " names one vertex twice");
    }
  }
  auto m = std::make_shared<TriangleMesh>();
  m->vertices = std::move(vertices);
  m->triangles = std::move(triangles);
  for (const auto& tri : m->triangles)
    for (int v : tri) m->box.extend(m->vertices[static_cast<std::size_t>(v)]);
  // Closed: every undirected edge used by exactly two triangles.
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * m->triangles.size());
  for (const auto& tri : m->triangles) {
    for (int e = 0; e < 3; ++e) {
      const auto a = static_cast<std::uint64_t>(tri[static_cast<std::size_t>(e)]);
      const auto b = static_cast<std::uint64_t>(tri[static_cast<std::size_t>((e + 1) % 3)]);
      edges.push_back(std::min(a, b) << 32 | std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  bool closed = true;
  for (std::size_t i = 0; i < edges.size() && closed;) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    closed = j - i == 2;
    i = j;
  }
  m->closed = closed;
  return m;
}

namespace {

Vector3d closestOnSegment(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (!(len2 > 0.0)) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

}  // namespace

Vector3d closestPointOnTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                                const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 && (d4 - d3) + (d5 - d6) > 0.0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double sum = va + vb + vc;
  if (sum > 0.0 && std::isfinite(sum)) {
    const double v = vb / sum, w = vc / sum;
    return a + v * ab + w * ac;
  }
  // A triangle of no area: the nearest of its sides.
  const Vector3d candidates[3] = {closestOnSegment(p, a, b), closestOnSegment(p, b, c),
                                  closestOnSegment(p, c, a)};
  const Vector3d* best = &candidates[0];
  for (const Vector3d& q : candidates)
    if ((q - p).squaredNorm() < (*best - p).squaredNorm()) best = &q;
  return *best;
}

double unsignedDistance(const TriangleMesh& m, const Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) {
    const Vector3d& a = m.vertices[static_cast<std::size_t>(t[0])];
    const Vector3d& b = m.vertices[static_cast<std::size_t>(t[1])];
    const Vector3d& c = m.vertices[static_cast<std::size_t>(t[2])];
    best = std::min(best, (closestPointOnTriangle(p, a, b, c) - p).squaredNorm());
  }
  return std::sqrt(best);
}

double windingNumber(const TriangleMesh& m, const Vector3d& p) {
  double sum = 0.0;
  for (const auto& t : m.triangles) {
    const Vector3d a = m.vertices[static_cast<std::size_t>(t[0])] - p;
    const Vector3d b = m.vertices[static_cast<std::size_t>(t[1])] - p;
    const Vector3d c = m.vertices[static_cast<std::size_t>(t[2])] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    sum += 2.0 * std::atan2(det, den);
  }
  return sum / (4.0 * M_PI);
}

bool insideMesh(const TriangleMesh& m, const Vector3d& p) {
  return m.closed && m.box.contains(p) && std::abs(windingNumber(m, p)) > 0.5;
}

double meshSignedDistance(const TriangleMesh& m, const Vector3d& p) {
  const double d = unsignedDistance(m, p);
  if (!m.closed) return d - 0.5 * kOpenMeshThickness;
  return insideMesh(m, p) ? -d : d;
}

}  // namespace pgb
