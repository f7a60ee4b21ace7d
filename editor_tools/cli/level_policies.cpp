#include "level_policies.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <utility>

#include "route_pairs.h"
#include "scene_run.h"
#include "sgrl/detail/message_number.h"
#include "train/training.h"

namespace sgrl::cli {
namespace {

Status outOfRange(const char* flag, double value, const char* limits) {
  return Error{std::string(flag) + " " + detail::messageNumber(value) + " is not valid; expected " + limits};
}

/// The agent the routes are driven with.
AgentOptions evaluationAgent(const LevelTrainingSettings& settings, double radius) {
  AgentOptions agent;
  agent.radius = radius;
  return settings.tightAgent ? withTightSpaces(agent) : agent;
}

/// Drives the seeded routes on asset and scores them.
Result<PolicyCandidate> evaluate(const std::shared_ptr<const NavAsset>& asset, const LevelTrainingSettings& settings,
                                 double radius, std::string source) {
  const Grid& planning = asset->planningGrid();
  const std::vector<Cell> component = cellsThatFit(largestComponent(planning), asset->distanceMap(), radius);
  // Routes across a third of the largest region, so that they pass corridors and doors.
  RoutePairDraws spanProbe(planning, component, 0.0, 1);
  RoutePairDraws draws(planning, component, spanProbe.span() / 3.0, 1);
  PolicyCandidate candidate;
  candidate.source = std::move(source);
  double switching = 0.0;
  for (int i = 0; i < settings.routes; ++i) {
    Result<RoutePair> pair = draws.next();
    if (!pair) return Error{"--train-policies: cannot draw evaluation routes on the level: " + pair.message()};
    tools::ObstacleDropSettings drop;
    drop.count = settings.obstacles;
    drop.halfWidth = drop.halfHeight = radius;
    drop.passageWidth = 4.0 * radius;  // two agent diameters beside each box
    drop.seed = routeSeed(1, static_cast<std::size_t>(i));
    Result<RouteRun> run = runRoute(asset, {pair->from, pair->to, evaluationAgent(settings, radius), drop});
    if (!run) return Error{"--train-policies: evaluation route " + std::to_string(i) + ": " + run.message()};
    candidate.arrived += run->arrived();
    candidate.blockedMoves += run->final.blockedMoves;
    switching += run->switchingFrequency();
  }
  candidate.meanSwitching = switching / settings.routes;
  return candidate;
}

/// True when a scores better than b (ties: neither).
bool better(const PolicyCandidate& a, const PolicyCandidate& b) {
  if (a.arrived != b.arrived) return a.arrived > b.arrived;
  if (a.blockedMoves != b.blockedMoves) return a.blockedMoves < b.blockedMoves;
  return a.meanSwitching < b.meanSwitching;
}

}  // namespace

Status LevelTrainingSettings::validate() const {
  if (seeds < 1 || seeds > 64) return outOfRange("--seeds", seeds, "1 to 64 trainings");
  if (samples < 100 || samples > 10'000'000)
    return outOfRange("--train-samples", static_cast<double>(samples), "100 to 10,000,000 samples");
  if (routes < 1 || routes > 1000) return outOfRange("--train-routes", routes, "1 to 1000 routes");
  if (obstacles < 0 || obstacles > 20) return outOfRange("--train-obstacles", obstacles, "0 to 20 boxes per route");
  return {};
}

Result<LevelPolicyChoice> chooseLevelPolicy(const tools::BakeOptions& bake, const NavAsset& baked,
                                            const LevelTrainingSettings& settings, tools::TerminalProgress& progress) {
  if (Status s = settings.validate(); !s) return s.error();
  const double radius = baked.alert().robotRadius;  // the size the level was baked for
  LevelPolicyChoice choice;
  std::vector<NavPolicy> policies{baked.oaPolicy()};
  progress.update("train-policies: evaluating the bake's own OA policy ...");
  Result<PolicyCandidate> own = evaluate(std::make_shared<const NavAsset>(baked), settings, radius, "bake");
  if (!own) return own.error();
  choice.candidates.push_back(*own);

  tools::TrainingSettings training;
  training.mdp = MdpKind::ObstacleAvoiding;
  training.sampling.sampleCount = settings.samples;
  training.sampling.robot.radius = radius;
  for (int seed = 1; seed <= settings.seeds; ++seed) {
    const std::string label = "train-policies: seed " + std::to_string(seed) + "/" + std::to_string(settings.seeds);
    tools::TrainingProgress callbacks;
    callbacks.sampling = [&](std::size_t done, std::size_t total) {
      progress.update(label + ": sampling " + std::to_string(done * 100 / total) + " %");
    };
    callbacks.iteration = [&](int iteration, double) {
      progress.update(label + ": LSPI iteration " + std::to_string(iteration));
    };
    Result<tools::TrainingOutcome> trained =
        tools::trainPolicy(baked.grid(), "the level itself", training, static_cast<std::uint64_t>(seed), callbacks);
    if (!trained) return Error{"--train-policies: training seed " + std::to_string(seed) + ": " + trained.message()};
    NavPolicy policy = tools::toNavPolicy({trained->policy, trained->info});
    tools::BakeOptions variant = bake;
    variant.oaPolicy = policy;
    variant.oaPolicyName = "trained on the level, seed " + std::to_string(seed);
    Result<tools::BakeOutput> rebuilt = tools::bakeLevel(variant);
    if (!rebuilt) return Error{"--train-policies: " + rebuilt.message()};
    progress.update(label + ": driving " + std::to_string(settings.routes) + " routes ...");
    Result<PolicyCandidate> scored = evaluate(std::make_shared<const NavAsset>(std::move(rebuilt->asset)), settings,
                                              radius, "level seed " + std::to_string(seed));
    if (!scored) return scored.error();
    choice.candidates.push_back(*scored);
    policies.push_back(std::move(policy));
  }
  for (std::size_t i = 1; i < choice.candidates.size(); ++i)
    if (better(choice.candidates[i], choice.candidates[choice.chosen])) choice.chosen = i;
  choice.oa = policies[choice.chosen];

  nlohmann::ordered_json record;
  record["mdp"] = "oa";
  record["seeds"] = settings.seeds;
  record["samples"] = settings.samples;
  record["routes"] = settings.routes;
  record["obstacles_per_route"] = settings.obstacles;
  record["agent"] = settings.tightAgent ? "tight" : "paper";
  record["agent_radius"] = radius;
  record["score"] = "most arrived, then fewest blocked moves, then lowest mean switching";
  nlohmann::ordered_json candidates = nlohmann::ordered_json::array();
  for (const PolicyCandidate& c : choice.candidates)
    candidates.push_back({{"source", c.source},
                          {"arrived", c.arrived},
                          {"blocked_moves", c.blockedMoves},
                          {"mean_switching", c.meanSwitching}});
  record["candidates"] = candidates;
  record["chosen"] = choice.candidates[choice.chosen].source;
  choice.record = record.dump();
  return choice;
}

}  // namespace sgrl::cli
