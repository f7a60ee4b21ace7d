#include "policy_json.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <vector>

namespace sgrl::tools {
namespace {

using nlohmann::json;

// Field access that turns every mismatch into "<source>: field '<path>' ..." errors.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  Error fail(const std::string& field, const std::string& what) const {
    return Error{"policy file '" + source_ + "': field '" + field + "' " + what};
  }
  Error failFile(const std::string& what) const { return Error{"policy file '" + source_ + "': " + what}; }

  // Returns nullptr (and sets error) when the field is missing.
  const json* member(const json& object, const std::string& key, const std::string& path,
                     std::optional<Error>& error) const {
    const auto it = object.find(key);
    if (it == object.end()) {
      error = fail(path, "is missing");
      return nullptr;
    }
    return &*it;
  }

  Result<double> number(const json& value, const std::string& path) const {
    if (!value.is_number()) return fail(path, "must be a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) return fail(path, "must be finite");
    return x;
  }

  Result<std::int64_t> integer(const json& value, const std::string& path, std::int64_t lo, std::int64_t hi) const {
    const std::string range = "must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
    if (!value.is_number_integer()) return fail(path, range + ", got " + value.dump());
    if (value.is_number_unsigned() && value.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) {
      return fail(path, range + ", got " + value.dump());
    }
    const std::int64_t x = value.get<std::int64_t>();
    if (x < lo || x > hi) return fail(path, range + ", got " + value.dump());
    return x;
  }

  Result<std::string> string(const json& value, const std::string& path) const {
    if (!value.is_string()) return fail(path, "must be a string");
    return value.get<std::string>();
  }

 private:
  std::string source_;
};

// lhs = value of the Result expr, or return its error.
// The arguments are declarators and names, which cannot be parenthesised.
// NOLINTBEGIN(bugprone-macro-parentheses)
#define POLICY_JSON_CONCAT_(a, b) a##b
#define POLICY_JSON_CONCAT(a, b) POLICY_JSON_CONCAT_(a, b)
#define POLICY_JSON_TRY_(lhs, expr, tmp) \
  auto tmp = (expr);                     \
  if (!tmp) return tmp.error();          \
  lhs = std::move(tmp.value())
#define POLICY_JSON_TRY(lhs, expr) POLICY_JSON_TRY_(lhs, expr, POLICY_JSON_CONCAT(tryResult, __LINE__))

// var = pointer to object[key], or return a "missing field" error.
#define POLICY_JSON_MEMBER(var, object, key, path)                 \
  std::optional<Error> var##_error;                                \
  const json* var = reader.member(object, key, path, var##_error); \
  if (!var) return *var##_error
// NOLINTEND(bugprone-macro-parentheses)

Result<BasisSpec> readBasis(const Reader& reader, const json& basis) {
  if (!basis.is_object()) return reader.fail("basis", "must be an object");
  BasisSpec spec;
  POLICY_JSON_MEMBER(kind, basis, "kind", "basis.kind");
  std::string kindName;
  POLICY_JSON_TRY(kindName, reader.string(*kind, "basis.kind"));
  const Result<BasisKind> parsedKind = parseBasisKind(kindName);
  if (!parsedKind) return reader.fail("basis.kind", "is not valid: " + parsedKind.message());
  spec.kind = *parsedKind;

  POLICY_JSON_MEMBER(order, basis, "order", "basis.order");
  std::int64_t orderValue = 0;
  POLICY_JSON_TRY(orderValue, reader.integer(*order, "basis.order", 0, Basis::kMaxOrder));
  spec.order = static_cast<int>(orderValue);

  POLICY_JSON_MEMBER(inputs, basis, "inputs", "basis.inputs");
  if (!inputs->is_array() || inputs->empty()) return reader.fail("basis.inputs", "must be a non-empty array");
  for (std::size_t i = 0; i < inputs->size(); ++i) {
    const std::string path = "basis.inputs[" + std::to_string(i) + "]";
    const json& in = (*inputs)[i];
    if (!in.is_object()) return reader.fail(path, "must be an object with name, scale, min, max");
    InputNormalisation norm;
    POLICY_JSON_MEMBER(name, in, "name", path + ".name");
    POLICY_JSON_TRY(norm.name, reader.string(*name, path + ".name"));
    POLICY_JSON_MEMBER(scale, in, "scale", path + ".scale");
    POLICY_JSON_TRY(norm.scale, reader.number(*scale, path + ".scale"));
    if (!(norm.scale > 0.0)) return reader.fail(path + ".scale", "must be > 0");
    POLICY_JSON_MEMBER(lo, in, "min", path + ".min");
    POLICY_JSON_TRY(norm.min, reader.number(*lo, path + ".min"));
    POLICY_JSON_MEMBER(hi, in, "max", path + ".max");
    POLICY_JSON_TRY(norm.max, reader.number(*hi, path + ".max"));
    if (!(norm.min < norm.max)) return reader.fail(path + ".max", "must be greater than min");
    spec.inputs.push_back(std::move(norm));
  }

  const auto extras = basis.find("extra_features");
  if (extras != basis.end()) {
    if (!extras->is_array()) return reader.fail("basis.extra_features", "must be an array of names");
    for (std::size_t i = 0; i < extras->size(); ++i) {
      const std::string path = "basis.extra_features[" + std::to_string(i) + "]";
      std::string name;
      POLICY_JSON_TRY(name, reader.string((*extras)[i], path));
      const Result<ExtraFeature> feature = parseExtraFeature(name);
      if (!feature) return reader.fail(path, "is not valid: " + feature.message());
      spec.extras.push_back(*feature);
    }
  }
  return spec;
}

Result<TrainingInfo> readTraining(const Reader& reader, const json& training) {
  if (!training.is_object()) return reader.fail("training", "must be an object");
  TrainingInfo info;
  for (const auto& [key, value] : training.items()) {
    const std::string path = "training." + key;
    if (key == "seed") {
      if (!value.is_number_unsigned() && !(value.is_number_integer() && value.get<std::int64_t>() >= 0)) {
        return reader.fail(path, "must be a non-negative integer");
      }
      info.seed = value.get<std::uint64_t>();
    } else if (key == "samples") {
      std::int64_t n = 0;
      POLICY_JSON_TRY(n, reader.integer(value, path, 0, std::numeric_limits<std::int64_t>::max()));
      info.samples = static_cast<std::size_t>(n);
    } else if (key == "iterations" || key == "max_iterations") {
      std::int64_t n = 0;
      POLICY_JSON_TRY(n, reader.integer(value, path, 0, std::numeric_limits<int>::max()));
      (key == "iterations" ? info.iterations : info.maxIterations) = static_cast<int>(n);
    } else if (key == "converged") {
      if (!value.is_boolean()) return reader.fail(path, "must be true or false");
      info.converged = value.get<bool>();
    } else if (key == "final_weight_change") {
      POLICY_JSON_TRY(info.finalWeightChange, reader.number(value, path));
    } else if (key == "lambda") {
      POLICY_JSON_TRY(info.lambda, reader.number(value, path));
    } else if (key == "gamma") {
      POLICY_JSON_TRY(info.gamma, reader.number(value, path));
    } else if (key == "epsilon") {
      POLICY_JSON_TRY(info.epsilon, reader.number(value, path));
    } else if (key == "reward") {
      POLICY_JSON_TRY(info.reward, reader.string(value, path));
    } else if (key == "map") {
      POLICY_JSON_TRY(info.map, reader.string(value, path));
    } else {
      info.details[key] = value;
    }
  }
  return info;
}

}  // namespace

nlohmann::ordered_json policyToJson(const Policy& policy, const TrainingInfo* training) {
  using ordered = nlohmann::ordered_json;
  const BasisSpec& spec = policy.basisSpec();
  ordered inputs = ordered::array();
  for (const InputNormalisation& in : spec.inputs) {
    ordered input = ordered::object();
    input["name"] = in.name;
    input["scale"] = in.scale;
    input["min"] = in.min;
    input["max"] = in.max;
    inputs.push_back(std::move(input));
  }
  ordered extras = ordered::array();
  for (ExtraFeature f : spec.extras) extras.push_back(extraFeatureName(f));
  ordered actions = ordered::array();
  ordered weights = ordered::array();
  for (int i = 0; i < policy.actionCount(); ++i) {  // none for an empty policy
    const Action a = actionFromIndex(i);
    actions.push_back(std::string(actionName(a)));
    const std::span<const double> block = policy.actionWeights(a);
    weights.push_back(ordered(std::vector<double>(block.begin(), block.end())));
  }
  ordered basis = ordered::object();
  basis["kind"] = basisKindName(spec.kind);
  basis["order"] = spec.order;
  basis["inputs"] = std::move(inputs);
  basis["extra_features"] = std::move(extras);
  basis["state_features"] = policy.stateFeatureCount();
  ordered document = ordered::object();
  document["format"] = kPolicyFormat;
  document["version"] = Policy::kVersion;
  document["mdp"] = mdpKindName(policy.mdp());
  document["basis"] = std::move(basis);
  document["actions"] = std::move(actions);
  document["weights"] = std::move(weights);
  if (training) {
    ordered t = ordered::object();
    t["seed"] = training->seed;
    t["samples"] = training->samples;
    t["iterations"] = training->iterations;
    t["max_iterations"] = training->maxIterations;
    t["converged"] = training->converged;
    t["final_weight_change"] = training->finalWeightChange;
    t["lambda"] = training->lambda;
    t["gamma"] = training->gamma;
    t["epsilon"] = training->epsilon;
    t["reward"] = training->reward;
    t["map"] = training->map;
    if (training->details.is_object()) {
      for (const auto& [key, value] : training->details.items()) {
        if (!t.contains(key)) t[key] = ordered(value);
      }
    }
    document["training"] = std::move(t);
  }
  return document;
}

Result<PolicyFile> policyFromJson(const json& document, const std::string& source) {
  const Reader reader(source);
  if (!document.is_object()) return reader.failFile("must hold a JSON object");
  for (const auto& [key, value] : document.items()) {
    static const char* const known[] = {"format", "version", "mdp", "basis", "actions", "weights", "training"};
    const std::string& field = key;  // a structured binding: clang 14 cannot capture it
    if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return field == k; }) ==
        std::end(known)) {
      return reader.fail(key,
                         "is not part of the sgrl-policy format (fields: format, version, mdp, basis, actions, "
                         "weights, training)");
    }
  }
  POLICY_JSON_MEMBER(format, document, "format", "format");
  if (!format->is_string() || format->get<std::string>() != kPolicyFormat) {
    return reader.fail("format", "must be \"sgrl-policy\"; this is not an sgrl policy file");
  }
  POLICY_JSON_MEMBER(version, document, "version", "version");
  if (!version->is_number_integer() || version->get<std::int64_t>() != Policy::kVersion) {
    return reader.fail("version", "must be " + std::to_string(Policy::kVersion) + ", got " + version->dump() +
                                      "; re-train or convert the policy with this version of sgrl");
  }
  POLICY_JSON_MEMBER(mdpField, document, "mdp", "mdp");
  if (!mdpField->is_string()) return reader.fail("mdp", "must be the string \"sa\" or \"oa\", got " + mdpField->dump());
  const Result<MdpKind> parsedMdp = parseMdpKind(mdpField->get<std::string>());
  if (!parsedMdp) return reader.fail("mdp", "is not valid: " + parsedMdp.message());
  const MdpKind mdp = *parsedMdp;
  POLICY_JSON_MEMBER(basisField, document, "basis", "basis");
  BasisSpec spec;
  POLICY_JSON_TRY(spec, readBasis(reader, *basisField));
  const std::size_t wantedInputs = mdp == MdpKind::SubgoalApproaching ? kSaInputCount : kOaInputCount;
  if (spec.inputs.size() != wantedInputs) {
    return reader.fail("basis.inputs", "must list " + std::to_string(wantedInputs) + " inputs for an " +
                                           mdpKindName(mdp) + " policy, got " + std::to_string(spec.inputs.size()));
  }
  const Result<Basis> basis = Basis::create(spec);
  if (!basis) return reader.fail("basis", "is invalid: " + basis.message());
  const std::size_t k = basis->stateFeatureCount();
  const auto stateFeatures = basisField->find("state_features");
  if (stateFeatures != basisField->end() &&
      (!stateFeatures->is_number_unsigned() || stateFeatures->get<std::uint64_t>() != k)) {
    return reader.fail("basis.state_features",
                       "must be " + std::to_string(k) + " for this basis, got " + stateFeatures->dump());
  }

  POLICY_JSON_MEMBER(actions, document, "actions", "actions");
  if (!actions->is_array() || actions->size() != kAllActions.size()) {
    return reader.fail("actions", "must be [\"forward\", \"left\", \"right\"]");
  }
  for (Action action : kAllActions) {
    const auto a = static_cast<std::size_t>(actionIndex(action));
    const std::string name(actionName(action));
    if (!(*actions)[a].is_string() || (*actions)[a].get<std::string>() != name) {
      return reader.fail("actions[" + std::to_string(a) + "]",
                         "must be \"" + name + "\" (actions are forward, left, right in this order)");
    }
  }
  POLICY_JSON_MEMBER(weightsField, document, "weights", "weights");
  if (!weightsField->is_array() || weightsField->size() != actions->size()) {
    return reader.fail("weights", "must be an array of " + std::to_string(actions->size()) + " arrays, one per action");
  }
  std::vector<double> weights;
  weights.reserve(k * actions->size());
  for (std::size_t a = 0; a < weightsField->size(); ++a) {
    const std::string path = "weights[" + std::to_string(a) + "]";
    const json& block = (*weightsField)[a];
    if (!block.is_array() || block.size() != k) {
      return reader.fail(path, "must be an array of " + std::to_string(k) + " numbers (one per state feature)");
    }
    for (std::size_t j = 0; j < k; ++j) {
      double w = 0.0;
      POLICY_JSON_TRY(w, reader.number(block[j], path + "[" + std::to_string(j) + "]"));
      weights.push_back(w);
    }
  }
  Result<Policy> policy = Policy::create(mdp, spec, static_cast<int>(actions->size()), std::move(weights));
  if (!policy) return reader.failFile(policy.message());

  PolicyFile file{std::move(policy.value()), std::nullopt};
  const auto training = document.find("training");
  if (training != document.end()) {
    TrainingInfo info;
    POLICY_JSON_TRY(info, readTraining(reader, *training));
    file.training = std::move(info);
  }
  return file;
}

Status writePolicyJson(const std::string& path, const Policy& policy, const TrainingInfo* training) {
  const std::string text = policyToJson(policy, training).dump(2) + "\n";
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) {
      return Error{"policy file '" + path + "': cannot create '" + temp + "': " + std::strerror(errno) +
                   "; check that the folder exists and is writable"};
    }
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
      return Error{"policy file '" + path + "': writing '" + temp + "' failed (disk full?)"};
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    return Error{"policy file '" + path + "': cannot replace it: " + ec.message()};
  }
  return {};
}

Result<PolicyFile> parsePolicyJson(std::string_view text, const std::string& source) {
  json document;
  try {
    document = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e999
    return Error{"policy file '" + source + "': not valid JSON (" + e.what() + ")"};
  }
  return policyFromJson(document, source);
}

Result<PolicyFile> readPolicyJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"policy file '" + path + "': cannot open it: " + std::strerror(errno)};
  std::ostringstream text;
  text << in.rdbuf();
  return parsePolicyJson(text.str(), path);
}

}  // namespace sgrl::tools
