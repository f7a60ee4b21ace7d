#include "serve/viewer_server.h"

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <mutex>
#include <thread>

#include "serve/viewer_page.h"

namespace sgrl::serve {
namespace {

std::atomic<httplib::Server*> runningServer{nullptr};
std::atomic<bool> stopRequested{false};

extern "C" void stopOnSignal(int) {
  stopRequested.store(true);
  if (httplib::Server* server = runningServer.load()) server->stop();
}

void answerJson(httplib::Response& response, int status, const nlohmann::json& body) {
  response.status = status;
  response.set_content(body.dump(), "application/json");
}

void answerError(httplib::Response& response, int status, const std::string& message) {
  answerJson(response, status, {{"error", message}});
}

int statusFor(const Error& error) { return error.code == ErrorCode::StaleHandle ? 404 : 400; }

using SessionCall = Result<nlohmann::json> (WorldSession::*)(const nlohmann::json&);

}  // namespace

Status runViewerServer(WorldSession& session, const ServerSettings& settings,
                       const std::function<void(const std::string& url)>& listening) {
  httplib::Server server;
  std::mutex lock;
  server.set_payload_max_length(settings.maxBodyBytes);
  server.set_read_timeout(5, 0);
  server.set_write_timeout(5, 0);

  server.Get("/", [](const httplib::Request&, httplib::Response& response) {
    response.set_header("Cache-Control", "no-store");
    response.set_content(livePageHtml(), "text/html; charset=utf-8");
  });
  server.Get("/api/level", [&](const httplib::Request&, httplib::Response& response) {
    std::lock_guard<std::mutex> guard(lock);
    answerJson(response, 200, session.level());
  });
  server.Get("/api/state", [&](const httplib::Request& request, httplib::Response& response) {
    const Result<std::int64_t> since =
        integerParameter("since", request.get_param_value("since"), 0, std::int64_t{1} << 62, 0);
    if (!since) return answerError(response, 400, since.message());
    const Result<std::int64_t> selected =
        integerParameter("selected", request.get_param_value("selected"), 0, std::int64_t{1} << 62, 0);
    if (!selected) return answerError(response, 400, selected.message());
    std::lock_guard<std::mutex> guard(lock);
    answerJson(response, 200, session.state(static_cast<std::uint64_t>(*since), *selected));
  });
  server.Get("/api/replay.html", [&](const httplib::Request&, httplib::Response& response) {
    std::lock_guard<std::mutex> guard(lock);
    Result<nlohmann::json> replay = session.replay();
    if (!replay) return answerError(response, 409, replay.message());
    response.set_header("Content-Disposition", "attachment; filename=\"sgrl-replay.html\"");
    response.set_content(replayPageHtml(*replay), "text/html; charset=utf-8");
  });

  const std::pair<const char*, SessionCall> posts[] = {
      {"/api/agents", &WorldSession::addAgent},
      {"/api/agents/goal", &WorldSession::setGoal},
      {"/api/agents/remove", &WorldSession::removeAgent},
      {"/api/agents/spawn", &WorldSession::spawn},
      {"/api/obstacles", &WorldSession::addBox},
      {"/api/obstacles/move", &WorldSession::moveBox},
      {"/api/obstacles/remove", &WorldSession::removeBox},
      {"/api/control", &WorldSession::control},
      {"/api/record", &WorldSession::record},
  };
  for (const auto& [route, call] : posts) {
    server.Post(route, [&session, &lock, call = call](const httplib::Request& request, httplib::Response& response) {
      Result<nlohmann::json> body = parseRequestObject(request.body);
      if (!body) return answerError(response, 400, body.message());
      std::lock_guard<std::mutex> guard(lock);
      Result<nlohmann::json> answer = (session.*call)(*body);
      if (!answer) return answerError(response, statusFor(answer.error()), answer.message());
      answerJson(response, 200, *answer);
    });
  }

  // What httplib answers itself (no route, body too large, unreadable request) gets a JSON
  // error too; an exception in a handler becomes a 500 and never stops the server.
  server.set_error_handler([](const httplib::Request& request, httplib::Response& response) {
    if (!response.body.empty()) return;
    std::string message = "request failed";
    if (response.status == 404) message = "no such route: " + request.method + " " + request.path;
    if (response.status == 413) message = "the request body is too large; bodies are small JSON objects";
    if (response.status == 400) message = "the request is not valid HTTP";
    if (response.status == 414) message = "the request line is too long; the routes take short paths";
    answerError(response, response.status, message);
  });
  server.set_exception_handler([](const httplib::Request&, httplib::Response& response, const std::exception_ptr&) {
    answerError(response, 500, "internal error while answering the request; the server goes on");
  });

  const int port = settings.port == 0 ? server.bind_to_any_port(settings.host)
                                      : (server.bind_to_port(settings.host, settings.port) ? settings.port : -1);
  if (port < 0)
    return Error{"cannot listen on " + settings.host + ":" + std::to_string(settings.port) +
                     " (in use, or not an address of this machine); pick another --port or --host",
                 ErrorCode::Io};

  std::atomic<bool> stepping{true};
  std::thread stepper([&] {
    auto last = std::chrono::steady_clock::now();
    while (stepping.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      const auto now = std::chrono::steady_clock::now();
      const double wall = std::chrono::duration<double>(now - last).count();
      last = now;
      std::lock_guard<std::mutex> guard(lock);
      if (Status advanced = session.advance(wall); !advanced)
        std::fprintf(stderr, "warning: stepping the world failed: %s\n", advanced.message().c_str());
    }
  });
  runningServer.store(&server);
  std::signal(SIGINT, stopOnSignal);
  std::signal(SIGTERM, stopOnSignal);
  const std::string shownHost = settings.host == "0.0.0.0" ? "127.0.0.1" : settings.host;
  listening("http://" + shownHost + ":" + std::to_string(port) + "/");
  const bool served = server.listen_after_bind();
  runningServer.store(nullptr);
  stepping.store(false);
  stepper.join();
  if (!served && !stopRequested.load()) return Error{"the server stopped on a socket error", ErrorCode::Io};
  return Status::success();
}

}  // namespace sgrl::serve
