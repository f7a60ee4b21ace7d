// `sgrl render <map> -o out.png --layers grid,distance,alert`: the paper's Figure 3.
// Commas separate panels (laid out side by side); '+' stacks layers in one panel,
// drawn in order. A new layer is one entry in kLayers below.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "import/import_text.h"
#include "map_source.h"
#include "render/canvas.h"
#include "render/figure.h"
#include "render/graph_drawing.h"
#include "render/layers.h"
#include "render/png_io.h"
#include "sgrl/subgoal_graph.h"

namespace sgrl::cli {
namespace {

using tools::detail::formatNumber;

/// What layers draw from, computed on first use so a grid-only render stays cheap.
class RenderData {
 public:
  explicit RenderData(const MapSource& source) : source_(source) {}
  const Grid& grid() const { return source_.map.grid; }
  const AlertSettings& alert() const { return source_.alert; }
  /// Builds a map file's distance map (a baked level carries its own). Call before
  /// distanceMap(), distances(), planning() and buildSubgoalGraph().
  Status buildDistanceMap() {
    if (source_.asset || distanceMap_) return Status::success();
    Result<DistanceMap> built = cli::buildDistanceMap(source_);
    if (!built) return built.error();
    distanceMap_ = std::move(built).value();
    return Status::success();
  }
  const DistanceMap& distanceMap() const { return source_.asset ? source_.asset->distanceMap() : *distanceMap_; }
  const std::vector<double>& distances() {
    if (distances_.empty()) {
      const DistanceMap& map = distanceMap();
      distances_.resize(grid().cellCount());
      for (int y = 0; y < grid().height(); ++y)
        for (int x = 0; x < grid().width(); ++x) distances_[grid().index(x, y)] = map.distance(x, y);
    }
    return distances_;
  }
  const Grid& planning() {
    if (source_.asset) return source_.asset->planningGrid();
    if (!planning_) planning_ = planningGrid(distanceMap(), alert());
    return *planning_;
  }
  /// The subgoals and edges the subgoals, edges and path layers draw: a baked level's
  /// own graph (all levels of a two-level graph), else the Simple Subgoal Graph of the
  /// planning grid, built here. Call before subgoals() / edges().
  Status buildSubgoalGraph() {
    if (graphReady_) return Status::success();
    if (const NavAsset* asset = source_.asset.get()) {
      graph_ = tools::graphDrawing(*asset);
    } else {
      Result<SubgoalGraph> graph = SubgoalGraph::build(planning());
      if (!graph) return graph.error();
      graph_ = tools::graphDrawing(*graph);
      simpleGraph_ = std::move(graph).value();
    }
    graphReady_ = true;
    return Status::success();
  }
  const std::vector<Cell>& subgoals() const { return graph_.subgoals; }
  const std::vector<tools::CellEdge>& edges() const { return graph_.edges; }
  /// --path "X,Y:X,Y" (world coordinates): the refined path's cell centres, found by the
  /// baked graph of a .nav or the Simple Subgoal Graph.
  Status computePath(const std::string& spec) {
    double x0, y0, x1, y1;
    char tail;
    if (std::sscanf(spec.c_str(), "%lf,%lf:%lf,%lf%c", &x0, &y0, &x1, &y1, &tail) != 4)
      return Error{"--path '" + spec + "' is not valid; expected world coordinates X,Y:X,Y such as 2.5,3.5:40,12"};
    GridPath path;
    const Cell start = grid().worldToCell(Vec2{x0, y0}), goal = grid().worldToCell(Vec2{x1, y1});
    if (source_.asset) {
      NavQueryWorkspace workspace;
      source_.asset->findPath(start, goal, workspace, path);
    } else {
      SubgoalQueryWorkspace workspace;
      simpleGraph_->findPath(start, goal, workspace, path);
    }
    if (!path.found())
      return Error{"--path '" + spec + "': " + std::string(toString(path.status)) +
                   " on the planning grid (obstacles + alert cells); pick other points"};
    for (const Cell c : refineToCells(path.waypoints)) path_.push_back(grid().cellCenter(c.x, c.y));
    return Status::success();
  }
  const std::vector<Vec2>& pathPoints() const { return path_; }

 private:
  std::optional<SubgoalGraph> simpleGraph_;  // built for a map file (a baked level has its own)
  bool graphReady_ = false;
  tools::GraphDrawing graph_;
  std::vector<Vec2> path_;
  const MapSource& source_;
  std::optional<DistanceMap> distanceMap_;
  std::vector<double> distances_;
  std::optional<Grid> planning_;
};

struct Layer {
  const char* name;
  const char* caption;    // under the panel, after "(a) "
  bool needsDistanceMap;  // draws from the distance map (or what is built on it: alert cells, graph)
  void (*draw)(tools::Canvas& canvas, RenderData& data);
};

// Order is the order `--help` lists them in.
const Layer kLayers[] = {
    {"grid", "original map", false, [](tools::Canvas& c, RenderData& d) { tools::drawGridLayer(c, d.grid()); }},
    {"distance", "distance map", true,
     [](tools::Canvas& c, RenderData& d) { tools::drawDistanceLayer(c, d.grid(), d.distances()); }},
    {"alert", "alert areas", true,
     [](tools::Canvas& c, RenderData& d) { tools::drawAlertLayer(c, d.grid(), d.planning()); }},
    {"cells", "cell borders", false, [](tools::Canvas& c, RenderData& d) { tools::drawCellLinesLayer(c, d.grid()); }},
    {"subgoals", "subgoals", true,
     [](tools::Canvas& c, RenderData& d) { tools::drawSubgoalLayer(c, d.grid(), d.subgoals()); }},
    {"edges", "subgoal graph edges", true,
     [](tools::Canvas& c, RenderData& d) { tools::drawEdgeLayer(c, d.grid(), d.edges()); }},
    {"path", "SSG path (--path)", true,
     [](tools::Canvas& c, RenderData& d) { tools::drawPathLayer(c, d.pathPoints()); }},
};

std::string layerNames() {
  std::string names;
  for (const Layer& layer : kLayers) names += (names.empty() ? "" : ", ") + std::string(layer.name);
  return names;
}

const Layer* findLayer(const std::string& name) {
  for (const Layer& layer : kLayers)
    if (name == layer.name) return &layer;
  return nullptr;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.emplace_back(tools::detail::trim(part));
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

/// "grid,distance,alert+cells" -> panels of layers.
Result<std::vector<std::vector<const Layer*>>> parseLayers(const std::string& spec) {
  std::vector<std::vector<const Layer*>> panels;
  for (const std::string& panelSpec : split(spec, ',')) {
    std::vector<const Layer*> panel;
    std::vector<std::string> names = split(panelSpec, '+');
    if (names.empty()) names.emplace_back();  // ",," : an empty panel is an empty name
    for (const std::string& name : names) {
      if (name.empty())
        return Error{"--layers '" + spec +
                     "' has an empty layer name; write names separated by ',' (panels) or '+' (stacked)"};
      const Layer* layer = findLayer(name);
      if (layer == nullptr) return Error{"unknown layer '" + name + "' (expected one of: " + layerNames() + ")"};
      panel.push_back(layer);
    }
    panels.push_back(std::move(panel));
  }
  if (panels.empty()) return Error{"--layers is empty; expected one of: " + layerNames()};
  return panels;
}

std::string panelCaption(std::size_t index, const std::vector<const Layer*>& panel, std::size_t panelCount) {
  std::string caption = panelCount > 1 ? "(" + std::string(1, static_cast<char>('a' + index % 26)) + ") " : "";
  for (std::size_t i = 0; i < panel.size(); ++i) caption += (i ? " + " : "") + std::string(panel[i]->caption);
  return caption;
}

struct RenderOptions {
  MapSourceOptions map;
  std::string output;
  std::string layers = "grid,distance,alert";
  double scale = 0.0;
  bool noCaptions = false;
  bool stats = false;
  std::string path;  // --path X,Y:X,Y for the path layer
};

constexpr int kMaxImageSide = 16384;

void printStats(const MapSource& source, RenderData& data, const std::string& output, const tools::Image& figure,
                double pixelsPerCell, std::size_t panelCount) {
  const Grid& grid = data.grid();
  const double cells = static_cast<double>(grid.cellCount());
  const std::size_t blocked = grid.blockedCount();
  std::printf("map:          %s (%s), %d x %d cells, cell size %g\n", source.map.sourcePath.c_str(),
              source.map.format.c_str(), grid.width(), grid.height(), grid.cellSize());
  std::printf("blocked:      %zu cells (%.1f %%)\n", blocked, 100.0 * blocked / cells);
  const std::size_t alert = alertCellCount(data.distanceMap(), data.alert());
  std::printf("alert:        %zu cells (%.1f %%), threshold %g = robot radius %g + safety %g\n", alert,
              100.0 * alert / cells, data.alert().threshold(), data.alert().robotRadius, data.alert().safetyDistance);
  std::printf("plannable:    %zu cells (%.1f %%)\n", grid.cellCount() - blocked - alert,
              100.0 * (grid.cellCount() - blocked - alert) / cells);
  std::printf("max distance: %g world units\n", data.distanceMap().maxDistance());
  std::printf("image:        %s, %d x %d px, %zu panel%s at %g px per cell\n", output.c_str(), figure.width(),
              figure.height(), panelCount, panelCount == 1 ? "" : "s", pixelsPerCell);
}

int run(const RenderOptions& options) {
  Result<std::vector<std::vector<const Layer*>>> panels = parseLayers(options.layers);
  if (!panels) return badInput(panels.message());
  if (!std::isfinite(options.scale) || options.scale < 0.0)
    return badInput("--scale " + formatNumber(options.scale) +
                    " is not valid; expected pixels per cell > 0 (or 0 for automatic)");
  Result<MapSource> source = loadMapSource(options.map);
  if (!source) return badInput(source.message());
  const Grid& grid = source->map.grid;

  const auto arrangement = tools::chooseArrangement(grid.width(), grid.height(), static_cast<int>(panels->size()));
  const double pixelsPerCell =
      options.scale > 0.0
          ? options.scale
          : tools::autoPixelsPerCell(grid.width(), grid.height(), static_cast<int>(panels->size()), arrangement);
  const double panelWidth = grid.width() * pixelsPerCell;
  const double panelHeight = grid.height() * pixelsPerCell;
  const double panelsAlong = static_cast<double>(panels->size());
  const bool row = arrangement == tools::PanelArrangement::Row;
  if (panelWidth < 1.0 || panelHeight < 1.0)
    return badInput("--scale " + formatNumber(pixelsPerCell) + " makes the " + std::to_string(grid.width()) + " x " +
                    std::to_string(grid.height()) + " cell map smaller than one pixel; raise --scale");
  if (std::max(row ? panelWidth * panelsAlong : panelWidth, row ? panelHeight : panelHeight * panelsAlong) >
      kMaxImageSide)
    return badInput("--scale " + formatNumber(pixelsPerCell) + " makes panels of " +
                    std::to_string(static_cast<long long>(panelWidth)) + " x " +
                    std::to_string(static_cast<long long>(panelHeight)) + " px; the figure may be at most " +
                    std::to_string(kMaxImageSide) + " px a side (lower --scale)");

  RenderData data(*source);
  bool wantsPath = false, wantsGraph = !options.path.empty(), wantsDistanceMap = wantsGraph || options.stats;
  for (const auto& panel : *panels)
    for (const Layer* layer : panel) {
      const std::string name = layer->name;
      wantsPath = wantsPath || name == "path";
      wantsGraph = wantsGraph || name == "path" || name == "subgoals" || name == "edges";
      wantsDistanceMap = wantsDistanceMap || layer->needsDistanceMap;
    }
  if (wantsPath && options.path.empty()) return badInput("layer 'path' needs --path X,Y:X,Y (world coordinates)");
  if (wantsDistanceMap)
    if (Status built = data.buildDistanceMap(); !built) return badInput(built.message());
  if (wantsGraph)
    if (Status built = data.buildSubgoalGraph(); !built) return badInput(built.message());
  if (!options.path.empty())
    if (Status found = data.computePath(options.path); !found) return badInput(found.message());
  std::vector<tools::FigurePanel> figurePanels;
  for (std::size_t i = 0; i < panels->size(); ++i) {
    tools::Canvas canvas = tools::Canvas::forGrid(grid, pixelsPerCell);
    for (const Layer* layer : (*panels)[i]) layer->draw(canvas, data);
    figurePanels.push_back(
        {std::move(canvas.image()), options.noCaptions ? "" : panelCaption(i, (*panels)[i], panels->size())});
  }
  const tools::Image figure = tools::composeFigure(figurePanels, arrangement);
  if (Status written = tools::writePng(figure, options.output); !written) return badInput(written.message());
  if (options.stats) printStats(*source, data, options.output, figure, pixelsPerCell, panels->size());
  return kExitOk;
}

const CommandRegistration registration{
    "render", "Draw map layers (grid, distance map, alert areas) to a PNG, as in the paper's Figure 3",
    [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<RenderOptions>();
      addMapSourceOptions(sub, options->map);
      sub.add_option("-o,--output", options->output, "PNG file to write (replaced atomically)")->required();
      sub.add_option("--layers", options->layers,
                     "Layers to draw: ',' separates panels (side by side), '+' stacks layers in one panel. "
                     "One of: " +
                         layerNames())
          ->capture_default_str();
      sub.add_option("--scale", options->scale,
                     "Pixels per cell (> 0, may be fractional); 0 = automatic, the figure about 1400 px wide")
          ->capture_default_str();
      sub.add_option("--path", options->path,
                     "Start and goal X,Y:X,Y in world coordinates for the 'path' layer (refined SSG path)");
      sub.add_flag("--no-captions", options->noCaptions, "Leave out the '(a) original map' captions");
      sub.add_flag("--stats", options->stats,
                   "Print map size, blocked/alert cell counts, max distance and the image size");
      sub.footer(
          "Layers: grid = blocked black, free white (Fig. 3a); distance = brighter with distance to the "
          "nearest obstacle, normalised by the largest distance, obstacles black (Fig. 3b); alert = alert "
          "cells light yellow, obstacles black (Fig. 3c); cells = faint cell borders; subgoals = light blue, edges = "
          "red "
          "subgoal graph edges (Fig. 3d, on the planning grid); path = the refined SSG path of --path, blue.\n"
          "Example: sgrl render samples/office/office.tmj -o office.png --layers grid,distance,alert+cells");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli
