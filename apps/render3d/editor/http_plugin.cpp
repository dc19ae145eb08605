// librender3d_http.so: editor::http::Server (http_server.h) over cpp-httplib.
//
// httplib's own connection handling gives slow clients the server: each connection holds one
// of a few worker threads for as long as its client keeps sending a byte before the read
// timeout, so a dozen sockets dripping a header line every 2 s locked everyone out
// (slowloris). Here each connection has a thread of its own, each request must arrive whole
// within ConnectionLimits::request_seconds, and a client at its cap of connections has its
// oldest one that is not being answered closed to make room.
#include "http_server.h"

#include <httplib.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <list>
#include <mutex>
#include <thread>

namespace {

using namespace editor::http;
using Clock = std::chrono::steady_clock;

Request request_of(const httplib::Request& in) {
  Request r;
  r.method = in.method;
  r.path = in.path;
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

// Milliseconds until t (0 when past), for poll(): rounded up, so that a wait that times out
// has reached t (a read that ends early is not late, and would keep the connection).
int ms_until(Clock::time_point t) {
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(t - Clock::now()).count();
  return int(std::clamp<long long>(ms, 0, 1 << 30));
}

bool wait_for(int fd, short events, Clock::time_point until) {
  for (;;) {
    pollfd p{fd, events, 0};
    const int n = poll(&p, 1, ms_until(until));
    if (n > 0) return (p.revents & (events | POLLHUP | POLLERR)) != 0;
    if (n == 0 || errno != EINTR) return false;
  }
}

std::string peer_address(int fd, int* port = nullptr) {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  if (getpeername(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) return {};
  char text[INET6_ADDRSTRLEN] = "";
  if (addr.ss_family == AF_INET) {
    const auto* a = reinterpret_cast<const sockaddr_in*>(&addr);
    inet_ntop(AF_INET, &a->sin_addr, text, sizeof text);
    if (port) *port = ntohs(a->sin_port);
  } else if (addr.ss_family == AF_INET6) {
    const auto* a = reinterpret_cast<const sockaddr_in6*>(&addr);
    inet_ntop(AF_INET6, &a->sin6_addr, text, sizeof text);
    if (port) *port = ntohs(a->sin6_port);
  }
  return text;
}

// A connection's socket as httplib reads and writes it: buffered reads that fail once the
// request's deadline has passed (however slowly the bytes come), writes that wait at most
// write_seconds for the client to take each part.
class DeadlineStream final : public httplib::Stream {
 public:
  DeadlineStream(int fd, double write_seconds) : fd_(fd), write_wait_(seconds(write_seconds)) {}

  // The next request: it must have arrived whole by then.
  void set_deadline(Clock::time_point t) { deadline_ = t; }
  // Whether a first byte comes (or is buffered) before `until`.
  bool wait_for_request(Clock::time_point until) { return begin_ < end_ || wait_for(fd_, POLLIN, until); }

  // Whether a read failed because the request's time was up.
  bool late() const { return late_; }

  bool is_readable() const override { return begin_ < end_ || wait_for(fd_, POLLIN, deadline_); }
  bool is_writable() const override { return wait_for(fd_, POLLOUT, Clock::now() + write_wait_); }
  ssize_t read(char* ptr, size_t size) override {
    if (begin_ == end_) {
      // Past the deadline even when bytes are there: a client dripping them must not keep it.
      if (Clock::now() >= deadline_ || !wait_for(fd_, POLLIN, deadline_)) {
        late_ = Clock::now() >= deadline_;
        return -1;
      }
      const ssize_t n = recv(fd_, buffer_, sizeof buffer_, 0);
      if (n <= 0) return n;
      begin_ = 0;
      end_ = std::size_t(n);
    }
    const std::size_t n = std::min(size, end_ - begin_);
    std::copy_n(buffer_ + begin_, n, ptr);
    begin_ += n;
    return ssize_t(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    if (!is_writable()) return -1;
    return send(fd_, ptr, size, MSG_NOSIGNAL);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override { ip = peer_address(fd_, &port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_in addr{};
    socklen_t len = sizeof addr;
    char text[INET_ADDRSTRLEN] = "";
    if (getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) == 0 && addr.sin_family == AF_INET) {
      inet_ntop(AF_INET, &addr.sin_addr, text, sizeof text);
      port = ntohs(addr.sin_port);
    }
    ip = text;
  }
  socket_t socket() const override { return fd_; }

  static Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }

 private:
  int fd_;
  Clock::duration write_wait_;
  Clock::time_point deadline_ = Clock::now();
  char buffer_[4096];
  std::size_t begin_ = 0, end_ = 0;
  bool late_ = false;
};

// One thread per connection (the caps below bound them), joined at shutdown.
class ThreadPerConnection final : public httplib::TaskQueue {
 public:
  void enqueue(std::function<void()> fn) override {
    {
      std::lock_guard lock(mutex_);
      ++running_;
    }
    std::thread([this, fn = std::move(fn)] {
      fn();
      std::lock_guard lock(mutex_);
      if (--running_ == 0) done_.notify_all();
    }).detach();
  }
  void shutdown() override {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return running_ == 0; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable done_;
  std::size_t running_ = 0;
};

struct Connection {
  int fd;
  std::string client;      // the peer's address
  bool answering = false;  // its request is read and being answered: not to be closed
  bool evicted = false;    // closed to make room; its thread is ending
};

thread_local Connection* current_connection = nullptr;  // the connection this thread serves

class GuardedServer final : public httplib::Server {
 public:
  GuardedServer() {
    new_task_queue = [] { return new ThreadPerConnection; };
  }
  void set_limits(const ConnectionLimits& l) {
    limits_ = l;
    // What the answers' Keep-Alive header says.
    set_keep_alive_max_count(std::size_t(l.requests_per_connection));
    set_keep_alive_timeout(time_t(l.idle_seconds));
  }

  // Closes every connection, so their threads end now rather than at their deadlines.
  void close_all() {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    for (auto& c : connections_) ::shutdown(c.fd, SHUT_RDWR);
  }

 private:
  bool process_and_close_socket(socket_t sock) override {
    std::list<Connection>::iterator self;
    if (!admit(sock, self)) {
      ::shutdown(sock, SHUT_RDWR);
      ::close(sock);
      return false;
    }
    current_connection = &*self;
    DeadlineStream stream(sock, limits_.write_seconds);
    bool ok = false;
    for (int count = 0; count < limits_.requests_per_connection; ++count) {
      const auto now = Clock::now();
      // The first request is expected at once; later ones (keep-alive) may wait idle_seconds.
      const auto wait = DeadlineStream::seconds(count == 0 ? limits_.request_seconds : limits_.idle_seconds);
      if (!stream.wait_for_request(now + wait)) break;
      stream.set_deadline(Clock::now() + DeadlineStream::seconds(limits_.request_seconds));
      bool closed = false;
      ok = process_request(stream, count + 1 == limits_.requests_per_connection, closed, nullptr);
      {
        std::lock_guard lock(mutex_);
        self->answering = false;
      }
      if (!ok || closed || stream.late()) break;  // a late request ends the connection
    }
    current_connection = nullptr;
    {
      std::lock_guard lock(mutex_);
      connections_.erase(self);  // before the close: an eviction never meets a reused fd
    }
    ::shutdown(sock, SHUT_RDWR);
    ::close(sock);
    return ok;
  }

  // Registers a new connection within the caps: at a cap, the oldest connection (of this
  // client, else of any) that is not being answered is closed to make room; when all are being
  // answered the new one is refused.
  bool admit(int fd, std::list<Connection>::iterator& self) {
    const std::string client = peer_address(fd);
    std::lock_guard lock(mutex_);
    if (stopping_) return false;
    auto evict_oldest = [&](bool same_client) {
      for (auto& c : connections_)
        if (!c.answering && !c.evicted && (!same_client || c.client == client)) {
          ::shutdown(c.fd, SHUT_RDWR);  // its thread sees the end and closes it
          c.evicted = true;
          return true;
        }
      return false;
    };
    auto live = [&](bool same_client) {
      return std::count_if(connections_.begin(), connections_.end(),
                           [&](const Connection& c) { return !c.evicted && (!same_client || c.client == client); });
    };
    if (live(true) >= limits_.per_client && !evict_oldest(true)) return false;
    if (live(false) >= limits_.total && !evict_oldest(false)) return false;
    connections_.push_back({fd, client});
    self = std::prev(connections_.end());
    return true;
  }

 public:
  // Called once a request is read, before it is routed: from here on it is being answered.
  void mark_answering() {
    if (!current_connection) return;
    std::lock_guard lock(mutex_);
    current_connection->answering = true;
  }

 private:
  ConnectionLimits limits_;
  std::mutex mutex_;
  std::list<Connection> connections_;
  bool stopping_ = false;
};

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
  void set_connection_limits(const ConnectionLimits& limits) override { server_.set_limits(limits); }
  void pre_routing(PreRouting handler) override { route(std::move(handler)); }
  void get(const std::string& pattern, Handler handler) override { server_.Get(pattern, wrap(std::move(handler))); }
  void post(const std::string& pattern, Handler handler) override { server_.Post(pattern, wrap(std::move(handler))); }
  int bind_to_any_port(const std::string& host) override { return server_.bind_to_any_port(host); }
  bool bind_to_port(const std::string& host, int port) override { return server_.bind_to_port(host, port); }
  bool listen_after_bind() override { return server_.listen_after_bind(); }
  void stop() override {
    server_.close_all();
    server_.stop();
  }

 private:
  void route(PreRouting handler) {
    server_.set_pre_routing_handler([handler = std::move(handler)](const httplib::Request& req,
                                                                   httplib::Response& res) {
      Response r;
      if (!handler || !handler(request_of(req), r)) return httplib::Server::HandlerResponse::Unhandled;
      answer(r, res);
      return httplib::Server::HandlerResponse::Handled;
    });
  }
  // A route's handler runs once the request is read whole (a body too, which pre-routing comes
  // before): from then on its connection is being answered, not to be closed for room.
  httplib::Server::Handler wrap(Handler handler) {
    return [this, handler = std::move(handler)](const httplib::Request& req, httplib::Response& res) {
      server_.mark_answering();
      Response r;
      handler(request_of(req), r);
      answer(r, res);
    };
  }

  GuardedServer server_;
};

std::unique_ptr<Server> create() { return std::make_unique<HttplibServer>(); }

const Api api{abi_version, &create};

}  // namespace

extern "C" __attribute__((visibility("default"))) const Api* r3d_http_plugin_api() { return &api; }
