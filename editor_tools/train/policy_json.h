#pragma once
// Policy files: a trained sgrl::Policy plus how it was trained, as versioned JSON
// (full description with an example: docs/lspi-and-mdps.md, "Policy files").
//
//   {
//     "format": "sgrl-policy", "version": 1,
//     "mdp": "sa" | "oa",
//     "basis": { "kind": "polynomial", "order": 3,
//                "inputs": [ {"name": "S1", "scale": 5, "min": 0, "max": 1}, ... ],
//                "extra_features": ["previous_action_left", "previous_action_right"],
//                "state_features": 86 },
//     "actions": ["forward", "left", "right"],
//     "weights": [ [86 numbers: forward], [86: left], [86: right] ],
//     "training": { "seed": 0, "samples": 60000, "iterations": 4, "max_iterations": 20,
//                   "converged": true, "final_weight_change": 3.1e-05, "lambda": 102,
//                   "gamma": 0.9, "epsilon": 0.0001, "reward": "concise+penalty", "map": "...",
//                   ... any further fields of TrainingInfo::details ... }
//   }
//
// "version" is sgrl::Policy::kVersion; readers reject other versions. "state_features"
// is redundant (it follows from the basis) and checked on read. "training" is optional
// on read. Doubles are written in the shortest form that parses back to the same bits,
// so write -> read is exact. Unknown top-level fields are rejected (they are likely
// typos); unknown fields inside "training" are kept in details.
//
// Writes are atomic: the text goes to "<path>.tmp", then is renamed over path.
// Errors name the file and the field (e.g. "basis.order") and say what is expected.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "sgrl/policy.h"
#include "sgrl/result.h"

namespace sgrl::tools {

inline constexpr const char* kPolicyFormat = "sgrl-policy";

/// How a policy was trained (the "training" object).
struct TrainingInfo {
  std::uint64_t seed = 0;                             ///< sampling seed
  std::size_t samples = 0;                            ///< number of transitions
  int iterations = 0;                                 ///< LSPI iterations performed
  int maxIterations = 0;                              ///< LSPI iteration limit
  bool converged = false;                             ///< final weight change below epsilon
  double finalWeightChange = 0.0;                     ///< ||w - w'|| of the last iteration
  double lambda = 0.0;                                ///< ridge
  double gamma = 0.0;                                 ///< discount
  double epsilon = 0.0;                               ///< stopping threshold
  std::string reward;                                 ///< reward description, e.g. "concise+penalty"
  std::string map;                                    ///< training map description
  nlohmann::json details = nlohmann::json::object();  ///< further fields, written as they are
};

struct PolicyFile {
  Policy policy;
  std::optional<TrainingInfo> training;
};

/// The JSON document of a policy, fields in the documented order (training omitted when null).
nlohmann::ordered_json policyToJson(const Policy& policy, const TrainingInfo* training = nullptr);
/// Parses a policy document; source names the file (or stream) in error messages.
Result<PolicyFile> policyFromJson(const nlohmann::json& document, const std::string& source);

/// Writes path atomically (temp file + rename). Errors name the file.
Status writePolicyJson(const std::string& path, const Policy& policy, const TrainingInfo* training = nullptr);
/// Parses and validates the text of a policy file; source names it in error messages.
/// readPolicyJson's in-memory half (and the fuzz harness's entry point).
Result<PolicyFile> parsePolicyJson(std::string_view text, const std::string& source);
/// Reads and validates a policy file.
Result<PolicyFile> readPolicyJson(const std::string& path);

}  // namespace sgrl::tools
