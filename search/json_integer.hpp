#pragma once
// An integer from JSON that came from a file: nlohmann's get<T>() converts a
// float or an out-of-range number with a cast, which for 1e77 -> size_t is
// undefined behaviour (found by fuzzing). This checks first.
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <type_traits>

namespace ubot::search {

// The value as T if it is an integer JSON number within T's range.
template <class T>
std::optional<T> integerFromJson(const nlohmann::json& value) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>);
  if (value.is_number_unsigned()) {
    const auto u = value.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) return std::nullopt;
    return static_cast<T>(u);
  }
  if (value.is_number_integer()) {
    const auto i = value.get<std::int64_t>();
    if constexpr (std::is_unsigned_v<T>) {
      if (i < 0) return std::nullopt;
      if (static_cast<std::uint64_t>(i) > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) return std::nullopt;
    } else {
      if (i < static_cast<std::int64_t>(std::numeric_limits<T>::min()) ||
          i > static_cast<std::int64_t>(std::numeric_limits<T>::max()))
        return std::nullopt;
    }
    return static_cast<T>(i);
  }
  return std::nullopt;
}

}  // namespace ubot::search
