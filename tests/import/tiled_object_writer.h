#pragma once
// Test-side writer of Tiled maps with object layers (JSON and TMX), written from the
// Tiled format documentation independently of the importer, and the shapes' own
// inside tests (in pixels, as Tiled defines them) for the truth the tests compare with.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace sgrl::test::tiled_objects {

enum class Shape { Rectangle, Ellipse, Polygon, Polyline, Point };

struct Object {
  std::string name, type;
  Shape shape = Shape::Rectangle;
  double x = 0, y = 0, width = 0, height = 0, rotation = 0;  ///< pixels, degrees clockwise about (x, y)
  std::vector<std::pair<double, double>> points;             ///< polygon / polyline, relative to (x, y)
  /// Custom properties (name, value): "true"/"false" are written as bools, integers as ints, the rest as strings.
  std::vector<std::pair<std::string, std::string>> properties = {};
};

inline const char* propertyType(const std::string& value) {
  if (value == "true" || value == "false") return "bool";
  if (!value.empty() && value.find_first_not_of("-0123456789") == std::string::npos) return "int";
  return "string";
}

inline Object rect(std::string name, std::string type, double x, double y, double w, double h, double rotation = 0) {
  return {std::move(name), std::move(type), Shape::Rectangle, x, y, w, h, rotation, {}};
}
inline Object ellipse(std::string name, std::string type, double x, double y, double w, double h, double rotation = 0) {
  return {std::move(name), std::move(type), Shape::Ellipse, x, y, w, h, rotation, {}};
}
inline Object point(std::string name, std::string type, double x, double y) {
  return {std::move(name), std::move(type), Shape::Point, x, y, 0, 0, 0, {}};
}
inline Object polygon(std::string name, std::string type, double x, double y,
                      std::vector<std::pair<double, double>> points, double rotation = 0, bool closed = true) {
  return {std::move(name), std::move(type),  closed ? Shape::Polygon : Shape::Polyline, x, y, 0, 0,
          rotation,        std::move(points)};
}

struct ObjectLayer {
  std::string name;
  double offsetX = 0, offsetY = 0;
  std::vector<Object> objects;
  bool collisionProperty = false;
};

inline ObjectLayer layer(std::string name, std::vector<Object> objects, double offsetX = 0, double offsetY = 0,
                         bool collisionProperty = false) {
  return {std::move(name), offsetX, offsetY, std::move(objects), collisionProperty};
}

struct TileLayer {
  std::string name;
  std::vector<std::uint32_t> gids;  ///< width x height, rows from the top
};

struct Map {
  int width = 0, height = 0, tileWidth = 16, tileHeight = 16;
  std::vector<TileLayer> tileLayers;
  std::vector<ObjectLayer> objectLayers;
  double groupOffsetX = 0, groupOffsetY = 0;  ///< when not 0, the object layers sit in one group with this offset
};

inline std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

inline const char* kindName(Shape shape) {
  return shape == Shape::Ellipse    ? "ellipse"
         : shape == Shape::Polygon  ? "polygon"
         : shape == Shape::Polyline ? "polyline"
         : shape == Shape::Point    ? "point"
                                    : "rectangle";
}

/// One object as a JSON object-layer entry.
inline nlohmann::json objectJson(const Object& o, int id) {
  nlohmann::json entry = {{"id", id},       {"name", o.name},   {"type", o.type},     {"x", o.x},
                          {"y", o.y},       {"width", o.width}, {"height", o.height}, {"rotation", o.rotation},
                          {"visible", true}};
  if (o.shape == Shape::Ellipse) entry["ellipse"] = true;
  if (o.shape == Shape::Point) entry["point"] = true;
  if (!o.properties.empty()) {
    nlohmann::json properties = nlohmann::json::array();
    for (const auto& [name, value] : o.properties) {
      const std::string type = propertyType(value);
      properties.push_back({{"name", name},
                            {"type", type},
                            {"value", type == "bool"  ? nlohmann::json(value == "true")
                                      : type == "int" ? nlohmann::json(std::stoll(value))
                                                      : nlohmann::json(value)}});
    }
    entry["properties"] = properties;
  }
  if (o.shape == Shape::Polygon || o.shape == Shape::Polyline) {
    nlohmann::json points = nlohmann::json::array();
    for (const auto& [px, py] : o.points) points.push_back({{"x", px}, {"y", py}});
    entry[o.shape == Shape::Polygon ? "polygon" : "polyline"] = points;
  }
  return entry;
}

/// One object as a TMX <object> element.
inline std::string objectTmx(const Object& o, int id) {
  std::string out = "<object id=\"" + std::to_string(id) + "\" name=\"" + o.name + "\" type=\"" + o.type + "\" x=\"" +
                    number(o.x) + "\" y=\"" + number(o.y) + "\"";
  if (o.shape == Shape::Rectangle || o.shape == Shape::Ellipse)
    out += " width=\"" + number(o.width) + "\" height=\"" + number(o.height) + "\"";
  if (o.rotation != 0) out += " rotation=\"" + number(o.rotation) + "\"";
  out += ">";
  if (!o.properties.empty()) {
    out += "<properties>";
    for (const auto& [name, value] : o.properties)
      out += "<property name=\"" + name + "\" type=\"" + propertyType(value) + "\" value=\"" + value + "\"/>";
    out += "</properties>";
  }
  if (o.shape == Shape::Ellipse) out += "<ellipse/>";
  if (o.shape == Shape::Point) out += "<point/>";
  if (o.shape == Shape::Polygon || o.shape == Shape::Polyline) {
    out += std::string("<") + kindName(o.shape) + " points=\"";
    for (std::size_t i = 0; i < o.points.size(); ++i)
      out += (i ? " " : "") + number(o.points[i].first) + "," + number(o.points[i].second);
    out += "\"/>";
  }
  return out + "</object>";
}

inline std::string toJson(const Map& map) {
  using nlohmann::json;
  json root = {{"type", "map"},
               {"orientation", "orthogonal"},
               {"infinite", false},
               {"width", map.width},
               {"height", map.height},
               {"tilewidth", map.tileWidth},
               {"tileheight", map.tileHeight},
               {"tilesets", json::array({{{"firstgid", 1}, {"tilecount", 4}}})}};
  json layers = json::array();
  for (const TileLayer& layer : map.tileLayers)
    layers.push_back({{"type", "tilelayer"},
                      {"name", layer.name},
                      {"width", map.width},
                      {"height", map.height},
                      {"data", layer.gids}});
  json objectLayers = json::array();
  int id = 1;
  for (const ObjectLayer& layer : map.objectLayers) {
    json objects = json::array();
    for (const Object& o : layer.objects) objects.push_back(objectJson(o, id++));
    json l = {{"type", "objectgroup"}, {"name", layer.name}, {"objects", objects}, {"draworder", "topdown"}};
    if (layer.offsetX != 0) l["offsetx"] = layer.offsetX;
    if (layer.offsetY != 0) l["offsety"] = layer.offsetY;
    if (layer.collisionProperty)
      l["properties"] = json::array({{{"name", "collision"}, {"type", "bool"}, {"value", true}}});
    objectLayers.push_back(l);
  }
  if (map.groupOffsetX != 0 || map.groupOffsetY != 0) {
    layers.push_back({{"type", "group"},
                      {"name", "group"},
                      {"offsetx", map.groupOffsetX},
                      {"offsety", map.groupOffsetY},
                      {"layers", objectLayers}});
  } else {
    for (const json& l : objectLayers) layers.push_back(l);
  }
  root["layers"] = layers;
  return root.dump(1);
}

inline std::string toTmx(const Map& map) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<map version=\"1.10\" orientation=\"orthogonal\" "
      "renderorder=\"right-down\" width=\"" +
      std::to_string(map.width) + "\" height=\"" + std::to_string(map.height) + "\" tilewidth=\"" +
      std::to_string(map.tileWidth) + "\" tileheight=\"" + std::to_string(map.tileHeight) +
      "\" infinite=\"0\">\n <tileset firstgid=\"1\" name=\"t\" tilewidth=\"16\" tileheight=\"16\" "
      "tilecount=\"4\"/>\n";
  for (const TileLayer& layer : map.tileLayers) {
    out += " <layer name=\"" + layer.name + "\" width=\"" + std::to_string(map.width) + "\" height=\"" +
           std::to_string(map.height) + "\">\n  <data encoding=\"csv\">";
    for (std::size_t i = 0; i < layer.gids.size(); ++i) out += (i ? "," : "") + std::to_string(layer.gids[i]);
    out += "</data>\n </layer>\n";
  }
  const bool group = map.groupOffsetX != 0 || map.groupOffsetY != 0;
  if (group)
    out += " <group name=\"group\" offsetx=\"" + number(map.groupOffsetX) + "\" offsety=\"" + number(map.groupOffsetY) +
           "\">\n";
  int id = 1;
  for (const ObjectLayer& layer : map.objectLayers) {
    out += " <objectgroup name=\"" + layer.name + "\" offsetx=\"" + number(layer.offsetX) + "\" offsety=\"" +
           number(layer.offsetY) + "\">\n";
    if (layer.collisionProperty)
      out += "  <properties><property name=\"collision\" type=\"bool\" value=\"true\"/></properties>\n";
    for (const Object& o : layer.objects) out += "  " + objectTmx(o, id++) + "\n";
    out += " </objectgroup>\n";
  }
  if (group) out += " </group>\n";
  return out + "</map>\n";
}

/// Whether the pixel point (px, py) of the map (layer and group offsets already taken
/// off) lies strictly inside the object, from the shape's definition in Tiled.
inline bool insideObject(const Object& o, double px, double py) {
  // Undo the clockwise (screen, y down) rotation about (x, y).
  const double radians = o.rotation * 3.14159265358979323846 / 180.0;
  const double dx = px - o.x, dy = py - o.y;
  const double u = std::cos(radians) * dx + std::sin(radians) * dy;
  const double v = -std::sin(radians) * dx + std::cos(radians) * dy;
  switch (o.shape) {
    case Shape::Rectangle: return u > 0 && u < o.width && v > 0 && v < o.height;
    case Shape::Ellipse: {
      const double a = o.width / 2, b = o.height / 2;
      const double eu = (u - a) / a, ev = (v - b) / b;
      return eu * eu + ev * ev < 1.0;
    }
    case Shape::Polygon: {  // crossing number
      bool in = false;
      for (std::size_t i = 0, j = o.points.size() - 1; i < o.points.size(); j = i++) {
        const auto [xi, yi] = o.points[i];
        const auto [xj, yj] = o.points[j];
        if ((yi > v) != (yj > v) && u < (xj - xi) * (v - yi) / (yj - yi) + xi) in = !in;
      }
      return in;
    }
    case Shape::Polyline:
    case Shape::Point: return false;
  }
  return false;
}

inline void writeFile(const std::string& path, const std::string& text) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  std::fwrite(text.data(), 1, text.size(), file);
  std::fclose(file);
}

}  // namespace sgrl::test::tiled_objects
