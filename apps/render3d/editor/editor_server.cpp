// The HTTP side of `render3d edit`: the embedded page and a small JSON API over EditorSession.
// Bound to 127.0.0.1 only. Requests naming another host (DNS rebinding), API requests another
// site's page makes the browser send (Sec-Fetch-Site, Origin, Referer) and non-JSON posts are
// refused. See docs/security.md.
#include "editor_assets.h"
#include "editor_command.h"
#include "editor_session.h"
#include "http_server.h"

#include "r3d/core/cancel.h"
#include "r3d/core/error.h"
#include "r3d/core/plugin.h"
#include "r3d/io/atomic_file.h"

#include <CLI/CLI.hpp>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <pthread.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace editor {
namespace {

using nlohmann::json;

void send_json(http::Response& res, const json& j, int status = 200) {
  res.status = status;
  res.set_content(j.dump(), "application/json");
}

void send_error(http::Response& res, const r3d::Error& e) {
  // 503: past the request's deadline or cancelled (try again, with less); 400: a bad request.
  const int status = dynamic_cast<const r3d::UsageError*>(&e)       ? 400
                     : dynamic_cast<const r3d::CancelledError*>(&e) ? 503
                                                                    : 500;
  send_json(res, {{"ok", false}, {"error", e.message()}, {"diagnostics", json::array({json::parse(r3d::Diagnostic::from(e).json())})}},
            status);
}

// Runs an API handler: JSON in, JSON out, library errors as JSON with a status.
template <class F>
void api(const http::Request& req, http::Response& res, F&& handler) {
  try {
    json body;
    if (req.method == "POST") {
      body = json::parse(req.body, nullptr, false);
      if (body.is_discarded()) throw r3d::UsageError("the request body is not JSON");
    }
    send_json(res, handler(body));
  } catch (const r3d::Error& e) {
    send_error(res, e);
  } catch (const std::bad_alloc&) {
    send_error(res, r3d::Error("out of memory"));
  } catch (const std::exception& e) {
    send_error(res, r3d::Error(std::string("internal error: ") + e.what()));
  }
}

// A private folder for the session's scratch files, removed when the session ends. Its name
// holds the editor's process id: an editor that was killed left a folder that the next one
// removes (only the user's own folders, of processes that are gone).
struct ScratchDir {
  std::string path;
  ScratchDir() {
    const std::filesystem::path temp = std::filesystem::temp_directory_path();
    remove_stale(temp);
    std::string tmpl = (temp / ("render3d-edit-" + std::to_string(getpid()) + "-XXXXXX")).string();
    if (!mkdtemp(tmpl.data())) throw r3d::IoError("cannot create a temporary folder in " + tmpl);
    path = tmpl;
  }
  static void remove_stale(const std::filesystem::path& temp) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(temp, ec)) {
      const std::string name = entry.path().filename().string(), prefix = "render3d-edit-";
      struct stat st {};
      if (name.rfind(prefix, 0) != 0 || lstat(entry.path().c_str(), &st) != 0 || !S_ISDIR(st.st_mode) ||
          st.st_uid != getuid())
        continue;
      const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
      if (pid > 0 && kill(pid_t(pid), 0) != 0 && errno == ESRCH) std::filesystem::remove_all(entry.path(), ec);
    }
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::unique_ptr<http::Server> create_server() {
  std::string why_not;
  auto entry = reinterpret_cast<http::EntryPoint>(r3d::open_plugin(http::file_name, http::entry_point, why_not));
  const http::Api* api = entry ? entry() : nullptr;
  if (api && api->abi_version != http::abi_version) {
    api = nullptr;
    why_not = std::string(http::file_name) + " is from another version of render3d";
  }
  if (!api) throw r3d::Error("the editor needs its HTTP server: " + why_not);
  return api->create();
}

bool host_allowed(const std::string& host, int port) {
  const std::string p = ":" + std::to_string(port);
  return host == "127.0.0.1" + p || host == "localhost" + p;
}

// Whether a URL (an Origin, a Referer) is one of this server's own: http://HOST:PORT[/...].
bool own_url(const std::string& url, int port) {
  const std::string scheme = "http://";
  if (url.rfind(scheme, 0) != 0) return false;
  const std::string rest = url.substr(scheme.size());
  return host_allowed(rest.substr(0, rest.find('/')), port);
}

// Why a request comes from another site's page, or "" when it does not: the browser says so in
// Sec-Fetch-Site (same-site is another port of this host: another local server's page), or
// the Origin or Referer it sends is not ours. Clients that send none (curl, scripts) are
// local programs of a user, trusted as the user is.
std::string foreign_page(const http::Request& req, int port) {
  const std::string site = req.header("sec-fetch-site");
  if (!site.empty() && site != "same-origin" && site != "none") return "Sec-Fetch-Site: " + site;
  const std::string origin = req.header("origin");
  if (!origin.empty() && !own_url(origin, port)) return "Origin: " + origin;
  const std::string referer = req.header("referer");
  if (!referer.empty() && !own_url(referer, port)) return "Referer: " + referer;
  return {};
}

}  // namespace

void add_edit_options(CLI::App& cmd, EditArgs& a) {
  cmd.add_option("scene", a.scene, "scene file (.scad .r3d); created when saved if missing")->required();
  cmd.add_option("--port", a.port, "port on 127.0.0.1 (default 8080; 0 = any free port)")->check(CLI::Range(0, 65535));
  cmd.add_option("--max-steps", a.max_steps,
                 "bound on each evaluation's work (default 50000000, about 3 s; 0 = none)");
  cmd.add_option("--max-time", a.max_time,
                 "seconds each request may compute, tessellation, CSG and rendering included (default 5; 0 = none)")
      ->check(CLI::Range(0.0, 1e6));
}

int run_edit(const EditArgs& args) {
  if (std::filesystem::is_directory(args.scene)) throw r3d::IoError("'" + args.scene + "' is a folder, not a scene file");
  // SIGINT/SIGTERM are taken by a watcher thread (sigwait), never by a handler in the middle
  // of the server's threads: the mask is set before any thread starts, so all inherit it.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  ScratchDir scratch;
  Limits limits;
  limits.max_steps = args.max_steps;
  limits.max_time = args.max_time;
  EditorSession session(args.scene, scratch.path, limits);
  const std::unique_ptr<http::Server> server_ptr = create_server();
  http::Server& server = *server_ptr;
  server.set_payload_max_length(16u << 20);
  server.set_connection_limits(http::ConnectionLimits{});
  int port = args.port;

  server.pre_routing([&](const http::Request& req, http::Response& res) {
    if (!host_allowed(req.header("host"), port)) {
      res.status = 403;
      res.set_content("render3d edit answers only to 127.0.0.1 and localhost\n", "text/plain");
      return true;
    }
    // Every API request reads or computes: none for another site's page (GETs such as
    // /api/pick and /api/ids.png too, which an <img> or a no-cors fetch can send).
    const bool api_request = req.path.rfind("/api/", 0) == 0;
    if (api_request || req.method == "POST") {
      if (const std::string why = foreign_page(req, port); !why.empty()) {
        res.status = 403;
        res.set_content("refused: a request from another site's page (" + why + ")\n", "text/plain");
        return true;
      }
    }
    // JSON posts need a CORS preflight from other origins (which is never answered); a plain
    // HTML form cannot send one.
    if (req.method == "POST" && req.header("content-type").rfind("application/json", 0) != 0) {
      res.status = 403;
      res.set_content("non-JSON post refused\n", "text/plain");
      return true;
    }
    return false;
  });

  server.get(R"(/([a-z_]+\.(html|js|css|svg))?)", [](const http::Request& req, http::Response& res) {
    const std::string name = req.matches.size() > 1 && !req.matches[1].empty() ? req.matches[1] : "index.html";
    const Asset* a = find_asset(name);
    if (!a) {
      res.status = 404;
      return;
    }
    res.headers.emplace_back("Cache-Control", "no-store");
    res.set_content(std::string(a->bytes), std::string(a->content_type));
  });
  server.get("/api/source", [&](const http::Request& req, http::Response& res) {
    api(req, res, [&](const json&) { return session.source(); });
  });
  server.get("/api/objects", [&](const http::Request& req, http::Response& res) {
    api(req, res, [&](const json&) { return session.objects(); });
  });
  server.post("/api/render", [&](const http::Request& req, http::Response& res) {
    api(req, res, [&](const json& body) { return session.render(body); });
  });
  server.post("/api/cancel", [&](const http::Request& req, http::Response& res) {
    api(req, res, [&](const json&) { return session.cancel(); });
  });
  server.post("/api/save", [&](const http::Request& req, http::Response& res) {
    api(req, res, [&](const json& body) { return session.save(body); });
  });
  server.get("/api/pick", [&](const http::Request& req, http::Response& res) {
    api(req, res, [&](const json&) {
      if (!req.has_param("x") || !req.has_param("y")) throw r3d::UsageError("pick needs x and y");
      return session.pick(std::atoi(req.param("x").c_str()), std::atoi(req.param("y").c_str()),
                          req.param("deep") == "1");
    });
  });
  auto png = [&](bool ids) {
    return [&, ids](const http::Request&, http::Response& res) {
      const std::string bytes = ids ? session.ids_png() : session.image_png();
      if (bytes.empty()) {
        res.status = 404;
        return;
      }
      res.headers.emplace_back("Cache-Control", "no-store");
      res.set_content(bytes, "image/png");
    };
  };
  server.get("/api/image.png", png(false));
  server.get("/api/ids.png", png(true));

  if (port == 0) {
    port = server.bind_to_any_port("127.0.0.1");
    if (port < 0) throw r3d::Error("cannot listen on 127.0.0.1");
  } else if (!server.bind_to_port("127.0.0.1", port)) {
    throw r3d::Error("cannot listen on 127.0.0.1:" + std::to_string(port) + " (in use? choose another with --port)");
  }
  // On SIGINT/SIGTERM: the render in progress is cancelled and every connection closed, so
  // the server ends at once. Should anything still run after 0.8 s (an exact boolean without
  // cancellation points), the process ends anyway, its scratch folder removed.
  std::atomic<bool> stopped{false};
  std::thread watcher([&] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    if (stopped) return;  // the server ended on its own
    session.shut_down();
    server.stop();
    std::thread([folder = scratch.path] {
      std::this_thread::sleep_for(std::chrono::milliseconds(800));
      r3d::abandon_output_files();  // a Save under way: its temporary removed, the file intact
      std::error_code ec;
      std::filesystem::remove_all(folder, ec);
      _exit(0);
    }).detach();
  });
  std::cout << "render3d edit: " << args.scene << " at http://127.0.0.1:" << port << "/ (Ctrl+C to stop)"
            << std::endl;
  const bool clean = server.listen_after_bind();
  if (!clean) {
    stopped = true;
    pthread_kill(watcher.native_handle(), SIGTERM);  // ended on its own: wake the watcher
  }
  watcher.join();
  return clean ? 0 : 1;
}

}  // namespace editor
