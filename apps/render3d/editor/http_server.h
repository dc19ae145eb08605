// The editor's HTTP server, cpp-httplib in a plugin (librender3d_http.so, r3d/core/plugin.h)
// that only `render3d edit` opens: httplib brings OpenSSL, whose loading cost every other
// render3d run about 5 ms. The interface mirrors the part of httplib::Server the editor uses.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace editor::http {

inline constexpr int abi_version = 2;
inline constexpr const char* file_name = "librender3d_http.so";
inline constexpr const char* entry_point = "r3d_http_plugin_api";

struct Request {
  std::string method, path, body;
  std::map<std::string, std::string> headers;  // names in lower case
  std::map<std::string, std::string> params;   // of the query string
  std::vector<std::string> matches;            // of the route's pattern: [0] the whole path

  std::string header(const std::string& lower_case_name) const {
    auto it = headers.find(lower_case_name);
    return it == headers.end() ? std::string() : it->second;
  }
  bool has_param(const std::string& name) const { return params.count(name) != 0; }
  std::string param(const std::string& name) const { return has_param(name) ? params.at(name) : std::string(); }
};

struct Response {
  int status = 200;
  std::string body, content_type;
  std::vector<std::pair<std::string, std::string>> headers;

  void set_content(std::string b, std::string type) {
    body = std::move(b);
    content_type = std::move(type);
  }
};

// Against slow and greedy clients (slowloris): each connection is served by a thread of its own,
// and a client at per_client connections (or all clients at total) has its oldest connection
// that is not being answered closed to make room; when every one is being answered, the new
// one is refused.
struct ConnectionLimits {
  double request_seconds = 10;  // a request must arrive whole within this, however slowly
  double idle_seconds = 5;      // a kept-alive connection may wait this long for its next one
  double write_seconds = 10;    // the client must take each part of an answer within this
  int requests_per_connection = 100;
  long per_client = 32;         // connections from one address
  long total = 256;
};

using Handler = std::function<void(const Request&, Response&)>;
// Before routing: returns true when it answered the request itself.
using PreRouting = std::function<bool(const Request&, Response&)>;

class Server {
 public:
  virtual ~Server() = default;
  virtual void set_payload_max_length(std::size_t bytes) = 0;
  virtual void set_connection_limits(const ConnectionLimits& limits) = 0;
  virtual void pre_routing(PreRouting handler) = 0;
  virtual void get(const std::string& pattern, Handler handler) = 0;  // pattern: a regex of the path
  virtual void post(const std::string& pattern, Handler handler) = 0;
  // SO_REUSEADDR only: a port in use is an error.
  virtual int bind_to_any_port(const std::string& host) = 0;  // the port, or -1
  virtual bool bind_to_port(const std::string& host, int port) = 0;
  virtual bool listen_after_bind() = 0;  // until stop()
  virtual void stop() = 0;  // closes every connection; any thread
};

struct Api {
  int abi_version;
  std::unique_ptr<Server> (*create)();
};
using EntryPoint = const Api* (*)();

}  // namespace editor::http
