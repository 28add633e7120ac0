// cpp-httplib (Debian) behind a fixed routing table; every request is vetted before routing.
#include "manava/viewer/server.h"

#include <httplib.h>
#include <pthread.h>

#include <atomic>
#include <csignal>
#include <stdexcept>
#include <thread>

namespace manava::viewer {
namespace {

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// Percent-decodes a path; false on a malformed escape.
bool decodePath(std::string_view in, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out.push_back(in[i]);
      continue;
    }
    const int hi = i + 1 < in.size() ? hexValue(in[i + 1]) : -1;
    const int lo = i + 2 < in.size() ? hexValue(in[i + 2]) : -1;
    if (hi < 0 || lo < 0) return false;
    out.push_back(static_cast<char>(hi * 16 + lo));
    i += 2;
  }
  return true;
}

}  // namespace

int checkTarget(std::string_view target, const ServerLimits& limits) {
  if (target.size() > limits.max_target_bytes) return 414;
  // Origin-form only (RFC 9112 §3.2.1): absolute URLs, authority and asterisk forms are refused.
  if (target.empty() || target.front() != '/') return 400;
  const std::string_view path = target.substr(0, target.find('?'));
  std::string decoded;
  if (!decodePath(path, decoded)) return 400;
  if (decoded.find('\0') != std::string::npos || decoded.find('\\') != std::string::npos) return 400;
  if (decoded.find("//") != std::string::npos) return 400;
  // Any `.` or `..` segment, encoded or not (a fixed table has no use for them).
  std::size_t start = 1;
  while (start <= decoded.size()) {
    const std::size_t end = std::min(decoded.find('/', start), decoded.size());
    const std::string_view seg(decoded.data() + start, end - start);
    if (seg == "." || seg == "..") return 400;
    start = end + 1;
  }
  return 0;
}

struct ViewServer::Impl {
  httplib::Server http;
  std::map<std::string, Asset> assets;
  ServerLimits limits;
  std::atomic<bool> bound{false};
};

ViewServer::ViewServer(std::map<std::string, Asset> assets, ServerLimits limits) : impl_(std::make_unique<Impl>()) {
  impl_->assets = std::move(assets);
  impl_->limits = limits;
  auto& http = impl_->http;
  http.set_payload_max_length(limits.max_body_bytes);
  http.set_read_timeout(limits.read_timeout_s, 0);
  http.set_write_timeout(limits.read_timeout_s, 0);
  // One request per connection, and a short wait for it: browsers open speculative connections
  // that may never carry a request, and each holds a worker while it waits.
  http.set_keep_alive_max_count(1);
  http.set_keep_alive_timeout(1);
  http.new_task_queue = [] { return new httplib::ThreadPool(16); };
  Impl* impl = impl_.get();
  http.set_pre_routing_handler([impl](const httplib::Request& req, httplib::Response& res) {
    const int status = checkTarget(req.target, impl->limits);
    const bool has_body = req.has_header("Content-Length") && req.get_header_value("Content-Length") != "0";
    if (status != 0) {
      res.status = status;
    } else if (req.method != "GET" && req.method != "HEAD") {
      res.status = 405;
      res.set_header("Allow", "GET, HEAD");
    } else if (has_body || req.has_header("Transfer-Encoding")) {
      res.status = 413;  // read-only: a GET carries no body
    } else {
      return httplib::Server::HandlerResponse::Unhandled;
    }
    res.set_content(std::to_string(res.status) + "\n", "text/plain");
    res.set_header("Connection", "close");
    return httplib::Server::HandlerResponse::Handled;
  });
  auto serve = [impl](const httplib::Request& req, httplib::Response& res) {
    const auto it = impl->assets.find(req.path);
    if (it == impl->assets.end()) {
      res.status = 404;
      res.set_content("404\n", "text/plain");
      return;
    }
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_header("Content-Security-Policy",
                   "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; "
                   "connect-src 'self'; frame-ancestors 'none'");
    // A sized content provider: Debian's httplib would otherwise Brotli-compress text bodies at
    // its highest quality on every request (seconds for a few MB), and the body is ours to share.
    const std::string& body = it->second.body;
    res.set_content_provider(body.size(), it->second.content_type.c_str(),
                             [&body](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                               return sink.write(body.data() + offset, std::min(length, body.size() - offset));
                             });
  };
  http.Get(R"(.*)", serve);
}

ViewServer::~ViewServer() = default;

int ViewServer::bind(int port) {
  const int got = port == 0 ? impl_->http.bind_to_any_port(kLoopbackHost)
                            : (impl_->http.bind_to_port(kLoopbackHost, port) ? port : -1);
  if (got <= 0) throw std::runtime_error("cannot listen on " + std::string(kLoopbackHost) + ":" + std::to_string(port));
  impl_->bound = true;
  return got;
}

void ViewServer::run() {
  if (!impl_->bound) throw std::logic_error("ViewServer::run before bind");
  impl_->http.listen_after_bind();
}

void ViewServer::stop() { impl_->http.stop(); }

void blockStopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

int ViewServer::runUntilSignal() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigset_t old;
  pthread_sigmask(SIG_BLOCK, &set, &old);
  std::atomic<bool> finished{false};
  std::atomic<int> received{0};
  std::thread waiter([&] {
    int sig = 0;
    sigwait(&set, &sig);
    if (!finished) received = sig;
    stop();
  });
  run();
  finished = true;
  if (received == 0) pthread_kill(waiter.native_handle(), SIGTERM);  // wake the waiter
  waiter.join();
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return received;
}

}  // namespace manava::viewer
