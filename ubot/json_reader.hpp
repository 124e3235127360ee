#pragma once
// Walks a JSON document naming the file and the field in every error:
// "FILE: field 'connections[3].b_face': unknown face 'X'; allowed: ...".
// Used for the module file and the configuration files.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "module_description.hpp"

namespace ubot {

// The text of `file` as JSON, // and /* */ comments allowed; InputError
// naming the file when it is not JSON.
inline nlohmann::json parseCommentedJson(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for a number past double's range
    throw InputError(file + ": not valid JSON: " + e.what());
  }
}

class JsonReader {
 public:
  JsonReader(std::string file, const nlohmann::json& j, std::string path = "")
      : file_(std::move(file)), j_(&j), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_ + ": field '" + (path_.empty() ? std::string("(top level)") : path_) + "': " + what);
  }
  JsonReader at(const std::string& key) const {
    const std::string p = path_.empty() ? key : path_ + "." + key;
    if (!j_->is_object()) fail("expected an object");
    if (!j_->contains(key)) throw InputError(file_ + ": field '" + p + "' is missing");
    return JsonReader(file_, j_->at(key), p);
  }
  JsonReader operator[](std::size_t k) const {
    return JsonReader(file_, j_->at(k), path_ + "[" + std::to_string(k) + "]");
  }
  bool has(const std::string& key) const { return j_->is_object() && j_->contains(key); }
  const nlohmann::json& raw() const { return *j_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  // An object whose keys are all in `allowed` (typos are errors, not ignored).
  void onlyKeys(const std::vector<std::string>& allowed) const {
    if (!j_->is_object()) fail("expected an object");
    for (auto it = j_->begin(); it != j_->end(); ++it) {
      bool ok = false;
      for (const std::string& a : allowed) ok = ok || a == it.key();
      if (!ok) at(it.key()).fail("unknown field; allowed here: " + join(allowed));
    }
  }
  std::size_t arraySize(std::size_t lo, std::size_t hi, const std::string& what) const {
    if (!j_->is_array()) fail("expected an array of " + what);
    if (j_->size() < lo || j_->size() > hi)
      fail("expected " + std::to_string(lo) + " to " + std::to_string(hi) + " " + what + ", got " +
           std::to_string(j_->size()));
    return j_->size();
  }
  bool isNull() const { return j_->is_null(); }
  bool flag() const {
    if (!j_->is_boolean()) fail("expected true or false");
    return j_->get<bool>();
  }
  static std::string shortText(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    return text;
  }
  double number() const {
    if (!j_->is_number()) fail("expected a number");
    const double x = j_->get<double>();
    if (!std::isfinite(x)) fail("expected a finite number");
    return x;
  }
  double positive() const {
    const double x = number();
    if (!(x > 0)) fail("expected a number > 0, got " + std::to_string(x));
    return x;
  }
  // lo < x <= hi, with the unit in the message.
  double within(double lo, double hi, const char* unit) const {
    const double x = number();
    if (!(x > lo && x <= hi))
      fail("expected " + shortText(lo) + " < x <= " + shortText(hi) + " " + unit + ", got " + shortText(x));
    return x;
  }
  double nonNegative() const {
    const double x = number();
    if (!(x >= 0)) fail("expected a number >= 0, got " + std::to_string(x));
    return x;
  }
  engine::Vec3 vec3() const {
    if (!j_->is_array() || j_->size() != 3) fail("expected an array of 3 numbers");
    engine::Vec3 v;
    for (std::size_t k = 0; k < 3; ++k) v[k] = (*this)[k].number();
    return v;
  }
  engine::Vec3 unitVec3() const {
    const engine::Vec3 v = vec3();
    if (!(v.norm() > 0)) fail("expected a non-zero vector");
    return v.normalized();
  }
  std::vector<std::string> keys() const {
    if (!j_->is_object()) fail("expected an object");
    std::vector<std::string> k;
    for (auto it = j_->begin(); it != j_->end(); ++it) k.push_back(it.key());
    return k;
  }
  int integer(int lo, int hi) const {
    const std::string range = std::to_string(lo) + " .. " + std::to_string(hi);
    if (!j_->is_number_integer()) fail("expected an integer in " + range);
    const long long x = j_->get<long long>();
    if (x < lo || x > hi) fail(std::to_string(x) + " is out of range; allowed " + range);
    return static_cast<int>(x);
  }
  std::string text() const {
    if (!j_->is_string()) fail("expected a string");
    return j_->get<std::string>();
  }
  // A string that must be one of `allowed`.
  std::string oneOf(const std::vector<std::string>& allowed, const std::string& what) const {
    const std::string s = text();
    for (const std::string& a : allowed)
      if (a == s) return s;
    fail("unknown " + what + " '" + s + "'; allowed: " + join(allowed));
  }

  static std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
    return out;
  }

 private:
  std::string file_;
  const nlohmann::json* j_;
  std::string path_;
};

}  // namespace ubot
