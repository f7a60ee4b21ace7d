// Bad Tiled input: every failure is an Error naming the file and the field at fault.
#include <gtest/gtest.h>

#include <string>

#include "import/import_map.h"
#include "import/tiled_import.h"
#include "test_paths.h"
#include "tiled_writer.h"

namespace {

namespace tiled = sgrl::test::tiled;
using nlohmann::json;
using sgrl::tools::importMap;

const std::vector<std::uint32_t> kGids = {1, 0, 2, 0, 0, 1};  // 3 x 2

json goodJson() {
  return json::parse(R"({"type":"map","orientation":"orthogonal","width":3,"height":2,"infinite":false,
    "tilesets":[{"firstgid":1,"tiles":[{"id":0,"properties":[{"name":"collision","type":"bool","value":true}]}]}],
    "layers":[{"type":"tilelayer","name":"ground","width":3,"height":2,"data":[1,0,2,0,0,1]}]})");
}

void expectJsonError(const std::string& text, const std::string& fragment, const std::string& name) {
  const std::string path = sgrl::test::scratchDir("tiled_bad_json_" + name) + "/bad.tmj";
  tiled::writeFile(path, text);
  auto imported = importMap(path);
  ASSERT_FALSE(imported.ok()) << name << " accepted";
  EXPECT_NE(imported.message().find(path), std::string::npos) << imported.message();
  EXPECT_NE(imported.message().find(fragment), std::string::npos) << name << ": " << imported.message();
}

json withLayerData(const json& data, const std::string& compression) {
  json j = goodJson();
  j["layers"][0]["encoding"] = "base64";
  if (!compression.empty()) j["layers"][0]["compression"] = compression;
  j["layers"][0]["data"] = data;
  return j;
}

TEST(TiledBadInput, JsonErrorsNameFileAndField) {
  ASSERT_TRUE(sgrl::tools::parseTiledJson(goodJson().dump(), "good.tmj", {}).ok());
  const std::string good = goodJson().dump();
  expectJsonError(good.substr(0, good.size() / 2), "not valid JSON", "truncated");
  expectJsonError("", "not valid JSON", "empty");
  expectJsonError("[1, 2]", "top level", "array");
  {
    json j = goodJson();
    j.erase("width");
    expectJsonError(j.dump(), "field 'width'", "no_width");
  }
  {
    json j = goodJson();
    j["height"] = "two";
    expectJsonError(j.dump(), "field 'height'", "string_height");
  }
  {
    json j = goodJson();
    j["width"] = 0;
    expectJsonError(j.dump(), "width/height", "zero_width");
  }
  {
    json j = goodJson();
    j.erase("layers");
    expectJsonError(j.dump(), "field 'layers'", "no_layers");
  }
  {
    json j = goodJson();
    j["layers"] = json::array();
    expectJsonError(j.dump(), "no tile layer", "empty_layers");
  }
  {
    json j = goodJson();
    j["layers"][0].erase("data");
    expectJsonError(j.dump(), "layers[0] 'ground', field 'data'", "no_data");
  }
  {
    json j = goodJson();
    j["layers"][0]["data"] = {1, 2};
    expectJsonError(j.dump(), "has 2 tiles; expected width x height = 6", "short_csv");
  }
  {
    json j = goodJson();
    j["layers"][0]["data"][1] = -4;
    expectJsonError(j.dump(), "field 'data'[1]", "negative_gid");
  }
  {
    json j = goodJson();
    j["layers"][0]["width"] = 4;
    expectJsonError(j.dump(), "'width'/'height'", "layer_size");
  }
  {
    json j = goodJson();
    j["layers"][0]["type"] = "tiles";
    expectJsonError(j.dump(), "field 'type'", "layer_type");
  }
  {
    json j = goodJson();
    j["orientation"] = "isometric";
    expectJsonError(j.dump(), "field 'orientation'", "iso");
  }
  {
    json j = goodJson();
    j["tilesets"][0].erase("firstgid");
    expectJsonError(j.dump(), "tilesets[0], field 'firstgid'", "no_firstgid");
  }
  {
    json j = goodJson();
    j["tilesets"][0] = {{"firstgid", 1}, {"source", "absent.tsj"}};
    expectJsonError(j.dump(), "tilesets[0], field 'source'", "missing_tsj");
  }
  {
    json j = goodJson();
    j["infinite"] = true;
    expectJsonError(j.dump(), "field 'chunks'", "no_chunks");
  }
  {
    json j = goodJson();
    j["infinite"] = true;
    j["layers"][0]["chunks"] = json::array();
    expectJsonError(j.dump(), "no chunks", "empty_chunks");
  }
  {
    json j = goodJson();
    j["infinite"] = true;
    j["layers"][0]["chunks"] = json::array({{{"x", 0}, {"y", 0}, {"width", 16}, {"height", 16}, {"data", {1, 2}}}});
    expectJsonError(j.dump(), "chunks[0], field 'data'", "chunk_size");
  }
  {
    json j = goodJson();
    j["infinite"] = true;
    j["layers"][0]["chunks"] = json::array({{{"x", 0}, {"y", 0}, {"width", -16}, {"height", 16}, {"data", {1}}}});
    expectJsonError(j.dump(), "chunks[0]", "chunk_negative");
  }

  const std::string raw = tiled::littleEndian(kGids);
  expectJsonError(withLayerData("AQAA!AAA", "").dump(), "invalid base64 character '!'", "b64_char");
  expectJsonError(withLayerData("AQA", "").dump(), "multiple of 4", "b64_length");
  expectJsonError(withLayerData(tiled::base64(raw.substr(0, 20)), "").dump(), "holds 20 bytes; expected 24",
                  "b64_size");
  expectJsonError(withLayerData(tiled::base64(tiled::deflateBytes(raw.substr(0, 16), false)), "zlib").dump(),
                  "decompresses to 16 bytes; expected 24", "zlib_short");
  expectJsonError(withLayerData(tiled::base64(tiled::deflateBytes(raw + raw, false)), "zlib").dump(),
                  "decompresses to more than 24", "zlib_long");
  expectJsonError(withLayerData(tiled::base64(tiled::zstdBytes(raw.substr(0, 12))), "zstd").dump(),
                  "decompresses to 12 bytes; expected 24", "zstd_short");
  {
    const std::string gz = tiled::deflateBytes(raw, true);
    expectJsonError(withLayerData(tiled::base64(gz.substr(0, gz.size() - 12)), "gzip").dump(), "gzip data is truncated",
                    "gzip_cut");
    const std::string zs = tiled::zstdBytes(raw);
    expectJsonError(withLayerData(tiled::base64(zs.substr(0, zs.size() - 3)), "zstd").dump(), "zstd data", "zstd_cut");
  }
  expectJsonError(withLayerData(tiled::base64("not zlib at all!"), "zlib").dump(), "zlib data is corrupt",
                  "zlib_garbage");
  expectJsonError(withLayerData(tiled::base64(raw), "lz4").dump(), "compression 'lz4'", "lz4");
  {
    json j = withLayerData(tiled::base64(raw), "");
    j["layers"][0]["encoding"] = "csv";
    expectJsonError(j.dump(), "field 'encoding'", "string_csv");
  }
}

const std::string kGoodTmx = R"(<?xml version="1.0"?>
<map orientation="orthogonal" width="3" height="2" infinite="0">
 <tileset firstgid="1" name="t"><tile id="0"><properties><property name="collision" type="bool" value="true"/></properties></tile></tileset>
 <layer name="ground" width="3" height="2">
  <data encoding="csv">1,0,2,
0,0,1</data>
 </layer>
</map>
)";

void expectTmxError(const std::string& text, const std::string& fragment, const std::string& name) {
  const std::string path = sgrl::test::scratchDir("tiled_bad_tmx_" + name) + "/bad.tmx";
  tiled::writeFile(path, text);
  auto imported = importMap(path);
  ASSERT_FALSE(imported.ok()) << name << " accepted";
  EXPECT_NE(imported.message().find(path), std::string::npos) << imported.message();
  EXPECT_NE(imported.message().find(fragment), std::string::npos) << name << ": " << imported.message();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

std::string tmxWithData(const std::string& attributes, const std::string& body) {
  return replaced(replaced(kGoodTmx, "<data encoding=\"csv\">", "<data" + attributes + ">"), "1,0,2,\n0,0,1", body);
}

TEST(TiledBadInput, TmxErrorsNameFileAndField) {
  {
    auto ok = sgrl::tools::parseTiledTmx(kGoodTmx, "good.tmx", {});
    ASSERT_TRUE(ok.ok()) << ok.message();
    EXPECT_EQ(ok->blockedCount(), 2u);  // gid 1 (tile 0) has collision=true, gid 2 does not
  }
  expectTmxError(kGoodTmx.substr(0, kGoodTmx.size() / 2), "not valid XML", "truncated");
  expectTmxError("<tileset/>", "<map> root", "tileset_root");
  expectTmxError(replaced(kGoodTmx, " width=\"3\" height=\"2\" infinite", " height=\"2\" infinite"),
                 "line 2 <map>, attribute 'width'", "no_width");
  expectTmxError(replaced(kGoodTmx, "orthogonal", "hexagonal"), "attribute 'orientation'", "hex");
  expectTmxError(replaced(kGoodTmx, "firstgid=\"1\"", "firstgid=\"x\""), "attribute 'firstgid'", "bad_firstgid");
  expectTmxError(replaced(kGoodTmx, "<layer name=\"ground\" width=\"3\"", "<layer name=\"ground\" width=\"5\""),
                 "attributes 'width'/'height'", "layer_size");
  expectTmxError(tmxWithData(" encoding=\"csv\"", "1,0,2"), "line 5 <data>: CSV data has 3 tiles", "short_csv");
  expectTmxError(tmxWithData(" encoding=\"csv\"", "1,0,x,0,0,1"), "CSV item 3 'x'", "csv_word");
  expectTmxError(tmxWithData(" encoding=\"xml\"", "1"), "attribute 'encoding'", "xml_encoding");
  expectTmxError(tmxWithData("", "<tile gid=\"1\"/>"), "1 <tile> elements", "few_tiles");
  expectTmxError(tmxWithData("", "<tile/><tile/><tile/><tile/><tile/><tile/><tile/>"), "more <tile> elements",
                 "many_tiles");
  expectTmxError(replaced(kGoodTmx, "<data encoding=\"csv\">1,0,2,\n0,0,1</data>", ""), "has no <data>", "no_data");
  const std::string raw = tiled::littleEndian(kGids);
  expectTmxError(tmxWithData(" encoding=\"base64\"", "AQAA%AAA"), "invalid base64", "b64_char");
  expectTmxError(tmxWithData(" encoding=\"base64\" compression=\"zlib\"",
                             tiled::base64(tiled::deflateBytes(raw.substr(4), false))),
                 "decompresses to 20 bytes; expected 24", "zlib_short");
  expectTmxError(tmxWithData(" encoding=\"base64\" compression=\"zstd\"", tiled::base64(raw)), "zstd data is corrupt",
                 "zstd_garbage");
  expectTmxError(tmxWithData(" encoding=\"base64\" compression=\"brotli\"", tiled::base64(raw)), "compression 'brotli'",
                 "brotli");
  expectTmxError(replaced(replaced(kGoodTmx, "infinite=\"0\"", "infinite=\"1\""), "1,0,2,\n0,0,1",
                          "<chunk x=\"0\" y=\"0\" width=\"2\">1,2</chunk>"),
                 "attribute 'height'", "chunk_no_height");
  expectTmxError(
      replaced(kGoodTmx, "<tileset firstgid=\"1\" name=\"t\">", "<tileset firstgid=\"1\" source=\"gone.tsx\">"),
      "attribute 'source'", "missing_tsx");
}

}  // namespace
