#include "import/tiled_object_filter.h"

#include <algorithm>

#include "import/import_text.h"

namespace sgrl::tools::detail {

namespace {

bool startsWith(const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; }

// Property values compare as text, or as numbers when both are numbers ("2" equals "2.0").
bool sameValue(const std::string& stored, const std::string& wanted) {
  if (stored == wanted) return true;
  const auto a = parseReal(stored), b = parseReal(wanted);
  return a && b && *a == *b;
}

bool matches(const TiledObject& object, const TiledObjectFilter& filter) {
  switch (filter.field) {
    case TiledObjectFilter::Field::NameOrClass:
      return filter.text == object.name || (!object.className.empty() && filter.text == object.className);
    case TiledObjectFilter::Field::Name: return filter.text == object.name;
    case TiledObjectFilter::Field::Class: return !object.className.empty() && filter.text == object.className;
    case TiledObjectFilter::Field::Property:
      return std::any_of(object.properties.begin(), object.properties.end(), [&](const auto& property) {
        return property.first == filter.text &&
               (filter.anyTrueValue ? tiledTruthy(property.second) : sameValue(property.second, filter.value));
      });
  }
  return false;
}

}  // namespace

Result<std::vector<TiledObjectFilter>> parseTiledObjectFilters(const std::vector<std::string>& filters,
                                                               const std::string& source) {
  std::vector<TiledObjectFilter> parsed;
  for (const std::string& given : filters) {
    TiledObjectFilter filter;
    filter.given = given;
    std::string rest = given;
    if (startsWith(rest, "!")) {
      filter.excludes = true;
      rest.erase(0, 1);
    }
    if (startsWith(rest, "name:")) {
      filter.field = TiledObjectFilter::Field::Name;
      rest.erase(0, 5);
    } else if (startsWith(rest, "class:") || startsWith(rest, "type:")) {
      filter.field = TiledObjectFilter::Field::Class;
      rest.erase(0, rest.find(':') + 1);
    } else if (startsWith(rest, "prop:")) {
      filter.field = TiledObjectFilter::Field::Property;
      rest.erase(0, 5);
      const std::size_t equals = rest.find('=');
      filter.anyTrueValue = equals == std::string::npos;
      if (!filter.anyTrueValue) {
        filter.value = rest.substr(equals + 1);
        rest.erase(equals);
      }
    }
    filter.text = rest;
    if (filter.text.empty())
      return importError(source, "collision objects",
                         "--collision-objects " + quoted(given) +
                             " names nothing; expected NAME, name:NAME, class:CLASS, prop:KEY, prop:KEY=VALUE, or ! "
                             "before one of them");
    parsed.push_back(std::move(filter));
  }
  return parsed;
}

bool objectPassesFilters(const TiledObject& object, const std::vector<TiledObjectFilter>& filters) {
  bool anyInclusive = false, included = false;
  for (const TiledObjectFilter& filter : filters) {
    if (filter.excludes) {
      if (matches(object, filter)) return false;
    } else {
      anyInclusive = true;
      included = included || matches(object, filter);
    }
  }
  return !anyInclusive || included;
}

}  // namespace sgrl::tools::detail
