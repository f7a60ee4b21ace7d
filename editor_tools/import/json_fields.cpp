#include "import/json_fields.h"

#include "import/import_text.h"

namespace sgrl::tools::detail {

using nlohmann::json;

Result<json> parseJson(std::string_view text, const std::string& source) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::exception& error) {
    return importError(source, "JSON", std::string("not valid JSON (") + error.what() + ")");
  }
}

Result<std::int64_t> intField(const json& object, const char* key, const std::string& source,
                              const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) return importError(source, where + ", field '" + key + "'", "missing; expected an integer");
  if (!it->is_number_integer())
    return importError(source, where + ", field '" + key + "'",
                       "is " + std::string(it->type_name()) + "; expected an integer");
  if (it->is_number_unsigned()) {
    const auto value = it->get<std::uint64_t>();
    if (value > static_cast<std::uint64_t>(kMaxImportCells))
      return importError(source, where + ", field '" + key + "'", std::to_string(value) + " is too large");
    return static_cast<std::int64_t>(value);
  }
  return it->get<std::int64_t>();
}

Result<std::string> optionalString(const json& object, const char* key, const std::string& source,
                                   const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::string();
  if (!it->is_string())
    return importError(source, where + ", field '" + key + "'",
                       "is " + std::string(it->type_name()) + "; expected a string");
  return it->get<std::string>();
}

Result<double> optionalReal(const json& object, const char* key, const std::string& source, const std::string& where,
                            double fallback) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return fallback;
  if (!it->is_number())
    return importError(source, where + ", field '" + key + "'",
                       "is " + std::string(it->type_name()) + "; expected a number");
  return it->get<double>();
}

}  // namespace sgrl::tools::detail
