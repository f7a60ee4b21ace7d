// Policy files: exact round trip, atomic writes, and errors that name file and field.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>

#include "sgrl/mdp.h"
#include "sgrl/sensors.h"
#include "test_paths.h"
#include "train/lspi.h"
#include "train/policy_json.h"

namespace sgrl::tools {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Weights that stress the number formatting: random bit patterns and edge values.
std::vector<double> awkwardWeights(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> w(n);
  const double edges[] = {
      0.0, -0.0, 0.1, 1.0 / 3.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, -1e-300, 123456789012345678.0,
      1.0};
  for (std::size_t i = 0; i < n; ++i) {
    if (i < std::size(edges)) {
      w[i] = edges[i];
      continue;
    }
    double x;
    do {
      x = std::bit_cast<double>(rng());
    } while (!std::isfinite(x));
    w[i] = x;
  }
  return w;
}

Policy oaPolicy(std::uint64_t seed) {
  return Policy::create(MdpKind::ObstacleAvoiding, oaBasisSpec(SensorSettings{}), 3, awkwardWeights(258, seed)).value();
}

std::string writeText(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = (fs::path(dir) / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(LspiPolicyJson, RoundTripIsExact) {
  const std::string dir = test::scratchDir("lspi_policy_json_roundtrip");
  for (const Policy& policy :
       {oaPolicy(1), Policy::create(MdpKind::SubgoalApproaching, saBasisSpec(), 3, awkwardWeights(45, 2)).value(),
        Policy::create(MdpKind::ObstacleAvoiding, oaBasisSpec(SensorSettings{}, OaSettings::paper()), 3,
                       awkwardWeights(252, 3))
            .value()}) {
    TrainingInfo info;
    info.seed = std::numeric_limits<std::uint64_t>::max();
    info.samples = 60000;
    info.iterations = 4;
    info.maxIterations = 20;
    info.converged = true;
    info.finalWeightChange = 3.0000000000000004e-05;
    info.lambda = navigationRidge(60000);
    info.gamma = 0.9;
    info.epsilon = 1e-4;
    info.reward = "concise+penalty";
    info.map = "random 5 % obstacles, 50 x 50";
    info.details["penalty"] = 0.1;
    const std::string path = (fs::path(dir) / "policy.json").string();
    ASSERT_TRUE(writePolicyJson(path, policy, &info).ok());
    EXPECT_FALSE(fs::exists(path + ".tmp"));
    const Result<PolicyFile> read = readPolicyJson(path);
    ASSERT_TRUE(read.ok()) << read.message();
    EXPECT_EQ(read->policy.mdp(), policy.mdp());
    EXPECT_EQ(read->policy.basisSpec(), policy.basisSpec());
    ASSERT_EQ(read->policy.weights().size(), policy.weights().size());
    EXPECT_EQ(
        std::memcmp(read->policy.weights().data(), policy.weights().data(), policy.weights().size() * sizeof(double)),
        0);
    ASSERT_TRUE(read->training.has_value());
    EXPECT_EQ(read->training->seed, info.seed);
    EXPECT_EQ(read->training->samples, info.samples);
    EXPECT_EQ(read->training->iterations, 4);
    EXPECT_EQ(read->training->maxIterations, 20);
    EXPECT_TRUE(read->training->converged);
    EXPECT_EQ(read->training->finalWeightChange, info.finalWeightChange);
    EXPECT_EQ(read->training->lambda, info.lambda);
    EXPECT_EQ(read->training->reward, info.reward);
    EXPECT_EQ(read->training->map, info.map);
    EXPECT_EQ(read->training->details.at("penalty").get<double>(), 0.1);
    // Same decisions after the round trip.
    const double s[] = {0.9, 2.0, 4.5, 1.1, 0.6, 3.0};
    const double sa[] = {3.0, -0.7};
    const std::span<const double> raw =
        policy.mdp() == MdpKind::ObstacleAvoiding ? std::span<const double>(s) : std::span<const double>(sa);
    EXPECT_EQ(read->policy.greedyAction(raw, Action::Left).value(), policy.greedyAction(raw, Action::Left).value());
  }
}

TEST(LspiPolicyJson, DocumentHasTheDocumentedShape) {
  const json doc = json(policyToJson(oaPolicy(4)));
  EXPECT_EQ(policyToJson(oaPolicy(4)).begin().key(), "format");  // documented field order
  EXPECT_EQ(doc.at("format"), "sgrl-policy");
  EXPECT_EQ(doc.at("version"), 1);
  EXPECT_EQ(doc.at("mdp"), "oa");
  EXPECT_EQ(doc.at("basis").at("kind"), "polynomial");
  EXPECT_EQ(doc.at("basis").at("order"), 3);
  EXPECT_EQ(doc.at("basis").at("state_features"), 86);
  EXPECT_EQ(doc.at("basis").at("inputs").size(), 6u);
  EXPECT_EQ(doc.at("basis").at("extra_features"), json({"previous_action_left", "previous_action_right"}));
  EXPECT_EQ(doc.at("actions"), json({"forward", "left", "right"}));
  ASSERT_EQ(doc.at("weights").size(), 3u);
  EXPECT_EQ(doc.at("weights")[2].size(), 86u);
  EXPECT_FALSE(doc.contains("training"));
}

TEST(LspiPolicyJson, OverwritesAtomically) {
  const std::string dir = test::scratchDir("lspi_policy_json_overwrite");
  const std::string path = (fs::path(dir) / "p.json").string();
  ASSERT_TRUE(writePolicyJson(path, oaPolicy(5)).ok());
  const Policy second = oaPolicy(6);
  ASSERT_TRUE(writePolicyJson(path, second).ok());
  const Result<PolicyFile> read = readPolicyJson(path);
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(read->policy.weights()[20], second.weights()[20]);
  EXPECT_FALSE(read->training.has_value());
  const Status bad = writePolicyJson((fs::path(dir) / "missing" / "p.json").string(), second);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("missing/p.json"), std::string::npos) << bad.message();
}

// Each broken document must give an error naming the file and the field.
TEST(LspiPolicyJson, BadFilesNameFileAndField) {
  const std::string dir = test::scratchDir("lspi_policy_json_bad");
  const json good = json(policyToJson(oaPolicy(7)));
  struct Case {
    const char* name;
    std::function<void(json&)> breakIt;
    const char* field;
  };
  const std::vector<Case> cases = {
      {"format", [](json& d) { d["format"] = "other"; }, "'format'"},
      {"version", [](json& d) { d["version"] = 2; }, "'version'"},
      {"mdp", [](json& d) { d["mdp"] = "xy"; }, "'mdp'"},
      {"no_order", [](json& d) { d["basis"].erase("order"); }, "'basis.order'"},
      {"order_type", [](json& d) { d["basis"]["order"] = "three"; }, "'basis.order'"},
      {"kind", [](json& d) { d["basis"]["kind"] = "rbf"; }, "'basis.kind'"},
      {"scale", [](json& d) { d["basis"]["inputs"][2]["scale"] = 0; }, "'basis.inputs[2].scale'"},
      {"extra", [](json& d) { d["basis"]["extra_features"][1] = "was_forward"; }, "'basis.extra_features[1]'"},
      {"state_features", [](json& d) { d["basis"]["state_features"] = 84; }, "'basis.state_features'"},
      {"actions", [](json& d) { d["actions"][1] = "right"; }, "'actions[1]'"},
      {"weights_count", [](json& d) { d["weights"][1].erase(0); }, "'weights[1]'"},
      {"weight_type", [](json& d) { d["weights"][0][3] = "x"; }, "'weights[0][3]'"},
      {"blocks", [](json& d) { d["weights"].erase(2); }, "'weights'"},
      {"unknown", [](json& d) { d["wieghts"] = 1; }, "'wieghts'"},
      {"training",
       [](json& d) {
         d["training"] = {{"seed", -3}};
       },
       "'training.seed'"},
      {"inputs", [](json& d) { d["basis"]["inputs"].erase(5); }, "'basis.inputs'"},
  };
  for (const Case& c : cases) {
    json doc = good;
    c.breakIt(doc);
    const std::string path = writeText(dir, std::string(c.name) + ".json", doc.dump());
    const Result<PolicyFile> read = readPolicyJson(path);
    ASSERT_FALSE(read.ok()) << c.name;
    EXPECT_NE(read.message().find(path), std::string::npos) << c.name << ": " << read.message();
    EXPECT_NE(read.message().find(c.field), std::string::npos) << c.name << ": " << read.message();
  }
}

TEST(LspiPolicyJson, MissingAndMalformedFiles) {
  const std::string dir = test::scratchDir("lspi_policy_json_malformed");
  const std::string missing = (fs::path(dir) / "nope.json").string();
  const Result<PolicyFile> none = readPolicyJson(missing);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.message().find(missing), std::string::npos);
  EXPECT_NE(none.message().find("cannot open"), std::string::npos);
  // 1e999 is valid JSON syntax but overflows a double: nlohmann throws out_of_range
  // there, not parse_error (found by fuzz_policy_json).
  for (const char* text : {"", "{", "[1, 2]", "{\"format\": \"sgrl-policy\",}", "nul", "{\"version\": 1e999}"}) {
    const std::string path = writeText(dir, "broken.json", text);
    const Result<PolicyFile> read = readPolicyJson(path);
    ASSERT_FALSE(read.ok()) << text;
    EXPECT_NE(read.message().find(path), std::string::npos) << read.message();
  }
}

}  // namespace
}  // namespace sgrl::tools
