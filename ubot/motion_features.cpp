#include "motion_features.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace ubot {

namespace {

using engine::Quat;
using engine::Vec3;

// Constants of the features (docs/patterns.md).
constexpr double kMinTravelForAxis = 0.05;   // m: below it the travel direction is the initial body axis
constexpr double kRatioFloor = 0.01;         // m: the axial displacement's floor in lateral_ratio
constexpr double kContactHeight = 0.005;     // m: a box touches the ground when its lowest corner is this low
constexpr double kFallAngle = std::numbers::pi / 3;  // rad: 60 degrees from vertical is a fall
constexpr double kFallWindow = 2.0;          // s: the end of the episode where falls are counted
constexpr double kMaxRadius = 1000.0;        // m: the turning radius of a path that does not turn
constexpr double kPathPeriod = 0.5;          // s: the COG path's sampling for its shape (slower than a gait's wobble)
constexpr double kMinPathStep = 0.005;       // m: shorter steps of that path have no direction
constexpr double kMaxPathTurn = std::numbers::pi / 2;  // rad: a sharper change of course is no turn
constexpr double kDegenerateAxis = 1e-9;     // relative eigenvalue gap below which the body axis is kept
constexpr double kTinySpread = 1e-12;        // m^2: a spread of the box centres below which it is kept too
constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kNoRotation = 1e-300;       // |q.vec()| below which a rotation increment is zero

Vec3 horizontal(const Vec3& v) { return {v.x(), v.y(), 0}; }

// The rotation vector (angle times unit axis, angle in [0, pi]) of q.
Vec3 rotationVector(Quat q) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < kNoRotation) return Vec3::Zero();
  return (2 * std::atan2(s, q.w()) / s) * v;
}

// The principal horizontal axis of the box centres (unit), or `keep` when
// the centres have no single longest direction.
Vec3 principalAxis(const TrajectorySample& s, const Vec3& keep) {
  Vec3 c = Vec3::Zero();
  for (const BoxPose& b : s.boxes) c += horizontal(b.p);
  c /= static_cast<double>(s.boxes.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const BoxPose& b : s.boxes) {
    const Vec3 d = horizontal(b.p) - c;
    sxx += d.x() * d.x();
    sxy += d.x() * d.y();
    syy += d.y() * d.y();
  }
  const double tr = sxx + syy, gap = std::hypot(sxx - syy, 2 * sxy);
  if (!(gap > kDegenerateAxis * tr) || tr < kTinySpread) return keep;
  // The eigenvector of the larger eigenvalue of [[sxx, sxy], [sxy, syy]].
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  return {std::cos(angle), std::sin(angle), 0};
}

double meanOf(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

double stdOf(const std::vector<double>& v) {
  const double m = meanOf(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return v.empty() ? 0 : std::sqrt(s / static_cast<double>(v.size()));
}

// The body axis of every sample, oriented by continuity; the first points
// from the tail (last box) towards the head (box 0).
std::vector<Vec3> bodyAxes(const Trajectory& tr) {
  std::vector<Vec3> u(tr.samples.size());
  Vec3 prev = Vec3::UnitX();
  for (std::size_t k = 0; k < tr.samples.size(); ++k) {
    Vec3 a = principalAxis(tr.samples[k], prev);
    if (k == 0) {
      const TrajectorySample& s = tr.samples[0];
      if (a.dot(s.boxes.front().p - s.boxes.back().p) < 0) a = -a;
    } else if (a.dot(prev) < 0) {
      a = -a;
    }
    u[k] = prev = a;
  }
  return u;
}

// The amplitude (m) and frequency (Hz) of the largest non-zero DFT component
// of z after removing its least-squares line.
std::pair<double, double> dominantOscillation(const std::vector<double>& z, double dt) {
  const std::size_t n = z.size();
  if (n < 4 || !(dt > 0)) return {0, 0};
  double st = 0, sz = 0, stt = 0, stz = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k);
    st += t, sz += z[k], stt += t * t, stz += t * z[k];
  }
  const double N = static_cast<double>(n);
  const double slope = (N * stz - st * sz) / (N * stt - st * st), icpt = (sz - slope * st) / N;
  double best = 0, best_f = 0;
  for (std::size_t f = 1; f <= n / 2; ++f) {
    std::complex<double> Z = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double r = z[k] - (icpt + slope * static_cast<double>(k));
      Z += r * std::polar(1.0, -kTwoPi * static_cast<double>(f * k % n) / N);
    }
    const double amp = (2 * f == n ? 1.0 : 2.0) * std::abs(Z) / N;
    if (amp > best) best = amp, best_f = static_cast<double>(f) / (N * dt);
  }
  return {best, best_f};
}

// Radius of the least-squares (Kasa) circle through the horizontal COG path.
double fittedRadius(const std::vector<Vec3>& c) {
  Vec3 m = Vec3::Zero();
  for (const Vec3& p : c) m += p;
  m /= static_cast<double>(c.size());
  Eigen::MatrixXd A(c.size(), 3);
  Eigen::VectorXd b(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double x = c[k].x() - m.x(), y = c[k].y() - m.y();
    A.row(static_cast<Eigen::Index>(k)) << x, y, 1;
    b[static_cast<Eigen::Index>(k)] = -(x * x + y * y);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < 3) return kMaxRadius;
  const Eigen::Vector3d s = qr.solve(b);  // x^2 + y^2 + D x + E y + F = 0
  const double r2 = 0.25 * (s[0] * s[0] + s[1] * s[1]) - s[2];
  if (!(r2 > 0)) return kMaxRadius;
  return std::min(std::sqrt(r2), kMaxRadius);
}

struct PathShape {
  double straightness, turns, steadiness;
};

// The COG path every kPathPeriod: net over path length, and the sums of the
// angles between successive step directions, signed (changes of course
// sharper than kMaxPathTurn left out) and unsigned.
PathShape pathShape(const std::vector<Vec3>& c, double dt) {
  const std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kPathPeriod / dt)));
  std::vector<Vec3> p;
  for (std::size_t k = 0; k < c.size(); k += stride) p.push_back(c[k]);
  if ((c.size() - 1) % stride != 0) p.push_back(c.back());
  double length = 0, signed_sum = 0, unsigned_sum = 0;
  Vec3 last = Vec3::Zero();
  bool have_last = false;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Vec3 step = p[i] - p[i - 1];
    length += step.norm();
    if (step.norm() < kMinPathStep) continue;
    if (have_last) {
      const double angle = std::atan2(last.x() * step.y() - last.y() * step.x(), last.dot(step));
      if (std::abs(angle) <= kMaxPathTurn) signed_sum += angle;  // more is a reversal, of no sense of turning
      unsigned_sum += std::abs(angle);
    }
    last = step;
    have_last = true;
  }
  const double net = (p.back() - p.front()).norm();
  return {length > 0 ? net / length : 1.0, signed_sum / kTwoPi,
          unsigned_sum > 0 ? std::abs(signed_sum) / unsigned_sum : 1.0};
}

}  // namespace

std::vector<NamedFeature> namedFeatures(const MotionFeatures& f) {
  return {{"distance", "m", f.distance},
          {"path_length", "m", f.path_length},
          {"roll_turns", "turns", f.roll_turns},
          {"twist_turns", "turns", f.twist_turns},
          {"heading_turns", "turns", f.heading_turns},
          {"body_axis_turns", "turns", f.body_axis_turns},
          {"axial_displacement", "m", f.axial_displacement},
          {"lateral_displacement", "m", f.lateral_displacement},
          {"lateral_ratio", "1", f.lateral_ratio},
          {"lateral_wave", "m", f.lateral_wave},
          {"vertical_wave", "m", f.vertical_wave},
          {"head_tail_min", "m", f.head_tail_min},
          {"head_tail_mean", "m", f.head_tail_mean},
          {"loop_fraction", "1", f.loop_fraction},
          {"height_amplitude", "m", f.height_amplitude},
          {"height_frequency", "Hz", f.height_frequency},
          {"contact_duty", "1", f.contact_duty},
          {"contact_duty_min", "1", f.contact_duty_min},
          {"contact_duty_max", "1", f.contact_duty_max},
          {"final_tilt", "rad", f.final_tilt},
          {"fall_fraction", "1", f.fall_fraction},
          {"turning_radius", "m", f.turning_radius},
          {"straightness", "1", f.straightness},
          {"path_turns", "turns", f.path_turns},
          {"path_steadiness", "1", f.path_steadiness}};
}

MotionFeatures motionFeatures(const Trajectory& tr) {
  const std::vector<TrajectorySample>& S = tr.samples;
  const std::size_t B = tr.half.size(), K = S.size();
  if (K < 2 || B == 0) throw std::invalid_argument("motion features: need two samples and a box");
  for (const TrajectorySample& s : S)
    if (s.boxes.size() != B) throw std::invalid_argument("motion features: a sample's box count differs");
  MotionFeatures f;
  const Vec3 z = Vec3::UnitZ();

  // Distance and path of the COG on the ground plane.
  std::vector<Vec3> cog(K);
  for (std::size_t k = 0; k < K; ++k) cog[k] = horizontal(S[k].cog);
  const Vec3 net = cog.back() - cog.front();
  f.distance = net.norm();
  for (std::size_t k = 1; k < K; ++k) f.path_length += (cog[k] - cog[k - 1]).norm();

  // The body axis, and the travel frame: d along the net travel, a = d x z across it.
  const std::vector<Vec3> u = bodyAxes(tr);
  const Vec3 d = f.distance >= kMinTravelForAxis ? Vec3(net / f.distance) : u.front();
  const Vec3 a = d.cross(z);

  // Net turns: each box's rotation increments between samples (world frame),
  // as rotation vectors, projected on the three axes and on the body axis at
  // the step's start, and summed; mean over boxes.
  double roll = 0, twist = 0, heading = 0, body = 0;
  for (std::size_t b = 0; b < B; ++b)
    for (std::size_t k = 1; k < K; ++k) {
      const Vec3 w = rotationVector(S[k].boxes[b].q * S[k - 1].boxes[b].q.conjugate());
      roll += w.dot(a), twist += w.dot(d), heading += w.dot(z), body += w.dot(u[k - 1]);
    }
  const double per_box = 1.0 / (static_cast<double>(B) * kTwoPi);
  f.roll_turns = roll * per_box, f.twist_turns = twist * per_box, f.heading_turns = heading * per_box;
  f.body_axis_turns = body * per_box;

  // COG steps resolved along and across the body axis of the step's start.
  double axial = 0, lateral = 0;
  for (std::size_t k = 1; k < K; ++k) {
    const Vec3 step = cog[k] - cog[k - 1];
    axial += step.dot(u[k - 1]), lateral += step.dot(z.cross(u[k - 1]));
  }
  f.axial_displacement = std::abs(axial), f.lateral_displacement = std::abs(lateral);
  f.lateral_ratio = f.lateral_displacement / std::max(f.axial_displacement, kRatioFloor);

  // Body waves: each box's horizontal offset across the axis from the
  // centres' centroid, and its height above the centres' mean height.
  std::vector<std::vector<double>> across(B, std::vector<double>(K)), up(B, std::vector<double>(K));
  for (std::size_t k = 0; k < K; ++k) {
    const Vec3 c = meanBoxCentre(S[k]);
    const Vec3 n = z.cross(u[k]);
    for (std::size_t b = 0; b < B; ++b) {
      across[b][k] = horizontal(S[k].boxes[b].p - c).dot(n);
      up[b][k] = S[k].boxes[b].p.z() - c.z();
    }
  }
  for (std::size_t b = 0; b < B; ++b) f.lateral_wave += stdOf(across[b]), f.vertical_wave += stdOf(up[b]);
  f.lateral_wave /= static_cast<double>(B), f.vertical_wave /= static_cast<double>(B);

  // Head and tail: box 0 and the last box; touching when their bounding spheres meet.
  if (B > 1) {
    const double contact = tr.half.front().norm() + tr.half.back().norm();
    f.head_tail_min = std::numeric_limits<double>::infinity();
    int close = 0;
    for (const TrajectorySample& s : S) {
      const double r = (s.boxes.front().p - s.boxes.back().p).norm();
      f.head_tail_min = std::min(f.head_tail_min, r);
      f.head_tail_mean += r;
      close += r < contact;
    }
    f.head_tail_mean /= static_cast<double>(K);
    f.loop_fraction = static_cast<double>(close) / static_cast<double>(K);
  }

  // COG height oscillation.
  std::vector<double> height(K);
  for (std::size_t k = 0; k < K; ++k) height[k] = S[k].cog.z();
  const double dt = (S.back().t - S.front().t) / static_cast<double>(K - 1);
  std::tie(f.height_amplitude, f.height_frequency) = dominantOscillation(height, dt);

  // Ground contact: the lowest corner of box b is p_z - sum_i |R_zi| h_i.
  f.contact_duty_min = 1;
  for (std::size_t b = 0; b < B; ++b) {
    int touching = 0;
    for (const TrajectorySample& s : S) {
      const engine::Mat3 R = s.boxes[b].q.toRotationMatrix();
      const double lowest = s.boxes[b].p.z() - R.row(2).cwiseAbs().dot(tr.half[b]);
      touching += lowest <= tr.ground_height + kContactHeight;
    }
    const double duty = static_cast<double>(touching) / static_cast<double>(K);
    f.contact_duty += duty / static_cast<double>(B);
    f.contact_duty_min = std::min(f.contact_duty_min, duty);
    f.contact_duty_max = std::max(f.contact_duty_max, duty);
  }

  // Falls: where each box's initially vertical axis points, averaged over boxes.
  auto tilt = [&](std::size_t k) {
    Vec3 m = Vec3::Zero();
    for (std::size_t b = 0; b < B; ++b) m += (S[k].boxes[b].q * S[0].boxes[b].q.conjugate()) * z;
    return std::atan2(horizontal(m).norm(), m.z());
  };
  f.final_tilt = tilt(K - 1);
  int window = 0, fallen = 0;
  for (std::size_t k = 0; k < K; ++k)
    if (S[k].t >= S.back().t - kFallWindow) ++window, fallen += tilt(k) > kFallAngle;
  f.fall_fraction = static_cast<double>(fallen) / static_cast<double>(window);

  f.turning_radius = fittedRadius(cog);
  const PathShape shape = pathShape(cog, (S.back().t - S.front().t) / static_cast<double>(K - 1));
  f.straightness = shape.straightness;
  f.path_turns = shape.turns;
  f.path_steadiness = shape.steadiness;
  return f;
}

}  // namespace ubot
