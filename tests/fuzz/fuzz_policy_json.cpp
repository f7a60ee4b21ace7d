// Fuzzes the policy file reader (parsePolicyJson: JSON text -> validated sgrl::Policy).
// Contract: a policy or an error naming the source, never an exception; an accepted
// policy has 3 actions, one finite weight per state feature and action, the input
// count of its MDP, a greedy action in range, and writes back to a document that
// reads again to the same weights, bit for bit.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_check.h"
#include "sgrl/mdp.h"
#include "train/policy_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sgrl::fuzz;
  const std::string source = "fuzz-input.policy.json";
  const auto result = sgrl::tools::parsePolicyJson(asText(data, size), source);
  checkOkOrNamedError(result, source);
  if (!result.ok()) return 0;

  const sgrl::Policy& policy = result->policy;
  const auto wantedInputs = static_cast<std::size_t>(
      policy.mdp() == sgrl::MdpKind::SubgoalApproaching ? sgrl::kSaInputCount : sgrl::kOaInputCount);
  check(policy.actionCount() == 3, "an accepted policy does not have 3 actions");
  check(policy.basis().inputCount() == wantedInputs, "an accepted policy's input count differs from its MDP's");
  check(policy.weights().size() == policy.stateFeatureCount() * 3, "weights differ from 3 x state features");
  for (double w : policy.weights()) check(std::isfinite(w), "an accepted policy holds a non-finite weight");

  const std::vector<double> raw(wantedInputs, 0.5);
  const sgrl::Result<sgrl::Action> action = policy.greedyAction(raw);
  check(action.ok(), "an accepted policy refuses a state of its input count");
  check(sgrl::actionIndex(*action) >= 0 && sgrl::actionIndex(*action) < policy.actionCount(),
        "greedy action out of range");

  const sgrl::tools::TrainingInfo* training = result->training ? &*result->training : nullptr;
  const std::string written = sgrl::tools::policyToJson(policy, training).dump();
  const auto again = sgrl::tools::parsePolicyJson(written, source);
  if (!again.ok()) contractBroken("a written policy does not read back", again.message());
  check(again->policy.mdp() == policy.mdp(), "round trip changed the MDP");
  check(again->policy.stateFeatureCount() == policy.stateFeatureCount(), "round trip changed the basis");
  check(again->policy.weights().size() == policy.weights().size() &&
            std::memcmp(again->policy.weights().data(), policy.weights().data(),
                        policy.weights().size() * sizeof(double)) == 0,
        "round trip changed the weights");
  check(again->training.has_value() == result->training.has_value(), "round trip lost or invented the training block");
  return 0;
}
