#pragma once
// The HTTP side of `sgrl serve`: the page at "/", the level and state as JSON, and the
// requests that change the world, on cpp-httplib. One lock round the session: requests
// and the stepping thread (which advances the world in real time, every 10 ms) take turns.
// Every failure is answered with a 4xx and {"error": "..."}: malformed JSON, bad fields,
// unknown ids (404), bodies over the limit (413), unknown routes (404). No request names a
// file: the page and its scripts are compiled into the binary.
#include <cstddef>
#include <functional>
#include <string>

#include "serve/world_session.h"

namespace sgrl::serve {

struct ServerSettings {
  std::string host = "127.0.0.1";        ///< address to bind: 127.0.0.1 (this machine only) by default
  int port = 8080;                       ///< TCP port, 0 to 65535; 0 picks a free one
  std::size_t maxBodyBytes = 16 * 1024;  ///< largest request body accepted, bytes
};

/// Binds, calls listening(url) once the socket is bound, then serves until stop is
/// requested (SIGINT or SIGTERM). Error when the address cannot be bound.
Status runViewerServer(WorldSession& session, const ServerSettings& settings,
                       const std::function<void(const std::string& url)>& listening);

}  // namespace sgrl::serve
