#include "chomp/obstacle_cost.h"

#include <algorithm>

#include "chomp/penalty.h"

// The steps of evaluate() are inlined into it: called once per sphere and waypoint, a call
// each would cost a fifth of an iteration.
#define PGB_HOT_INLINE [[gnu::always_inline]] inline

namespace pgb {

namespace {
// The trilinear interpolant of a distance's samples is sqrt(3)-Lipschitz (evaluate()).
constexpr double kLipschitz = 1.7320508075688772;
// slope_ and mid_slope_: the gradient there has a coefficient that is not zero (kNonzero),
// or one above Eigen's isZero() precision (kSlope: what makes a segment active).
constexpr char kNonzero = 1, kSlope = 2;
// active_: the segment has a term with a slope (kActive: its ends' rows get a gradient),
// or adds anything at all to them (kUsed: its length and charge are stored).
constexpr char kActive = 1, kUsed = 2;
char slopeFlags(const Vec3& g) {
  return static_cast<char>(((g.array() != 0.0).any() ? kNonzero : 0) | (g.isZero() ? 0 : kSlope));
}
// Per step, against rounding in the sums of the second bound.
constexpr double kRound = 1e-9;
// Faces of the grid a straight line between two points crosses, at most.
double crossings(bool in_a, bool in_b) { return in_a && in_b ? 0.0 : (in_a || in_b ? 1.0 : 2.0); }
}  // namespace

ObstacleCost::ObstacleCost(const RobotModel& model, const std::vector<BodySphere>& spheres,
                           ObstacleTermConfig config, int n_points)
    : model_(model), spheres_(spheres), cfg_(std::move(config)), n_(n_points) {
  reserve(n_points);
  bound_.assign(spheres.size(), 0.0);
  inside_.assign(spheres.size(), 0);
  force_.assign(static_cast<size_t>(model.dof()) + 1, Vec3::Zero());
  moment_.assign(static_cast<size_t>(model.dof()) + 1, Vec3::Zero());
  J_.resize(3, model.dof());
  cfg_.is_object.resize(spheres.size(), 0);
  for (size_t u = cfg_.support_radius.size(); u < spheres.size(); ++u)
    cfg_.support_radius.push_back(spheres[u].radius);
  key_.assign(spheres.size(), 0.0);
  // The moving spheres of each frame move rigidly: one group per frame, centred on the
  // mean of its members' centres.
  group_of_.assign(spheres.size(), -1);
  rho_.assign(spheres.size(), 0.0);
  std::vector<int> frame_group(static_cast<size_t>(model.dof()) + 1, -1);
  std::vector<int> count;
  for (size_t u = 0; u < spheres.size(); ++u) {
    const int frame = spheres[u].frame;
    if (frame == 0) continue;  // static: a constant cost, never evaluated
    int& g = frame_group[static_cast<size_t>(frame)];
    if (g < 0) {
      g = static_cast<int>(groups_.size());
      groups_.push_back({frame, Vec3::Zero(), 0.0});
      count.push_back(0);
    }
    group_of_[u] = g;
    groups_[static_cast<size_t>(g)].center += spheres[u].center;
    ++count[static_cast<size_t>(g)];
  }
  for (size_t g = 0; g < groups_.size(); ++g) groups_[g].center /= count[g];
  for (size_t u = 0; u < spheres.size(); ++u) {
    if (group_of_[u] < 0) continue;
    Group& gr = groups_[static_cast<size_t>(group_of_[u])];
    rho_[u] = (spheres[u].center - gr.center).norm();
    gr.rho_max = std::max(gr.rho_max, rho_[u]);
  }
  group_state_.assign(2 * groups_.size(), GroupState{});
}

void ObstacleCost::reserve(int n_points) {
  const size_t m = static_cast<size_t>(n_points) * spheres_.size();
  if (m <= cost_.size()) return;
  cost_.resize(m, 0.0);
  dir_.resize(m, Vec3::Zero());
  slope_.resize(m, 0);
  active_.resize(m, 0);
  mid_dir_.resize(m, Vec3::Zero());
  seg_len_.resize(m, 0.0);
  seg_charge_.resize(m, 0.0);
  mid_slope_.resize(m, 0);
}

double ObstacleCost::clearance(int u, const Vec3& x, Vec3* g) const {
  const BodySphere& s = spheres_[static_cast<size_t>(u)];
  // Beyond radius + eps the penalty and its slope are zero: no exact fallback needed
  // (the nanometre keeps d - radius >= eps through rounding).
  const double eps = cfg_.epsilon_m + 1e-9;
  if (!cfg_.is_object[static_cast<size_t>(u)] || !cfg_.sdf_without_support || !cfg_.sdf_support)
    return cfg_.sdf->distanceBelow(x, s.radius + eps, g) - s.radius;
  const double rho = cfg_.support_radius[static_cast<size_t>(u)];
  Vec3 g_support;
  const double d_other = cfg_.sdf_without_support->distanceBelow(x, s.radius + eps, g) - s.radius;
  const double d_support =
      cfg_.sdf_support->distanceBelow(x, rho + eps, g ? &g_support : nullptr) - rho;
  if (d_support < d_other) {
    if (g) *g = g_support;
    return d_support;
  }
  return d_other;
}

// A lower bound of every clearance along each sphere's path, so that points that must be clear
// of every margin are not looked up (the sum is unchanged; tested against a direct
// implementation). Inside the grid the field is the trilinear interpolant of samples of a
// distance, sqrt(3)-Lipschitz; outside it is the exact distance (1-Lipschitz) or a lower bound of
// it. Between two points the clearance thus falls by at most sqrt(3) times their distance, plus
// the interpolation error (sqrt(3)/2 voxels, and float rounding: jump()) for each time the
// straight line between them crosses the grid's faces: none when both are inside (the grid is
// convex), at most two otherwise (crossings()).
//
// A second lower bound, from the group's motion alone. The interpolant differs from the exact
// distance, which is 1-Lipschitz, by at most err = jump() (outside the grid by nothing), so
// d_u(y) >= d_u(x) - |y - x| - 2 err for any two points: no factor sqrt(3) and no crossings.
// Member u lies rho_u from its group's centre C, so its step from t-1 to t is at most
// |C(t) - C(t-1)| + |R(t) - R(t-1)| rho_u, with the spectral norm
// |R(t) - R(t-1)| = 2 sin(theta / 2) = sqrt(3 - trace(R(t-1)^T R(t))). With A(t) and B(t) the
// sums of those two over the steps up to t,
//   d_u(x_u(t)) >= key_[u] - A(t) - rho_u B(t),  key_[u] = d - 2 err + A + rho_u B
// at the sphere's last lookup (d its clearance there), and the midpoint of segment [t-1, t],
// within half a step of x_u(t-1), is bounded by the same. Where that is above the margin, the
// sphere needs no lookup and only its step's length (for the first bound) and the charge its
// last waypoint leaves are computed. The first bound is tighter over a few steps, the second
// over many; the larger of the two is used.
double ObstacleCost::evaluate(const TrajectoryKinematics& kin, int first_free, MatX* grad,
                              MatX* functional_grad) {
  n_ = kin.points;
  reserve(n_);
  const double f = costPass(kin);
  if (!grad && !functional_grad) return cfg_.weight * f;
  // Pass 2: gradient at every free waypoint t (rows of grad) from the segments it ends.
  const bool want_exact = grad && cfg_.gradient == ObstacleGradient::Discrete;
  MatX* exact_out = want_exact ? grad : nullptr;
  MatX* functional_out = !want_exact && grad ? grad : functional_grad;
  for (int t = first_free; t <= n_ - 2; ++t) gradientPass(kin, t, exact_out, functional_out);
  return cfg_.weight * f;
}

PGB_HOT_INLINE double ObstacleCost::jump() const {
  return 0.5 * kLipschitz * cfg_.sdf->resolution() + 1e-6;
}

PGB_HOT_INLINE double ObstacleCost::penalty(int u, const Vec3& x, Vec3* dir, double* d) const {
  Vec3 g;
  double slope = 0.0;
  *d = clearance(u, x, &g);
  const double c = chompPenalty(*d, cfg_.epsilon_m, &slope);
  *dir = slope * g;
  return c;
}

PGB_HOT_INLINE std::pair<ObstacleCost::GroupState*, const ObstacleCost::GroupState*>
ObstacleCost::advanceGroups(const TrajectoryKinematics& kin, int t) {
  const DistanceField& field = *cfg_.sdf;
  GroupState* now = &group_state_[static_cast<size_t>(t % 2) * groups_.size()];
  const GroupState* before = &group_state_[static_cast<size_t>((t + 1) % 2) * groups_.size()];
  const KinematicsData& data = kin.data[static_cast<size_t>(t)];
  for (size_t g = 0; g < groups_.size(); ++g) {
    const Group& gr = groups_[g];
    const Iso3& T = data.frames[static_cast<size_t>(gr.frame)];
    GroupState& st = now[g];
    st.center = T * gr.center;
    st.rotation = T.linear();
    const Vec3 r = Vec3::Constant(gr.rho_max + 1e-9);
    st.inside = field.covers(st.center - r) && field.covers(st.center + r);
    if (t == 0) {
      st.a = st.b = 0.0;
      continue;
    }
    const GroupState& b = before[g];
    const double trace = (b.rotation.array() * st.rotation.array()).sum();
    st.a = b.a + (st.center - b.center).norm() + kRound;
    st.b = b.b + std::sqrt(std::max(0.0, 3.0 - trace)) + kRound;
  }
  return std::make_pair(now, before);
}

// Waypoint by waypoint: the penalty at every waypoint (the goal's too: it ends the last
// segment), then at the midpoint of the segment that ends there, and that segment's charge.
// Per sphere: bound_ (the first bound, at the last waypoint; where the sphere was passed over,
// continued by its step's bound) and whether that waypoint is known to be inside the grid. Only
// what pass 2 reads is written: dir_ where slope_ is set, mid_dir_ where mid_slope_ is, a
// segment's length and charge where active_ is.
PGB_HOT_INLINE double ObstacleCost::costPass(const TrajectoryKinematics& kin) {
  const PassConstants c{static_cast<int>(spheres_.size()), cfg_.epsilon_m, jump(), cfg_.sdf};
  const int S = c.S;
  double f = 0.0;
  for (int t = 0; t <= n_ - 1; ++t) {
    const auto [now, before] = advanceGroups(kin, t);
    for (int u = 0; u < S; ++u) {
      const int g = group_of_[static_cast<size_t>(u)];
      if (g < 0) continue;  // static: constant cost
      const size_t us = static_cast<size_t>(u), gs = static_cast<size_t>(g);
      const double far = key_[us] - now[gs].a - rho_[us] * now[gs].b - kRound;
      f += t > 0 && far > c.eps ? passClearSphere(c, kin, t, u, now[gs], far)
                                : lookUpSphere(c, kin, t, u, now[gs], before[gs], far);
    }
  }
  return f;
}

PGB_HOT_INLINE double ObstacleCost::passClearSphere(const PassConstants& c,
                                                    const TrajectoryKinematics& kin, int t, int u,
                                                    const GroupState& now, double far) {
  const int S = c.S;
  const size_t us = static_cast<size_t>(u), k = static_cast<size_t>(t * S + u);
  const size_t j = k - static_cast<size_t>(S);  // the segment [t-1, t]
  const Vec3& x = kin.center(t, u);
  // The first bound goes on along the step.
  const double len = (x - kin.center(t - 1, u)).norm();
  const bool in = now.inside || c.field->covers(x);
  bound_[us] =
      std::max(bound_[us] - kLipschitz * len - crossings(inside_[us] != 0, in) * c.jump, far);
  inside_[us] = in ? 1 : 0;
  cost_[k] = 0.0;
  slope_[k] = 0;
  mid_slope_[j] = 0;
  if (cost_[j] == 0.0 && slope_[j] == 0) {
    active_[j] = 0;
    return 0.0;
  }
  seg_len_[j] = len;
  seg_charge_[j] = 0.25 * cost_[j];  // the midpoint's and t's penalties are 0
  active_[j] = seg_charge_[j] != 0.0 || (slope_[j] & kSlope) ? kActive | kUsed : kUsed;
  return seg_charge_[j] * len;
}

PGB_HOT_INLINE double ObstacleCost::lookUpSphere(const PassConstants& c,
                                                 const TrajectoryKinematics& kin, int t, int u,
                                                 const GroupState& now, const GroupState& before,
                                                 double far) {
  const int S = c.S;
  const double eps = c.eps, jmp = c.jump;
  const size_t us = static_cast<size_t>(u), k = static_cast<size_t>(t * S + u);
  const Vec3& x = kin.center(t, u);
  const bool in = c.field->covers(x);
  double& bound = bound_[us];
  double prev_bound = -1.0, prev_far = -1.0;
  bool prev_in = false;
  if (t > 0) {
    prev_far = key_[us] - before.a - rho_[us] * before.b - kRound;
    prev_bound = bound;
    prev_in = inside_[us] != 0;
  }
  const double len = t == 0 ? 0.0 : (x - kin.center(t - 1, u)).norm();
  bound =
      t == 0 ? -1.0 : std::max(prev_bound - kLipschitz * len - crossings(prev_in, in) * jmp, far);
  if (bound > eps) {
    cost_[k] = 0.0;
    slope_[k] = 0;
  } else {
    cost_[k] = penalty(u, x, &dir_[k], &bound);
    slope_[k] = slopeFlags(dir_[k]);
    const double key = bound - 2.0 * jmp + now.a + rho_[us] * now.b;
    key_[us] = t == 0 ? key : std::max(key_[us], key);
  }
  inside_[us] = in ? 1 : 0;
  if (t == 0) return 0.0;
  // The segment [t-1, t].
  const size_t j = k - static_cast<size_t>(S);
  const Vec3& a = kin.center(t - 1, u);
  const double mid_bound =
      std::max(std::max(prev_bound, bound) - 0.5 * kLipschitz * len - crossings(prev_in, in) * jmp,
               prev_far - 0.5 * len);
  double mid_cost = 0.0, d_mid = 0.0;
  mid_slope_[j] = 0;
  if (mid_bound <= eps) {
    mid_cost = penalty(u, 0.5 * (a + x), &mid_dir_[j], &d_mid);
    mid_slope_[j] = slopeFlags(mid_dir_[j]);
  }
  const double charge = 0.25 * cost_[j] + 0.5 * mid_cost + 0.25 * cost_[k];
  // Segment j has a term with a slope at either end: its ends' rows get a gradient.
  const bool active = charge != 0.0 || ((slope_[j] | slope_[k] | mid_slope_[j]) & kSlope);
  const bool used = charge != 0.0 || ((slope_[j] | slope_[k] | mid_slope_[j]) & kNonzero);
  active_[j] = static_cast<char>((active ? kActive : 0) | (used ? kUsed : 0));
  if (!used) return 0.0;
  seg_len_[j] = len;
  seg_charge_[j] = charge;
  return charge * len;
}

PGB_HOT_INLINE void ObstacleCost::gradientPass(const TrajectoryKinematics& kin, int t,
                                               MatX* exact_out, MatX* functional_out) {
  bool touched = false;
  const int S = static_cast<int>(spheres_.size());
  for (int u = 0; u < S; ++u)
    touched = sphereGradient(S, kin, t, u, exact_out, functional_out) || touched;
  if (touched) pullBack(kin.data[static_cast<size_t>(t)], t, *exact_out);
}

PGB_HOT_INLINE bool ObstacleCost::sphereGradient(int S, const TrajectoryKinematics& kin, int t,
                                                 int u, MatX* exact_out, MatX* functional_out) {
  const BodySphere& sp = spheres_[static_cast<size_t>(u)];
  if (sp.frame == 0) return false;
  const size_t k = static_cast<size_t>(t * S + u);
  // d/dx_t of L (c_a/4 + c_m/2 + c_b/4), L = |b - a|, m = (a + b)/2, for the segment [t-1, t]
  // (x_t = b) and [t, t+1] (x_t = a).
  if (!(active_[k] & kActive) && (t == 0 || !(active_[k - static_cast<size_t>(S)] & kActive)))
    return false;  // nothing near: no term of x_t has a slope
  Vec3 exact = Vec3::Zero(), functional = Vec3::Zero();
  auto seg_vector = [&](size_t j) -> Vec3 {  // x_{t'+1} - x_t' of segment j = t' S + u
    const int t0 = static_cast<int>(j / static_cast<size_t>(S));
    return kin.center(t0 + 1, u) - kin.center(t0, u);
  };
  auto segment = [&](size_t j, double sign) {
    if (!(active_[j] & kUsed)) return;  // its charge and every gradient in it are zero
    const double len = seg_len_[j];
    const Vec3 zero = Vec3::Zero();
    const Vec3& at = slope_[k] & kNonzero ? dir_[k] : zero;
    exact += 0.25 * len * (mid_slope_[j] & kNonzero ? Vec3(at + mid_dir_[j]) : at);
    if (len > 1e-12) exact += sign * seg_charge_[j] / len * seg_vector(j);
  };
  if (exact_out || (functional_out && t == 0)) {
    if (t >= 1) segment(static_cast<size_t>((t - 1) * S + u), 1.0);
    segment(k, -1.0);
  }
  if (functional_out) {
    if (t == 0)
      functional = exact;  // no second difference at the free start: the exact form
    else if (cost_[k] != 0.0 || (slope_[k] & kSlope))
      functional = functionalTerm(kin, t, u);
  }
  bool touched = false;
  if (exact_out && !exact.isZero()) {
    // J_u^T f = sum over the joints k < frame of a_k . ((x - o_k) x f) (revolute) or a_k . f
    // (prismatic): the force and its moment about the world origin are summed per frame, and
    // pulled back once per joint (pullBack).
    const size_t b = static_cast<size_t>(sp.frame);
    force_[b] += exact;
    moment_[b] += kin.center(t, u).cross(exact);
    touched = true;
  }
  if (functional_out && !functional.isZero()) {
    pointJacobian(model_, kin.data[static_cast<size_t>(t)], sp.frame, kin.center(t, u), J_);
    addJacobianTranspose(J_, cfg_.weight * functional, *functional_out, t);
  }
  return touched;
}

// |v| [(I - vhat vhat^T) grad c - c kappa], kappa = |v|^-2 (I - vhat vhat^T) a, v and a by
// central differences; zero where |v| = 0 (the cost and its gradient vanish with |v|).
PGB_HOT_INLINE Vec3 ObstacleCost::functionalTerm(const TrajectoryKinematics& kin, int t,
                                                 int u) const {
  const double dt = 1.0 / (n_ - 1);
  const size_t k = static_cast<size_t>(t * static_cast<int>(spheres_.size()) + u);
  const Vec3 vel = (kin.center(t + 1, u) - kin.center(t - 1, u)) / (2.0 * dt);
  const double vn = vel.norm();
  if (vn < 1e-9) return Vec3::Zero();
  const Vec3 vh = vel / vn;
  const Vec3 acc =
      (kin.center(t + 1, u) - 2.0 * kin.center(t, u) + kin.center(t - 1, u)) / (dt * dt);
  const Vec3 dk = slope_[k] & kNonzero ? dir_[k] : Vec3::Zero();
  const Vec3 gperp = dk - vh * vh.dot(dk);
  const Vec3 kappa = (acc - vh * vh.dot(acc)) / (vn * vn);
  return dt * vn * (gperp - cost_[k] * kappa);
}

// Suffix sums: joint k moves every sphere of frame > k.
PGB_HOT_INLINE void ObstacleCost::pullBack(const KinematicsData& data, int t, MatX& exact_out) {
  const auto& joints = model_.joints();
  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
  for (int k = model_.dof() - 1; k >= 0; --k) {
    const size_t b = static_cast<size_t>(k + 1);
    F += force_[b];
    M += moment_[b];
    force_[b].setZero();
    moment_[b].setZero();
    const size_t ks = static_cast<size_t>(k);
    const Vec3& a = data.axes_world[ks];
    const double g = joints[ks].type == JointInfo::Type::Revolute
                         ? a.dot(M - data.origins_world[ks].cross(F))
                         : a.dot(F);
    exact_out(t, k) += cfg_.weight * g;
  }
}

}  // namespace pgb
