#include "asset/nav_sections.h"

#include <cmath>
#include <limits>

#include "sgrl/detail/message_number.h"

namespace sgrl::asset {
namespace {

// Exact: the value came from a file and may be damaged anywhere in its bits.
std::string number(double value) { return detail::messageNumber(value, 17); }

constexpr std::uint32_t kMaxTextFields = 1024;
constexpr std::size_t kMaxKeyLength = 256;
constexpr std::size_t kMaxValueLength = 4096;

// Codes in the policy sections (independent of the enums' order in the headers).
std::uint32_t mdpCode(MdpKind kind) { return kind == MdpKind::SubgoalApproaching ? 1 : 2; }
std::uint32_t extraCode(ExtraFeature feature) { return feature == ExtraFeature::PreviousActionLeft ? 1 : 2; }

}  // namespace

void writeGrid(ByteWriter& out, const Grid& grid) {
  out.u32(static_cast<std::uint32_t>(grid.width()));
  out.u32(static_cast<std::uint32_t>(grid.height()));
  out.f64(grid.cellSize());
  out.f64(grid.origin().x);
  out.f64(grid.origin().y);
  out.array(grid.cells());
}

bool readGrid(ByteReader& in, Grid& out) {
  const std::uint32_t width = in.u32("width"), height = in.u32("height");
  const double cellSize = in.f64("cell_size"), originX = in.f64("origin_x"), originY = in.f64("origin_y");
  if (in.failed()) return false;
  const std::uint32_t maxSide = static_cast<std::uint32_t>(DistanceMap::kMaxSide);
  if (width == 0 || width > maxSide)
    return in.fail("width", std::to_string(width) + " is not 1.." + std::to_string(maxSide) + " cells");
  if (height == 0 || height > maxSide)
    return in.fail("height", std::to_string(height) + " is not 1.." + std::to_string(maxSide) + " cells");
  if (!std::isfinite(cellSize) || cellSize <= 0.0)
    return in.fail("cell_size", number(cellSize) + " is not a finite size > 0");
  if (!std::isfinite(originX) || !std::isfinite(originY)) return in.fail("origin_x", "the origin is not finite");
  std::vector<std::uint8_t> cells;
  if (!in.array("cells", cells, std::uint64_t{width} * height) || !in.expectEnd()) return false;
  Result<Grid> grid = Grid::fromCells(static_cast<int>(width), static_cast<int>(height), cellSize,
                                      Vec2{originX, originY}, std::move(cells));
  if (!grid) return in.fail("cells", grid.message());
  out = std::move(*grid);
  return true;
}

void writeDistances(ByteWriter& out, const DistanceMap& map) {
  out.u32(map.outsideIsBlocked() ? 1 : 0);
  out.array(map.squaredCellDistances());
}

bool readDistances(ByteReader& in, const Grid& grid, DistanceMap& out) {
  const std::uint32_t outside = in.u32("outside_is_blocked");
  if (in.failed()) return false;
  if (outside > 1) return in.fail("outside_is_blocked", std::to_string(outside) + " is not 0 or 1");
  std::vector<std::int32_t> squared;
  if (!in.array("squared_distances", squared, grid.cellCount()) || !in.expectEnd()) return false;
  // Recomputed (one linear transform) and compared: a stored distance that claimed more
  // clearance than the map has would put planned paths against the walls, and no cheap
  // check short of the transform itself rules that out. The stored copy serves readers
  // that map the file in place.
  Result<DistanceMap> map = DistanceMap::build(grid, outside == 1);
  if (!map) return in.fail("squared_distances", map.message());
  const std::vector<std::int32_t>& exact = map->squaredCellDistances();
  for (std::size_t i = 0; i < exact.size(); ++i)
    if (exact[i] != squared[i]) {
      const std::size_t width = static_cast<std::size_t>(grid.width());
      return in.fail("squared_distances", "cell (" + std::to_string(i % width) + ", " + std::to_string(i / width) +
                                              "), a " + (grid.cells()[i] ? "blocked" : "free") + " cell, holds " +
                                              std::to_string(squared[i]) + " but its exact squared distance is " +
                                              std::to_string(exact[i]));
    }
  out = std::move(map).value();
  return true;
}

void writeAlert(ByteWriter& out, const AlertSettings& alert, const Grid& planning) {
  out.f64(alert.robotRadius);
  out.f64(alert.safetyDistance);
  out.array(planning.cells());
}

void writeClearanceRule(ByteWriter& out, ClearanceRule rule) { out.u32(static_cast<std::uint32_t>(rule)); }

bool readClearanceRule(ByteReader& in, ClearanceRule& rule) {
  const std::uint32_t code = in.u32("rule");
  if (in.failed()) return false;
  if (code != static_cast<std::uint32_t>(ClearanceRule::CellCentres) &&
      code != static_cast<std::uint32_t>(ClearanceRule::CellFaces))
    return in.fail("rule", std::to_string(code) + " is not a clearance rule (0 centres, 1 faces)");
  rule = static_cast<ClearanceRule>(code);
  return in.expectEnd();
}

bool readAlert(ByteReader& in, const DistanceMap& map, AlertSettings& alert, Grid& planning) {
  alert.robotRadius = in.f64("robot_radius");
  alert.safetyDistance = in.f64("safety_distance");
  if (in.failed()) return false;
  if (!std::isfinite(alert.robotRadius) || alert.robotRadius <= 0.0)
    return in.fail("robot_radius", number(alert.robotRadius) + " is not a finite radius > 0");
  if (!std::isfinite(alert.safetyDistance) || alert.safetyDistance < 0.0)
    return in.fail("safety_distance", number(alert.safetyDistance) + " is not a finite distance >= 0");
  std::vector<std::uint8_t> cells;
  if (!in.array("planning_cells", cells, map.grid().cellCount()) || !in.expectEnd()) return false;
  // The planning grid is a threshold of the distance map: stored so that a reader sees
  // it as baked, checked here against the threshold (one pass).
  Grid computed = planningGrid(map, alert);
  if (computed.cells() != cells)
    return in.fail("planning_cells", "differs from the alert areas of the distance map (radius + safety " +
                                         number(alert.threshold()) + ", measured to cell " +
                                         clearanceRuleName(alert.clearance) + ")");
  planning = std::move(computed);
  return true;
}

void writePolicy(ByteWriter& out, const NavPolicy& navPolicy) {
  const Policy& policy = navPolicy.policy;
  const BasisSpec& spec = policy.basisSpec();
  out.u32(mdpCode(policy.mdp()));
  out.u32(1);  // polynomial, the only basis kind
  out.u32(static_cast<std::uint32_t>(spec.order));
  out.u32(static_cast<std::uint32_t>(spec.inputs.size()));
  for (const InputNormalisation& input : spec.inputs) {
    out.string(input.name);
    out.f64(input.scale);
    out.f64(input.min);
    out.f64(input.max);
  }
  out.u32(static_cast<std::uint32_t>(spec.extras.size()));
  for (ExtraFeature extra : spec.extras) out.u32(extraCode(extra));
  out.u32(static_cast<std::uint32_t>(policy.actionCount()));
  out.array(std::vector<double>(policy.weights().begin(), policy.weights().end()));
  writeTextFields(out, navPolicy.training);
}

bool readPolicy(ByteReader& in, MdpKind expected, NavPolicy& out) {
  const std::uint32_t mdp = in.u32("mdp");
  const std::uint32_t kind = in.u32("basis_kind");
  const std::uint32_t order = in.u32("basis_order");
  const std::uint32_t inputCount = in.u32("input_count");
  if (in.failed()) return false;
  if (mdp != mdpCode(expected))
    return in.fail("mdp", std::to_string(mdp) + " is not the " + mdpKindName(expected) + " code " +
                              std::to_string(mdpCode(expected)) + " of this section");
  if (kind != 1) return in.fail("basis_kind", std::to_string(kind) + " is not 1 (polynomial)");
  if (order > static_cast<std::uint32_t>(Basis::kMaxOrder))
    return in.fail("basis_order", std::to_string(order) + " is not 0.." + std::to_string(Basis::kMaxOrder));
  if (inputCount == 0 || inputCount > static_cast<std::uint32_t>(Basis::kMaxInputs))
    return in.fail("input_count", std::to_string(inputCount) + " is not 1.." + std::to_string(Basis::kMaxInputs));
  BasisSpec spec;
  spec.kind = BasisKind::Polynomial;
  spec.order = static_cast<int>(order);
  for (std::uint32_t i = 0; i < inputCount; ++i) {
    InputNormalisation input;
    input.name = in.string("input_name", kMaxKeyLength);
    input.scale = in.f64("input_scale");
    input.min = in.f64("input_min");
    input.max = in.f64("input_max");
    spec.inputs.push_back(std::move(input));
  }
  const std::uint32_t extraCount = in.u32("extra_count");
  if (in.failed()) return false;
  if (extraCount > 2) return in.fail("extra_count", std::to_string(extraCount) + " is not 0..2");
  for (std::uint32_t i = 0; i < extraCount; ++i) {
    const std::uint32_t code = in.u32("extra_feature");
    if (in.failed()) return false;
    if (code != 1 && code != 2)
      return in.fail("extra_feature", std::to_string(code) + " is not 1 (previous action left) or 2 (right)");
    spec.extras.push_back(code == 1 ? ExtraFeature::PreviousActionLeft : ExtraFeature::PreviousActionRight);
  }
  const std::uint32_t actionCount = in.u32("action_count");
  std::vector<double> weights;
  if (!in.array("weights", weights)) return false;
  NavPolicy policy;
  if (!readTextFields(in, "training", policy.training) || !in.expectEnd()) return false;
  if (actionCount != static_cast<std::uint32_t>(kActionCount))
    return in.fail("action_count",
                   std::to_string(actionCount) + " is not " + std::to_string(kActionCount) + " (forward, left, right)");
  if (Result<Basis> basis = Basis::create(spec); !basis) return in.fail("basis", basis.message());
  Result<Policy> created = Policy::create(expected, std::move(spec), static_cast<int>(actionCount), std::move(weights));
  if (!created) return in.fail("weights", created.message());
  policy.policy = std::move(*created);
  out = std::move(policy);
  return true;
}

void writeTextFields(ByteWriter& out, const std::vector<NavTextField>& fields) {
  out.u32(static_cast<std::uint32_t>(fields.size()));
  for (const NavTextField& field : fields) {
    out.string(field.key);
    out.string(field.value);
  }
}

bool readTextFields(ByteReader& in, const char* field, std::vector<NavTextField>& out) {
  const std::uint32_t count = in.u32(field);
  if (in.failed()) return false;
  if (count > kMaxTextFields)
    return in.fail(field,
                   std::to_string(count) + " fields, more than the " + std::to_string(kMaxTextFields) + " allowed");
  std::vector<NavTextField> fields;
  for (std::uint32_t i = 0; i < count; ++i) {
    NavTextField entry;
    entry.key = in.string(field, kMaxKeyLength);
    entry.value = in.string(field, kMaxValueLength);
    if (in.failed()) return false;
    if (entry.key.empty()) return in.fail(field, "field " + std::to_string(i) + " has an empty key");
    fields.push_back(std::move(entry));
  }
  out = std::move(fields);
  return true;
}

}  // namespace sgrl::asset
