// NavAsset: building from a grid, the accessors, the query dispatch, and the section
// list of serialize() and load() (the byte layout is in docs/asset-format.md).
#include "sgrl/nav_asset.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <type_traits>

#include "asset/byte_io.h"
#include "asset/nav_container.h"
#include "asset/nav_graph_codec.h"
#include "asset/nav_sections.h"
#include "sgrl/detail/log.h"
#include "sgrl/detail/message_number.h"

namespace sgrl {
namespace {

std::string describeNumber(double value) { return detail::messageNumber(value, 6); }

// Builds a graph of kind Graph on the planning grid into graph.
template <class Graph, class Variant, class... Settings>
Status buildGraph(Variant& graph, const Grid& planning, const Settings&... settings) {
  Result<Graph> built = Graph::build(planning, settings...);
  if (!built) return built.error();
  graph = std::move(*built);
  return Status::success();
}

// count(graph) of the asset's graph, 0 when it has none.
template <class Variant, class Count>
std::size_t countOf(const Variant& graph, Count count) {
  return std::visit(
      [&](const auto& held) -> std::size_t {
        if constexpr (std::is_same_v<std::decay_t<decltype(held)>, std::monostate>)
          return 0;
        else
          return count(held);
      },
      graph);
}

}  // namespace

const char* navGraphKindName(NavGraphKind kind) {
  switch (kind) {
    case NavGraphKind::Simple: return "simple";
    case NavGraphKind::TwoLevel: return "two-level";
    case NavGraphKind::Hierarchy: return "hierarchy";
  }
  return "unknown";
}

const char* navBuildStageName(NavBuildStage stage) {
  switch (stage) {
    case NavBuildStage::DistanceMap: return "distance map";
    case NavBuildStage::AlertAreas: return "alert areas";
    case NavBuildStage::Graph: return "graph";
    case NavBuildStage::Done: return "done";
  }
  return "unknown";
}

Result<NavAsset> NavAsset::build(NavAssetInput input, const std::function<void(NavBuildStage)>& progress) {
  const auto report = [&](NavBuildStage stage) {
    if (progress) progress(stage);
  };
  const Grid& grid = input.grid;
  if (grid.width() <= 0 || grid.height() <= 0) return Error{"NavAssetInput.grid has no cells"};
  if (!std::isfinite(grid.cellSize()) || grid.cellSize() <= 0.0 || !std::isfinite(grid.origin().x) ||
      !std::isfinite(grid.origin().y))
    return Error{"NavAssetInput.grid needs a finite cell size > 0 and a finite origin"};
  if (!std::isfinite(input.alert.robotRadius) || input.alert.robotRadius <= 0.0)
    return Error{"NavAssetInput.alert.robotRadius " + describeNumber(input.alert.robotRadius) +
                 " is not valid; expected a radius > 0 in world units"};
  if (!std::isfinite(input.alert.safetyDistance) || input.alert.safetyDistance < 0.0)
    return Error{"NavAssetInput.alert.safetyDistance " + describeNumber(input.alert.safetyDistance) +
                 " is not valid; expected a distance >= 0 in world units"};
  if (input.sa.policy.mdp() != MdpKind::SubgoalApproaching || input.sa.policy.actionCount() != kActionCount)
    return Error{"NavAssetInput.sa must be a subgoal-approaching policy with 3 actions"};
  if (input.oa.policy.mdp() != MdpKind::ObstacleAvoiding || input.oa.policy.actionCount() != kActionCount)
    return Error{"NavAssetInput.oa must be an obstacle-avoiding policy with 3 actions"};

  NavAsset asset;
  asset.grid_ = std::move(input.grid);
  report(NavBuildStage::DistanceMap);
  Result<DistanceMap> distanceMap = DistanceMap::build(asset.grid_);
  if (!distanceMap) return Error{"NavAssetInput.grid: " + distanceMap.message(), distanceMap.code()};
  asset.distanceMap_ = std::move(distanceMap).value();
  report(NavBuildStage::AlertAreas);
  asset.alert_ = input.alert;
  asset.planning_ = sgrl::planningGrid(asset.distanceMap_, asset.alert_);
  if (asset.planning_.blockedCount() == asset.planning_.cellCount())
    return Error{"robot radius " + describeNumber(asset.alert_.robotRadius) + " + safety distance " +
                 describeNumber(asset.alert_.safetyDistance) +
                 " leaves no free cell on the map (its largest distance " + "to an obstacle is " +
                 describeNumber(asset.distanceMap_.maxDistance()) +
                 " world units); use a smaller radius or safety distance, or finer cells"};
  report(NavBuildStage::Graph);
  Status built = input.graphKind == NavGraphKind::Simple ? buildGraph<SubgoalGraph>(asset.graph_, asset.planning_)
                 : input.graphKind == NavGraphKind::TwoLevel
                     ? buildGraph<TwoLevelSubgoalGraph>(asset.graph_, asset.planning_)
                     : buildGraph<SubgoalHierarchy>(asset.graph_, asset.planning_, input.hierarchy);
  if (!built) return built.error();
  asset.sa_ = std::move(input.sa);
  asset.oa_ = std::move(input.oa);
  asset.bakeInfo_ = std::move(input.bakeInfo);
  report(NavBuildStage::Done);
  return asset;
}

NavGraphKind NavAsset::graphKind() const {
  if (twoLevelGraph()) return NavGraphKind::TwoLevel;
  if (hierarchy()) return NavGraphKind::Hierarchy;
  return NavGraphKind::Simple;
}

std::size_t NavAsset::subgoalCount() const {
  return countOf(graph_, [](const auto& graph) { return graph.subgoalCount(); });
}

std::size_t NavAsset::edgeCount() const {
  return countOf(graph_, [](const auto& graph) { return graph.edgeCount(); });
}

std::string NavAsset::graphDescription() const {
  if (std::holds_alternative<std::monostate>(graph_)) return "none";
  if (const SubgoalHierarchy* h = hierarchy())
    return std::string("hierarchy (") + hierarchySearchName(h->search()) + " search)";
  return navGraphKindName(graphKind());
}

PathStatus NavAsset::findPath(Cell start, Cell goal, NavQueryWorkspace& workspace, GridPath& out,
                              int snapRadius) const {
  if (const SubgoalGraph* g = simpleGraph()) return g->findPath(start, goal, workspace.simple, out, snapRadius);
  if (const TwoLevelSubgoalGraph* g = twoLevelGraph())
    return g->findPath(start, goal, workspace.twoLevel, out, snapRadius);
  if (const SubgoalHierarchy* g = hierarchy()) return g->findPath(start, goal, workspace.hierarchy, out, snapRadius);
  out = GridPath{};
  return out.status = PathStatus::Unreachable;
}

std::string NavAsset::bakeValue(std::string_view key) const {
  for (const NavTextField& field : bakeInfo_)
    if (field.key == key) return field.value;
  return {};
}

// ------------------------------------------------------------------------ writing

class NavAssetWriter {
 public:
  static std::vector<std::uint8_t> write(const NavAsset& asset) {
    std::vector<asset::SectionBytes> sections;
    const auto add = [&](const char* type, bool critical, auto&& encode) {
      asset::ByteWriter out;
      encode(out);
      sections.push_back({type, critical, std::move(out.bytes())});
    };
    add("GRID", true, [&](asset::ByteWriter& out) { asset::writeGrid(out, asset.grid_); });
    add("DIST", true, [&](asset::ByteWriter& out) { asset::writeDistances(out, asset.distanceMap_); });
    if (asset.alert_.clearance != ClearanceRule::CellCentres)
      add("ACLR", true, [&](asset::ByteWriter& out) { asset::writeClearanceRule(out, asset.alert_.clearance); });
    add("ALRT", true, [&](asset::ByteWriter& out) { asset::writeAlert(out, asset.alert_, asset.planning_); });
    if (const SubgoalGraph* g = asset.simpleGraph())
      add("SSGR", true, [&](asset::ByteWriter& out) { NavGraphCodec::writeSimple(out, *g); });
    if (const TwoLevelSubgoalGraph* g = asset.twoLevelGraph())
      add("TLSG", true, [&](asset::ByteWriter& out) { NavGraphCodec::writeTwoLevel(out, *g); });
    if (const SubgoalHierarchy* h = asset.hierarchy()) {
      add("TLSG", true, [&](asset::ByteWriter& out) { NavGraphCodec::writeTwoLevel(out, h->twoLevel()); });
      add("SGHI", true, [&](asset::ByteWriter& out) { NavGraphCodec::writeHierarchy(out, *h); });
    }
    add("SAPL", true, [&](asset::ByteWriter& out) { asset::writePolicy(out, asset.sa_); });
    add("OAPL", true, [&](asset::ByteWriter& out) { asset::writePolicy(out, asset.oa_); });
    add("BAKE", false, [&](asset::ByteWriter& out) { asset::writeTextFields(out, asset.bakeInfo_); });
    return asset::assembleFile(sections, NavAsset::kFormatVersion);
  }
};

std::vector<std::uint8_t> NavAsset::serialize() const { return NavAssetWriter::write(*this); }

// ------------------------------------------------------------------------ reading

class NavAssetReader {
 public:
  static Result<NavAsset> read(const std::uint8_t* data, std::size_t size, const std::string& source) {
    Result<asset::ParsedContainer> container = asset::parseContainer(data, size, source);
    if (!container) return container.error();
    const auto& sections = container->sections;
    const auto find = [&](const char* type) -> const asset::ParsedSection* {
      for (const auto& section : sections)
        if (section.info.type == type) return &section;
      return nullptr;
    };
    static constexpr const char* kKnown[] = {"GRID", "DIST", "ACLR", "ALRT", "SSGR",
                                             "TLSG", "SGHI", "SAPL", "OAPL", "BAKE"};
    NavAsset asset;
    asset.formatVersion_ = container->version;
    for (const auto& section : sections) {
      bool known = false;
      for (const char* type : kKnown) known = known || section.info.type == type;
      if (!known && section.info.critical)
        return Error{source + ": critical section " + section.info.type +
                         " is unknown to this runtime (format version " + std::to_string(NavAsset::kFormatVersion) +
                         "); update the runtime or bake the level with this sgrl's tools",
                     ErrorCode::BadAsset};
      asset.sections_.push_back(section.info);
      asset.sections_.back().known = known;
    }
    for (const char* required : {"GRID", "DIST", "ALRT", "SAPL", "OAPL"})
      if (!find(required))
        return Error{source + ": the required section " + std::string(required) +
                         " is missing; bake the level again with sgrl bake",
                     ErrorCode::BadAsset};
    const asset::ParsedSection* simple = find("SSGR");
    const asset::ParsedSection* twoLevel = find("TLSG");
    const asset::ParsedSection* hierarchy = find("SGHI");
    if ((simple != nullptr) == (twoLevel != nullptr) || (hierarchy && !twoLevel))
      return Error{source +
                       ": the asset must hold one graph: section SSGR, TLSG, or TLSG with SGHI; bake the level again "
                       "with sgrl bake",
                   ErrorCode::BadAsset};

    // Sections in dependency order; every decoder checks its fields against the ones before.
    const auto readerFor = [&](const asset::ParsedSection& section) {
      return asset::ByteReader(section.data, static_cast<std::size_t>(section.info.size),
                               source + ": section " + section.info.type);
    };
    const auto damaged = [](const asset::ByteReader& reader) {
      return Error{reader.error() + "; bake the level again with sgrl bake", ErrorCode::BadAsset};
    };
    {
      auto in = readerFor(*find("GRID"));
      if (!asset::readGrid(in, asset.grid_)) return damaged(in);
    }
    {
      auto in = readerFor(*find("DIST"));
      if (!asset::readDistances(in, asset.grid_, asset.distanceMap_)) return damaged(in);
    }
    if (const asset::ParsedSection* rule = find("ACLR")) {
      auto in = readerFor(*rule);
      if (!asset::readClearanceRule(in, asset.alert_.clearance)) return damaged(in);
    }
    {
      auto in = readerFor(*find("ALRT"));
      if (!asset::readAlert(in, asset.distanceMap_, asset.alert_, asset.planning_)) return damaged(in);
    }
    SubgoalClearance clearance(asset.planning_);
    if (simple) {
      auto in = readerFor(*simple);
      SubgoalGraph graph;
      if (!NavGraphCodec::readSimple(in, asset.planning_, std::move(clearance), graph)) return damaged(in);
      asset.graph_ = std::move(graph);
    } else {
      auto in = readerFor(*twoLevel);
      TwoLevelSubgoalGraph graph;
      if (!NavGraphCodec::readTwoLevel(in, asset.planning_, std::move(clearance), graph)) return damaged(in);
      if (hierarchy) {
        auto hin = readerFor(*hierarchy);
        SubgoalHierarchy h;
        if (!NavGraphCodec::readHierarchy(hin, std::move(graph), h)) return damaged(hin);
        asset.graph_ = std::move(h);
      } else {
        asset.graph_ = std::move(graph);
      }
    }
    {
      auto in = readerFor(*find("SAPL"));
      if (!asset::readPolicy(in, MdpKind::SubgoalApproaching, asset.sa_)) return damaged(in);
    }
    {
      auto in = readerFor(*find("OAPL"));
      if (!asset::readPolicy(in, MdpKind::ObstacleAvoiding, asset.oa_)) return damaged(in);
    }
    if (const asset::ParsedSection* bake = find("BAKE")) {
      auto in = readerFor(*bake);
      if (!asset::readTextFields(in, "fields", asset.bakeInfo_) || !in.expectEnd()) return damaged(in);
    }
    // Reported only once the load has succeeded: a failed load's Error is its one report.
    for (const NavSectionInfo& section : asset.sections_)
      if (!section.known)
        detail::log(LogLevel::Warning, source + ": skipped the optional section " + section.type +
                                           ", unknown to this runtime (format version " +
                                           std::to_string(NavAsset::kFormatVersion) + "; a newer sgrl wrote it)");
    return asset;
  }
};

Result<NavAsset> NavAsset::load(const std::uint8_t* data, std::size_t size, const std::string& source) {
  if (data == nullptr && size != 0)
    return Error{source + ": no bytes were given (data is null)", ErrorCode::BadArgument};
  static constexpr std::uint8_t kEmpty = 0;
  return NavAssetReader::read(data ? data : &kEmpty, size, source);
}

Result<NavAsset> NavAsset::loadFile(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    return Error{"cannot open the level asset '" + path + "' (it does not exist; check the path)", ErrorCode::Io};
  if (!std::filesystem::is_regular_file(status))
    return Error{"cannot read the level asset '" + path + "': it is not a regular file (a folder?); give the .nav file",
                 ErrorCode::Io};
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file)
    return Error{"cannot open the level asset '" + path + "' (check the path and its read permission)", ErrorCode::Io};
  const std::streamoff end = file.tellg();
  if (end < 0) return Error{"cannot read the level asset '" + path + "' (is it a regular file?)", ErrorCode::Io};
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(end));
  file.seekg(0);
  if (!bytes.empty() && !file.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
    return Error{
        "cannot read the level asset '" + path + "' (read failed after " + std::to_string(file.gcount()) + " bytes)",
        ErrorCode::Io};
  return load(bytes.data(), bytes.size(), path);
}

}  // namespace sgrl
