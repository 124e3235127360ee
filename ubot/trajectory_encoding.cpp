#include "trajectory_encoding.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

namespace ubot {

namespace {

// A unit quaternion as its three smallest components ("smallest three"): each
// is within ±1/√2, stored as 2·code + bit with code = round(v·kQuatScale); the
// bits of the first two give the index of the dropped, largest component,
// which is made positive and recovered as √(1 − Σv²), well conditioned
// because it is at least ½.
constexpr double kQuatScale = 16383.0 * std::numbers::sqrt2;
constexpr double kMaxCode = 32000.0;   // below int16's limit, so rounding never overflows
constexpr double kFinestUnit = 1e-4;   // m: 0.1 mm is far below a pixel of any replay

const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

void putInt16(std::string& out, double code) {
  const auto v = static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(code)));
  out.push_back(static_cast<char>(v & 0xff));
  out.push_back(static_cast<char>(v >> 8));
}

double getInt16(const std::string& in, std::size_t i) {
  const auto lo = static_cast<unsigned char>(in[2 * i]);
  const auto hi = static_cast<unsigned char>(in[2 * i + 1]);
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(lo | (hi << 8)));
}

void putQuaternion(std::string& out, const engine::Quat& q) {
  const double c[4] = {q.x(), q.y(), q.z(), q.w()};
  int largest = 0;
  for (int i = 1; i < 4; ++i)
    if (std::abs(c[i]) > std::abs(c[largest])) largest = i;
  const double sign = c[largest] < 0 ? -1.0 : 1.0;  // q and -q are one rotation
  for (int i = 0, k = 0; i < 4; ++i) {
    if (i == largest) continue;
    const int bit = k < 2 ? (largest >> k) & 1 : 0;
    putInt16(out, 2.0 * std::lround(sign * c[i] * kQuatScale) + bit);
    ++k;
  }
}

engine::Quat getQuaternion(const std::string& in, std::size_t& i) {
  double v[3];
  int largest = 0;
  for (int k = 0; k < 3; ++k) {
    const auto stored = static_cast<int>(getInt16(in, i++));
    const int bit = stored & 1;
    if (k < 2) largest |= bit << k;
    v[k] = ((stored - bit) / 2) / kQuatScale;
  }
  double c[4];
  for (int j = 0, k = 0; j < 4; ++j) c[j] = j == largest ? 0.0 : v[k++];
  c[largest] = std::sqrt(std::max(0.0, 1 - v[0] * v[0] - v[1] * v[1] - v[2] * v[2]));
  return engine::Quat(c[3], c[0], c[1], c[2]).normalized();
}

}  // namespace

std::string base64Encode(const std::string& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k)
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out.push_back(k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=');
  }
  return out;
}

std::string base64Decode(const std::string& text) {
  std::string out;
  std::uint32_t v = 0;
  int bits = 0;
  for (char c : text) {
    const char* at = std::find(kAlphabet, kAlphabet + 64, c);
    if (at == kAlphabet + 64) continue;  // '=' and anything else
    v = (v << 6) | static_cast<std::uint32_t>(at - kAlphabet);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((v >> bits) & 0xff));
    }
  }
  return out;
}

nlohmann::json encodeTrajectory(const Trajectory& t, double rate) {
  if (!(rate > 0)) throw std::invalid_argument("encodeTrajectory: rate must be positive");
  const std::size_t n = t.samples.size();
  const double source_rate = n > 1 ? (n - 1) / (t.samples.back().t - t.samples.front().t) : rate;
  const std::size_t every = std::max<long>(1, std::lround(source_rate / rate));
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < n; k += every) kept.push_back(k);

  // One unit for the whole trajectory, so the largest coordinate still fits.
  double largest = 0;
  for (std::size_t k : kept) {
    largest = std::max(largest, t.samples[k].cog.cwiseAbs().maxCoeff());
    for (const BoxPose& b : t.samples[k].boxes) largest = std::max(largest, b.p.cwiseAbs().maxCoeff());
  }
  const double unit = std::max(kFinestUnit, largest / kMaxCode);

  std::string bytes;
  const std::size_t boxes = t.half.size();
  bytes.reserve(kept.size() * (3 + 6 * boxes) * 2);
  for (std::size_t k : kept) {
    const TrajectorySample& s = t.samples[k];
    for (int i = 0; i < 3; ++i) putInt16(bytes, s.cog[i] / unit);
    for (std::size_t b = 0; b < boxes; ++b) {
      const BoxPose& pose = s.boxes.at(b);
      for (int i = 0; i < 3; ++i) putInt16(bytes, pose.p[i] / unit);
      putQuaternion(bytes, pose.q);
    }
  }
  nlohmann::json half = nlohmann::json::array();
  for (const engine::Vec3& h : t.half)
    for (int i = 0; i < 3; ++i) half.push_back(h[i]);
  // Rounded: the sampled times carry the step's rounding, which is no part of the rate.
  const double kept_rate = n > 1 ? std::round(1e6 * source_rate / static_cast<double>(every)) / 1e6 : rate;
  return {{"rate", kept_rate},
          {"samples", kept.size()},
          {"boxes", boxes},
          {"half", half},
          {"unit", unit},
          {"ground", t.ground_height},
          {"data", base64Encode(bytes)}};
}

Trajectory decodeTrajectory(const nlohmann::json& e) {
  Trajectory t;
  const std::size_t boxes = e.at("boxes").get<std::size_t>();
  const std::size_t n = e.at("samples").get<std::size_t>();
  const double unit = e.at("unit").get<double>(), rate = e.at("rate").get<double>();
  for (std::size_t b = 0; b < boxes; ++b)
    t.half.emplace_back(e.at("half")[3 * b].get<double>(), e.at("half")[3 * b + 1].get<double>(),
                        e.at("half")[3 * b + 2].get<double>());
  t.ground_height = e.at("ground").get<double>();
  const std::string bytes = base64Decode(e.at("data").get<std::string>());
  std::size_t i = 0;
  for (std::size_t k = 0; k < n; ++k) {
    TrajectorySample s;
    s.t = static_cast<double>(k) / rate;
    for (int c = 0; c < 3; ++c) s.cog[c] = getInt16(bytes, i++) * unit;
    for (std::size_t b = 0; b < boxes; ++b) {
      BoxPose p;
      for (int c = 0; c < 3; ++c) p.p[c] = getInt16(bytes, i++) * unit;
      p.q = getQuaternion(bytes, i);
      s.boxes.push_back(p);
    }
    t.samples.push_back(std::move(s));
  }
  return t;
}

}  // namespace ubot
