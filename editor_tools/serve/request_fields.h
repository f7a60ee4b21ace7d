#pragma once
// Reading the fields of a viewer request (`sgrl serve`): every value a request carries is
// checked here before it reaches the world. Bodies are JSON objects; numbers must be finite
// (JSON cannot write NaN, but 1e999 parses as infinity), points inside the map, counts and
// ids whole numbers within their limits. Errors are one line naming the field and the fix.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "sgrl/grid.h"
#include "sgrl/result.h"

namespace sgrl::serve {

/// body as a JSON object; an error when it is not JSON or not an object.
Result<nlohmann::json> parseRequestObject(std::string_view body);

/// object[name] as a finite number. Errors: missing, not a number, not finite.
Result<double> finiteField(const nlohmann::json& object, const std::string& name);

/// object[name] as a whole number in [lo, hi]. Errors: missing, not a whole number, outside.
Result<std::int64_t> integerField(const nlohmann::json& object, const std::string& name, std::int64_t lo,
                                  std::int64_t hi);

/// object[name] as a boolean; nullopt when absent; an error when present and not a boolean.
Result<std::optional<bool>> optionalBool(const nlohmann::json& object, const std::string& name);

/// The world rectangle of the map, [min, max) (PhysicsScene::insideMap).
struct MapBounds {
  Vec2 min{};
  Vec2 max{};
};

/// object["x"], object["y"] as a point inside bounds. Errors name the field, the value and
/// the map's rectangle.
Result<Vec2> pointField(const nlohmann::json& object, const MapBounds& bounds);

/// A query-string value (such as since=12) as a whole number in [lo, hi]; empty text gives
/// fallback. Errors name the parameter.
Result<std::int64_t> integerParameter(const std::string& name, const std::string& text, std::int64_t lo,
                                      std::int64_t hi, std::int64_t fallback);

}  // namespace sgrl::serve
