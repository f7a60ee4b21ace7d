// The viewer's request checks (editor_tools/serve/request_fields.h): what a request may
// carry, and the error each kind of bad value gets.
#include <gtest/gtest.h>

#include <limits>

#include "serve/request_fields.h"

namespace sgrl::serve {
namespace {

nlohmann::json parsed(const char* text) {
  Result<nlohmann::json> body = parseRequestObject(text);
  EXPECT_TRUE(body.ok()) << body.message();
  return body.ok() ? *body : nlohmann::json::object();
}

TEST(RequestFields, OnlyJsonObjectsAreRequests) {
  EXPECT_TRUE(parseRequestObject(R"({"x": 1})").ok());
  for (const char* bad : {"", "x", "{", "[1,2]", "3", "\"text\"", "null", "{\"x\": 1} trailing"}) {
    const Result<nlohmann::json> body = parseRequestObject(bad);
    EXPECT_FALSE(body.ok()) << bad;
  }
  EXPECT_NE(parseRequestObject("[1]").message().find("not an object"), std::string::npos);
}

TEST(RequestFields, NumbersMustBeThereBeNumbersAndBeFinite) {
  const nlohmann::json body = parsed(R"({"a": 2.5, "s": "2.5", "n": null, "big": 1e308})");
  ASSERT_TRUE(finiteField(body, "a").ok());
  EXPECT_EQ(*finiteField(body, "a"), 2.5);
  EXPECT_EQ(*finiteField(body, "big"), 1e308);
  EXPECT_NE(finiteField(body, "s").message().find("'s' is string"), std::string::npos);
  EXPECT_NE(finiteField(body, "n").message().find("'n' is null"), std::string::npos);
  EXPECT_NE(finiteField(body, "missing").message().find("'missing' is missing"), std::string::npos);
  // A value parsed as infinity (JSON has no NaN or infinity literals, but overflow gives one).
  nlohmann::json infinite = nlohmann::json::object();
  infinite["x"] = std::numeric_limits<double>::infinity();
  EXPECT_NE(finiteField(infinite, "x").message().find("not a finite number"), std::string::npos);
}

TEST(RequestFields, IntegersAreWholeAndWithinTheirLimits) {
  const nlohmann::json body =
      parsed(R"({"one": 1, "half": 1.5, "neg": -3, "huge": 18446744073709551615, "text": "1", "ten": 10})");
  EXPECT_EQ(*integerField(body, "one", 1, 10), 1);
  EXPECT_EQ(*integerField(body, "ten", 1, 10), 10);
  EXPECT_FALSE(integerField(body, "half", 1, 10).ok());
  EXPECT_FALSE(integerField(body, "text", 1, 10).ok());
  EXPECT_NE(integerField(body, "neg", 1, 10).message().find("is -3; expected a whole number from 1 to 10"),
            std::string::npos);
  EXPECT_FALSE(integerField(body, "huge", 1, 10).ok());  // beyond int64: must not wrap to -1
  EXPECT_FALSE(integerField(body, "ten", 1, 9).ok());
}

TEST(RequestFields, PointsMustLieInsideTheMap) {
  const MapBounds bounds{{0.0, 0.0}, {50.0, 40.0}};
  EXPECT_TRUE(pointField(parsed(R"({"x": 0, "y": 0})"), bounds).ok());
  const Result<Vec2> inside = pointField(parsed(R"({"x": 49.99, "y": 39.99})"), bounds);
  ASSERT_TRUE(inside.ok());
  EXPECT_EQ(inside->x, 49.99);
  // The far edges are outside ([min, max), as PhysicsScene::insideMap).
  EXPECT_NE(pointField(parsed(R"({"x": 50, "y": 1})"), bounds).message().find("'x' is 50, outside the map"),
            std::string::npos);
  EXPECT_NE(pointField(parsed(R"({"x": 1, "y": -0.001})"), bounds).message().find("'y'"), std::string::npos);
  EXPECT_FALSE(pointField(parsed(R"({"x": 1})"), bounds).ok());
}

TEST(RequestFields, BooleansAreOptionalButMustBeBooleans) {
  const nlohmann::json body = parsed(R"({"on": true, "text": "yes", "zero": 0})");
  ASSERT_TRUE(optionalBool(body, "on").ok());
  EXPECT_EQ(*optionalBool(body, "on"), std::optional<bool>(true));
  EXPECT_EQ(*optionalBool(body, "absent"), std::optional<bool>());
  EXPECT_FALSE(optionalBool(body, "text").ok());
  EXPECT_FALSE(optionalBool(body, "zero").ok());
}

TEST(RequestFields, QueryParametersAreWholeNumbersInRange) {
  EXPECT_EQ(*integerParameter("since", "", 0, 100, 7), 7);
  EXPECT_EQ(*integerParameter("since", "42", 0, 100, 7), 42);
  for (const char* bad : {"-1", "101", "4x", "x", " 4", "4.0", "99999999999999999999999"})
    EXPECT_FALSE(integerParameter("since", bad, 0, 100, 7).ok()) << bad;
  EXPECT_NE(integerParameter("since", "abc", 0, 100, 0).message().find("parameter 'since'"), std::string::npos);
}

}  // namespace
}  // namespace sgrl::serve
