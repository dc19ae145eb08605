// librender3d_http.so: editor::http::Server (http_server.h) over cpp-httplib.
#include "http_server.h"

#include <httplib.h>

#include <cctype>
#include <sys/socket.h>

namespace {

using namespace editor::http;

Request request_of(const httplib::Request& in) {
  Request r;
  r.method = in.method;
  r.body = in.body;
  for (const auto& [name, value] : in.headers) {
    std::string lower = name;
    for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
    r.headers.emplace(lower, value);  // the first of repeated headers, as get_header_value
  }
  for (const auto& [name, value] : in.params) r.params.emplace(name, value);
  for (const auto& m : in.matches) r.matches.push_back(m.str());
  return r;
}

void answer(const Response& in, httplib::Response& out) {
  out.status = in.status;
  for (const auto& [name, value] : in.headers) out.set_header(name, value);
  if (!in.content_type.empty() || !in.body.empty()) out.set_content(in.body, in.content_type.c_str());
}

httplib::Server::Handler wrap(Handler handler) {
  return [handler = std::move(handler)](const httplib::Request& req, httplib::Response& res) {
    Response r;
    handler(request_of(req), r);
    answer(r, res);
  };
}

class HttplibServer final : public Server {
 public:
  HttplibServer() {
    // httplib's default also sets SO_REUSEPORT, which lets a second server share a port
    // taken by the first (and get half of its requests).
    server_.set_socket_options([](int sock) {
      int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
  }
  void set_payload_max_length(std::size_t bytes) override { server_.set_payload_max_length(bytes); }
  void pre_routing(PreRouting handler) override {
    server_.set_pre_routing_handler([handler = std::move(handler)](const httplib::Request& req, httplib::Response& res) {
      Response r;
      if (!handler(request_of(req), r)) return httplib::Server::HandlerResponse::Unhandled;
      answer(r, res);
      return httplib::Server::HandlerResponse::Handled;
    });
  }
  void get(const std::string& pattern, Handler handler) override { server_.Get(pattern, wrap(std::move(handler))); }
  void post(const std::string& pattern, Handler handler) override { server_.Post(pattern, wrap(std::move(handler))); }
  int bind_to_any_port(const std::string& host) override { return server_.bind_to_any_port(host); }
  bool bind_to_port(const std::string& host, int port) override { return server_.bind_to_port(host, port); }
  bool listen_after_bind() override { return server_.listen_after_bind(); }
  void stop() override { server_.stop(); }

 private:
  httplib::Server server_;
};

std::unique_ptr<Server> create() { return std::make_unique<HttplibServer>(); }

const Api api{abi_version, &create};

}  // namespace

extern "C" __attribute__((visibility("default"))) const Api* r3d_http_plugin_api() { return &api; }
