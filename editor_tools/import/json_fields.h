#pragma once
// Reading fields of JSON map files (Tiled JSON, LDtk) with errors that name the field:
// "<source>: <where>, field '<key>': <what was wrong>; expected ...".

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "sgrl/result.h"

namespace sgrl::tools::detail {

/// The whole text as JSON, or "not valid JSON (...)".
Result<nlohmann::json> parseJson(std::string_view text, const std::string& source);

/// A required integer field; values above kMaxImportCells are refused.
Result<std::int64_t> intField(const nlohmann::json& object, const char* key, const std::string& source,
                              const std::string& where);

/// A string field that may be absent or null (then "").
Result<std::string> optionalString(const nlohmann::json& object, const char* key, const std::string& source,
                                   const std::string& where);

/// A number that may be absent or null (then `fallback`), integer or real.
Result<double> optionalReal(const nlohmann::json& object, const char* key, const std::string& source,
                            const std::string& where, double fallback = 0.0);

}  // namespace sgrl::tools::detail
