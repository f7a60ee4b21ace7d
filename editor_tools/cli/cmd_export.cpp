// `sgrl export <map|level.nav> --layer grid|alert|distance -o FILE`: a raw layer as CSV.
// Rows run top-down, as in images and MovingAI files (the opposite of Grid's rows).
#include <charconv>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "command.h"
#include "map_source.h"
#include "render/atomic_file.h"

namespace sgrl::cli {
namespace {

constexpr const char* kLayerNames = "grid, alert, distance";

struct ExportOptions {
  MapSourceOptions map;
  std::string layer;
  std::string output;
};

/// One CSV line per map row, the top row (y = height - 1) first; `cell` appends
/// the value of cell (x, y).
template <class AppendCell>
std::string topDownCsv(const Grid& grid, AppendCell&& cell) {
  std::string csv;
  csv.reserve(grid.cellCount() * 2);
  for (int y = grid.height() - 1; y >= 0; --y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (x > 0) csv += ',';
      cell(csv, x, y);
    }
    csv += '\n';
  }
  return csv;
}

/// Shortest text that reads back as exactly `value` (so always exact to 1e-6).
void appendExact(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

int run(const ExportOptions& options) {
  if (options.layer != "grid" && options.layer != "alert" && options.layer != "distance")
    return badInput("unknown layer '" + options.layer + "' (expected one of: " + kLayerNames + ")");
  Result<MapSource> source = loadMapSource(options.map);
  if (!source) return badInput(source.message());
  const Grid& grid = source->map.grid;

  std::string csv;
  if (options.layer == "grid") {
    csv = topDownCsv(grid, [&](std::string& out, int x, int y) { out += grid.blocked(x, y) ? '1' : '0'; });
  } else {
    // A baked level carries its distance map and planning grid; a map file builds them.
    std::optional<DistanceMap> built;
    if (!source->asset) {
      Result<DistanceMap> map = buildDistanceMap(*source);
      if (!map) return badInput(map.message());
      built.emplace(std::move(map).value());
    }
    const DistanceMap& distances = source->asset ? source->asset->distanceMap() : *built;
    if (options.layer == "alert") {
      const Grid planning = source->asset ? source->asset->planningGrid() : planningGrid(distances, source->alert);
      csv = topDownCsv(planning, [&](std::string& out, int x, int y) { out += planning.blocked(x, y) ? '1' : '0'; });
    } else {
      csv = topDownCsv(grid, [&](std::string& out, int x, int y) { appendExact(out, distances.distance(x, y)); });
    }
  }

  if (options.output == "-") {
    std::cout << csv << std::flush;
    return std::cout ? kExitOk : badInput("cannot write the CSV to standard output");
  }
  if (Status written = tools::writeFileAtomically(options.output, csv); !written) return badInput(written.message());
  return kExitOk;
}

const CommandRegistration registration{
    "export", "Write a raw map layer (grid, alert, distance) as CSV, rows top-down", [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<ExportOptions>();
      addMapSourceOptions(sub, options->map);
      sub.add_option("--layer", options->layer,
                     "grid: 1 = blocked, 0 = free; alert: 1 = blocked or alert cell (the planning grid), "
                     "0 = free for planning; distance: world units to the nearest obstacle, 0 on blocked")
          ->required();
      sub.add_option("-o,--output", options->output, "CSV file to write (replaced atomically); - = standard output")
          ->required();
      sub.footer(
          "CSV orientation: one line per map row, the TOP row of the map first (as in images and MovingAI "
          ".map files), cells left to right separated by commas. Line k (counting from 0) holds cell row "
          "y = height - 1 - k of sgrl's grid, whose row 0 is at the bottom. Distances are printed with "
          "the shortest decimal text that reads back as the exact double.");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli
