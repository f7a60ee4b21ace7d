#pragma once
// Test-side writer of Tiled maps (JSON and TMX) in every encoding, written from the
// Tiled format documentation independently of the importer.
#include <zlib.h>
#include <zstd.h>

#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sgrl::test::tiled {

enum class Encoding { Csv, Base64, Zlib, Gzip, Zstd, XmlTiles /* TMX only */ };

inline const char* encodingName(Encoding e) {
  switch (e) {
    case Encoding::Csv: return "csv";
    case Encoding::Base64: return "base64";
    case Encoding::Zlib: return "base64+zlib";
    case Encoding::Gzip: return "base64+gzip";
    case Encoding::Zstd: return "base64+zstd";
    case Encoding::XmlTiles: return "xml-tiles";
  }
  return "?";
}

inline std::string compressionName(Encoding e) {
  return e == Encoding::Zlib ? "zlib" : e == Encoding::Gzip ? "gzip" : e == Encoding::Zstd ? "zstd" : "";
}

inline std::string base64(const std::string& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 2]);
    out += alphabet[(n >> 18) & 63];
    out += alphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[n & 63] : '=';
  }
  return out;
}

inline std::string littleEndian(const std::vector<std::uint32_t>& gids) {
  std::string bytes;
  for (std::uint32_t g : gids)
    for (int b = 0; b < 4; ++b) bytes += static_cast<char>((g >> (8 * b)) & 0xFF);
  return bytes;
}

inline std::string deflateBytes(const std::string& raw, bool gzip) {
  z_stream s{};
  deflateInit2(&s, 9, Z_DEFLATED, gzip ? 16 + 15 : 15, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&s, static_cast<uLong>(raw.size())) + 64, '\0');
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
  s.avail_in = static_cast<uInt>(raw.size());
  s.next_out = reinterpret_cast<Bytef*>(out.data());
  s.avail_out = static_cast<uInt>(out.size());
  deflate(&s, Z_FINISH);
  out.resize(s.total_out);
  deflateEnd(&s);
  return out;
}

inline std::string zstdBytes(const std::string& raw) {
  std::string out(ZSTD_compressBound(raw.size()), '\0');
  out.resize(ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), 3));
  return out;
}

/// Binary payload (before base64) of GIDs under a compression.
inline std::string packed(const std::vector<std::uint32_t>& gids, Encoding e) {
  const std::string raw = littleEndian(gids);
  if (e == Encoding::Zlib) return deflateBytes(raw, false);
  if (e == Encoding::Gzip) return deflateBytes(raw, true);
  if (e == Encoding::Zstd) return zstdBytes(raw);
  return raw;
}

inline std::string csvText(const std::vector<std::uint32_t>& gids, int width) {
  std::string out = "\n";
  for (std::size_t i = 0; i < gids.size(); ++i) {
    out += std::to_string(gids[i]);
    if (i + 1 < gids.size()) out += ",";
    if ((i + 1) % static_cast<std::size_t>(width) == 0) out += "\n";
  }
  return out;
}

/// One tile layer: GIDs row by row from the top, covering [x, x+w) x [y, y+h) in Tiled tiles.
struct Layer {
  std::string name;
  bool collisionProperty = false;
  int x = 0, y = 0, width = 0, height = 0;
  std::vector<std::uint32_t> gids;
};

struct Tileset {
  int firstGid = 1;
  std::vector<int> collisionTiles;  ///< local ids with collision=true
  int tileCount = 4;
  std::string externalSource;  ///< if set, the map references this file instead of embedding
};

struct Map {
  int width = 0, height = 0;  ///< finite size (ignored when infinite)
  bool infinite = false;
  int chunkSize = 16;
  std::vector<Tileset> tilesets;
  std::vector<Layer> layers;
};

// Chunks of a layer: chunkSize squares aligned to multiples of chunkSize (may be negative).
struct Chunk {
  int x, y, width, height;
  std::vector<std::uint32_t> gids;
};

inline int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

inline std::vector<Chunk> chunksOf(const Layer& layer, int size) {
  std::vector<Chunk> chunks;
  for (int cy = floorDiv(layer.y, size) * size; cy < layer.y + layer.height; cy += size)
    for (int cx = floorDiv(layer.x, size) * size; cx < layer.x + layer.width; cx += size) {
      Chunk chunk{cx, cy, size, size, std::vector<std::uint32_t>(static_cast<std::size_t>(size * size), 0)};
      for (int r = 0; r < size; ++r)
        for (int c = 0; c < size; ++c) {
          const int lx = cx + c - layer.x, ly = cy + r - layer.y;
          if (lx >= 0 && ly >= 0 && lx < layer.width && ly < layer.height)
            chunk.gids[static_cast<std::size_t>(r * size + c)] =
                layer.gids[static_cast<std::size_t>(ly * layer.width + lx)];
        }
      chunks.push_back(std::move(chunk));
    }
  return chunks;
}

// A finite map's layer always covers the whole map: place the layer's tiles in it.
inline std::vector<std::uint32_t> fullGids(const Layer& layer, const Map& map) {
  std::vector<std::uint32_t> gids(static_cast<std::size_t>(map.width * map.height), 0);
  for (int r = 0; r < layer.height; ++r)
    for (int c = 0; c < layer.width; ++c)
      gids[static_cast<std::size_t>((layer.y + r) * map.width + layer.x + c)] =
          layer.gids[static_cast<std::size_t>(r * layer.width + c)];
  return gids;
}

inline nlohmann::json jsonProperties(bool collision) {
  return nlohmann::json::array({{{"name", "collision"}, {"type", "bool"}, {"value", collision}}});
}

inline nlohmann::json jsonData(const std::vector<std::uint32_t>& gids, Encoding e) {
  if (e == Encoding::Csv) return nlohmann::json(gids);
  return base64(packed(gids, e));
}

inline nlohmann::json jsonTilesetBody(const Tileset& t) {
  nlohmann::json tiles = nlohmann::json::array();
  for (int id = 0; id < t.tileCount; ++id) {
    const bool collision = std::find(t.collisionTiles.begin(), t.collisionTiles.end(), id) != t.collisionTiles.end();
    tiles.push_back({{"id", id}, {"properties", jsonProperties(collision)}});
  }
  return {{"name", "tiles"},          {"tilewidth", 16},        {"tileheight", 16},
          {"tilecount", t.tileCount}, {"columns", t.tileCount}, {"tiles", tiles}};
}

inline std::string toJson(const Map& map, Encoding e) {
  nlohmann::json root = {
      {"type", "map"},    {"orientation", "orthogonal"}, {"renderorder", "right-down"}, {"tilewidth", 16},
      {"tileheight", 16}, {"infinite", map.infinite},    {"width", map.width},          {"height", map.height},
      {"version", "1.10"}};
  root["tilesets"] = nlohmann::json::array();
  for (const Tileset& t : map.tilesets) {
    if (!t.externalSource.empty()) {
      root["tilesets"].push_back({{"firstgid", t.firstGid}, {"source", t.externalSource}});
    } else {
      nlohmann::json body = jsonTilesetBody(t);
      body["firstgid"] = t.firstGid;
      root["tilesets"].push_back(body);
    }
  }
  root["layers"] = nlohmann::json::array();
  int id = 1;
  for (const Layer& layer : map.layers) {
    nlohmann::json l = {{"type", "tilelayer"},
                        {"id", id++},
                        {"name", layer.name},
                        {"opacity", 1},
                        {"visible", true},
                        {"x", 0},
                        {"y", 0}};
    if (layer.collisionProperty) l["properties"] = jsonProperties(true);
    if (e != Encoding::Csv) l["encoding"] = "base64";
    if (!compressionName(e).empty()) l["compression"] = compressionName(e);
    if (!map.infinite) {
      l["width"] = map.width;
      l["height"] = map.height;
      l["data"] = jsonData(fullGids(layer, map), e);
    } else {
      l["startx"] = layer.x;
      l["starty"] = layer.y;
      l["chunks"] = nlohmann::json::array();
      for (const Chunk& c : chunksOf(layer, map.chunkSize))
        l["chunks"].push_back(
            {{"x", c.x}, {"y", c.y}, {"width", c.width}, {"height", c.height}, {"data", jsonData(c.gids, e)}});
    }
    root["layers"].push_back(l);
  }
  return root.dump(1);
}

inline std::string tmxProperties(bool collision) {
  return std::string("<properties><property name=\"collision\" type=\"bool\" value=\"") +
         (collision ? "true" : "false") + "\"/></properties>";
}

inline std::string tmxTilesetBody(const Tileset& t) {
  std::string out;
  for (int id = 0; id < t.tileCount; ++id) {
    const bool collision = std::find(t.collisionTiles.begin(), t.collisionTiles.end(), id) != t.collisionTiles.end();
    out += "  <tile id=\"" + std::to_string(id) + "\">" + tmxProperties(collision) + "</tile>\n";
  }
  return out;
}

inline std::string tmxData(const std::vector<std::uint32_t>& gids, int width, Encoding e) {
  if (e == Encoding::Csv) return csvText(gids, width);
  if (e == Encoding::XmlTiles) {
    std::string out = "\n";
    for (std::uint32_t g : gids) out += g == 0 ? "<tile/>" : "<tile gid=\"" + std::to_string(g) + "\"/>";
    return out + "\n";
  }
  return "\n   " + base64(packed(gids, e)) + "\n  ";
}

inline std::string dataAttributes(Encoding e) {
  if (e == Encoding::XmlTiles) return "";
  if (e == Encoding::Csv) return " encoding=\"csv\"";
  std::string out = " encoding=\"base64\"";
  if (!compressionName(e).empty()) out += " compression=\"" + compressionName(e) + "\"";
  return out;
}

inline std::string toTmx(const Map& map, Encoding e) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<map version=\"1.10\" orientation=\"orthogonal\" "
      "renderorder=\"right-down\" width=\"" +
      std::to_string(map.width) + "\" height=\"" + std::to_string(map.height) +
      "\" tilewidth=\"16\" tileheight=\"16\" infinite=\"" + (map.infinite ? "1" : "0") + "\">\n";
  for (const Tileset& t : map.tilesets) {
    if (!t.externalSource.empty())
      out += " <tileset firstgid=\"" + std::to_string(t.firstGid) + "\" source=\"" + t.externalSource + "\"/>\n";
    else
      out += " <tileset firstgid=\"" + std::to_string(t.firstGid) +
             "\" name=\"tiles\" tilewidth=\"16\" tileheight=\"16\" tilecount=\"" + std::to_string(t.tileCount) +
             "\">\n" + tmxTilesetBody(t) + " </tileset>\n";
  }
  int id = 1;
  for (const Layer& layer : map.layers) {
    out += " <layer id=\"" + std::to_string(id++) + "\" name=\"" + layer.name + "\" width=\"" +
           std::to_string(map.infinite ? layer.width : map.width) + "\" height=\"" +
           std::to_string(map.infinite ? layer.height : map.height) + "\">\n";
    if (layer.collisionProperty) out += "  " + tmxProperties(true) + "\n";
    out += "  <data" + dataAttributes(e) + ">";
    if (!map.infinite) {
      out += tmxData(fullGids(layer, map), map.width, e);
    } else {
      for (const Chunk& c : chunksOf(layer, map.chunkSize))
        out += "\n   <chunk x=\"" + std::to_string(c.x) + "\" y=\"" + std::to_string(c.y) + "\" width=\"" +
               std::to_string(c.width) + "\" height=\"" + std::to_string(c.height) + "\">" +
               tmxData(c.gids, c.width, e) + "</chunk>";
    }
    out += "</data>\n </layer>\n";
  }
  return out + "</map>\n";
}

inline std::string tsjText(const Tileset& t) {
  nlohmann::json body = jsonTilesetBody(t);
  body["type"] = "tileset";
  return body.dump(1);
}

inline std::string tsxText(const Tileset& t) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<tileset version=\"1.10\" name=\"tiles\" tilewidth=\"16\" "
         "tileheight=\"16\" tilecount=\"" +
         std::to_string(t.tileCount) + "\" columns=\"4\">\n" + tmxTilesetBody(t) + "</tileset>\n";
}

inline void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace sgrl::test::tiled
