#pragma once
// The --collision-objects filters (ImportOptions::tiledCollisionObjects) that decide which
// objects of a Tiled object layer are walls (docs/importing-maps.md, "Filter"):
//   NAME           the object's name or class equals NAME
//   name:NAME      its name equals NAME
//   class:CLASS    its class (type) equals CLASS (type:CLASS is the same)
//   prop:KEY=VALUE its custom property KEY has the value VALUE (text, or the same number)
//   prop:KEY       its custom property KEY is true (bool true, "true" or 1)
//   !FILTER        the object is not a wall if FILTER matches (whatever the others say)
// An object is a wall when no "!" filter matches it and some other filter does (or all the
// filters are "!" filters). Matching is exact and case-sensitive.

#include <string>
#include <vector>

#include "import/tiled_common.h"
#include "sgrl/result.h"

namespace sgrl::tools::detail {

struct TiledObjectFilter {
  enum class Field { NameOrClass, Name, Class, Property };
  Field field = Field::NameOrClass;
  bool excludes = false;      ///< "!FILTER"
  std::string text;           ///< NAME, CLASS or the property's KEY
  bool anyTrueValue = false;  ///< prop:KEY without "=VALUE"
  std::string value;          ///< prop:KEY=VALUE
  std::string given;          ///< as the user wrote it, for messages
};

/// Parses the filters. Errors name --collision-objects and the filter: an empty name,
/// class or key after its prefix, or a lone "!".
Result<std::vector<TiledObjectFilter>> parseTiledObjectFilters(const std::vector<std::string>& filters,
                                                               const std::string& source);

/// True when the object is a wall under `filters` (every object when there are none).
bool objectPassesFilters(const TiledObject& object, const std::vector<TiledObjectFilter>& filters);

}  // namespace sgrl::tools::detail
