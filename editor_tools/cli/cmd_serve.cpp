// `sgrl serve level.nav`: the live viewer (docs/viewer.md). A local HTTP server runs a real
// NavWorld on the level and serves one page that shows it and lets the user place NPCs,
// goals and boxes; the world steps on the server at the fixed 0.1 s step.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "route_pairs.h"
#include "scene_run.h"
#include "serve/viewer_server.h"
#include "serve/world_session.h"
#include "sgrl/nav_asset.h"

namespace sgrl::cli {
namespace {

struct ServeOptions {
  std::string level;
  serve::ServerSettings server;
  int maxAgents = 500;
  int maxObstacles = 200;
  std::string agentStyle = "paper";
  double radius = 0.0;
  CLI::Option* radiusOption = nullptr;
  std::uint64_t seed = 1;
};

std::string baseName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

int run(const ServeOptions& options) {
  if (options.server.port < 0 || options.server.port > 65535)
    return badInput("--port " + std::to_string(options.server.port) +
                    " is not valid; expected 0 to 65535 (0: any free port)");
  if (options.agentStyle != "paper" && options.agentStyle != "tight")
    return badInput(
        "--agent '" + options.agentStyle +
        "' is not valid; expected paper (the paper's agent) or tight (corridors a few agent widths across)");
  if (options.server.maxBodyBytes < 256 || options.server.maxBodyBytes > 1024 * 1024)
    return badInput("--max-body " + std::to_string(options.server.maxBodyBytes) +
                    " is not valid; expected 256 to 1048576 bytes");
  Result<NavAsset> loaded = NavAsset::loadFile(options.level);
  if (!loaded) return badInput(loaded.message());
  auto asset = std::make_shared<const NavAsset>(std::move(*loaded));

  AgentOptions agent;
  agent.radius = asset->alert().robotRadius;  // the size the level was baked for, unless --radius
  if (options.radiusOption->count() > 0) {
    if (!(options.radius > 0.0) || !std::isfinite(options.radius))
      return badInput("--radius is not valid; expected the NPCs' radius in world units > 0");
    agent.radius = options.radius;
  }
  if (options.agentStyle == "tight") agent = withTightSpaces(agent);

  const Grid& planning = asset->planningGrid();
  std::vector<Cell> cells = cellsThatFit(largestComponent(planning), asset->distanceMap(), agent.radius);
  const double span = RoutePairDraws(planning, cells, 0.0, 0).span();
  // Goals at least half the level away, as `sgrl run --agents` draws them: routes that cross it.
  auto draws = std::make_shared<RoutePairDraws>(planning, std::move(cells), 0.5 * span, options.seed);
  serve::SessionSettings settings;
  settings.agent = agentDef(agent, {});
  settings.maxAgents = options.maxAgents;
  settings.maxObstacles = options.maxObstacles;
  settings.levelName = baseName(options.level);
  settings.drawRoute = [draws]() -> Result<serve::RandomRoute> {
    Result<RoutePair> pair = draws->next();
    if (!pair) return pair.error();
    return serve::RandomRoute{pair->from, pair->to};
  };
  Result<serve::WorldSession> session = serve::WorldSession::create(asset, std::move(settings));
  if (!session) return badInput(session.message());

  const Status served = serve::runViewerServer(*session, options.server, [&](const std::string& url) {
    // One parseable line on stdout (tests read the URL from it); the rest on stderr.
    std::printf("serving %s at %s\n", baseName(options.level).c_str(), url.c_str());
    std::fflush(stdout);
    std::fprintf(stderr, "open %s in a browser; Ctrl-C stops the server\n", url.c_str());
  });
  if (!served) return badInput(served.message());
  return kExitOk;
}

const CommandRegistration registration{
    "serve", "Live level viewer in the browser: a local server runs a NavWorld on the level and serves its page",
    [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<ServeOptions>();
      sub.add_option("level", options->level, "Baked level (.nav, from sgrl bake)")->required();
      sub.add_option("--host", options->server.host,
                     "Address to listen on (127.0.0.1: this machine only; 0.0.0.0: every network, at your risk)")
          ->capture_default_str();
      sub.add_option("--port", options->server.port, "TCP port; 0 picks a free one (the URL is printed)")
          ->capture_default_str();
      sub.add_option("--max-agents", options->maxAgents, "Most NPCs in the world at once (1 to 10000)")
          ->capture_default_str();
      sub.add_option("--max-obstacles", options->maxObstacles, "Most boxes in the world at once (0 to 10000)")
          ->capture_default_str();
      sub.add_option("--max-body", options->server.maxBodyBytes, "Largest request body accepted, bytes")
          ->capture_default_str();
      sub.add_option("--agent", options->agentStyle,
                     "paper: the paper's agent (AgentDef{}); tight: the options for corridors a few agent widths "
                     "across (tightSpacesAgentDef(), as sgrl run --agent tight)")
          ->capture_default_str();
      options->radiusOption = sub.add_option(
          "--radius", options->radius, "The NPCs' disk radius, world units (default: the level's baked robot radius)");
      sub.add_option("--seed", options->seed, "Seed of the starts and goals of \"spawn N\"")->capture_default_str();
      sub.footer(
          "Exit status: 0 when stopped (Ctrl-C or SIGTERM), 2 on bad input or when the port cannot be bound.\n"
          "Example: sgrl serve build/demo/office.nav --port 8080   (then open http://127.0.0.1:8080/)");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli
