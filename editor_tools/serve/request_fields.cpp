#include "serve/request_fields.h"

#include <charconv>
#include <cmath>

#include "import/import_text.h"

namespace sgrl::serve {

Result<nlohmann::json> parseRequestObject(std::string_view body) {
  nlohmann::json parsed = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded())
    return Error{"the request body is not valid JSON; send a JSON object such as {\"x\":3.5,\"y\":3.5}"};
  if (!parsed.is_object()) return Error{"the request body is JSON but not an object; send {\"field\": value, ...}"};
  return parsed;
}

Result<double> finiteField(const nlohmann::json& object, const std::string& name) {
  const auto it = object.find(name);
  if (it == object.end()) return Error{"field '" + name + "' is missing; add it as a number"};
  if (!it->is_number()) return Error{"field '" + name + "' is " + std::string(it->type_name()) + "; expected a number"};
  const double value = it->get<double>();
  if (!std::isfinite(value)) return Error{"field '" + name + "' is not a finite number; send a finite number"};
  return value;
}

Result<std::int64_t> integerField(const nlohmann::json& object, const std::string& name, std::int64_t lo,
                                  std::int64_t hi) {
  const auto it = object.find(name);
  const std::string limits = "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (it == object.end()) return Error{"field '" + name + "' is missing; add it as " + limits};
  if (!it->is_number_integer()) return Error{"field '" + name + "' is not a whole number; expected " + limits};
  // Unsigned values beyond int64 would wrap: compare them as unsigned first.
  if (it->is_number_unsigned() && it->get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
    return Error{"field '" + name + "' is outside its limits; expected " + limits};
  const std::int64_t value = it->get<std::int64_t>();
  if (value < lo || value > hi)
    return Error{"field '" + name + "' is " + std::to_string(value) + "; expected " + limits};
  return value;
}

Result<std::optional<bool>> optionalBool(const nlohmann::json& object, const std::string& name) {
  const auto it = object.find(name);
  if (it == object.end()) return std::optional<bool>{};
  if (!it->is_boolean())
    return Error{"field '" + name + "' is " + std::string(it->type_name()) + "; expected true or false"};
  return std::optional<bool>{it->get<bool>()};
}

Result<Vec2> pointField(const nlohmann::json& object, const MapBounds& bounds) {
  const Result<double> x = finiteField(object, "x");
  if (!x) return x.error();
  const Result<double> y = finiteField(object, "y");
  if (!y) return y.error();
  const std::string rectangle = "the map spans x " + tools::detail::formatNumber(bounds.min.x) + " to " +
                                tools::detail::formatNumber(bounds.max.x) + ", y " +
                                tools::detail::formatNumber(bounds.min.y) + " to " +
                                tools::detail::formatNumber(bounds.max.y);
  if (*x < bounds.min.x || *x >= bounds.max.x)
    return Error{"field 'x' is " + tools::detail::formatNumber(*x) + ", outside the map; " + rectangle};
  if (*y < bounds.min.y || *y >= bounds.max.y)
    return Error{"field 'y' is " + tools::detail::formatNumber(*y) + ", outside the map; " + rectangle};
  return Vec2{*x, *y};
}

Result<std::int64_t> integerParameter(const std::string& name, const std::string& text, std::int64_t lo,
                                      std::int64_t hi, std::int64_t fallback) {
  if (text.empty()) return fallback;
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  const std::string limits = "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (error != std::errc{} || stop != end) return Error{"parameter '" + name + "' is not " + limits};
  if (value < lo || value > hi)
    return Error{"parameter '" + name + "' is " + std::to_string(value) + "; expected " + limits};
  return value;
}

}  // namespace sgrl::serve
