// The viewer's HTTP server: read-only, on 127.0.0.1 only, serving a fixed table of in-memory
// documents (the page's own assets and the run's data) and nothing else — no file system access,
// so a request cannot name a file. Rejects malformed and oversized requests (docs/viewer.md).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>

namespace manava::viewer {

/// One document the server answers with.
struct Asset {
  std::string content_type;
  std::string body;
};

struct ServerLimits {
  std::size_t max_target_bytes = 1024;  ///< longer request targets: 414
  std::size_t max_body_bytes = 0;       ///< GET/HEAD only; any body longer than this: 413
  int read_timeout_s = 5;               ///< a client that stops sending is dropped
};

/// The address the server binds; nothing else is ever bound.
inline constexpr const char* kLoopbackHost = "127.0.0.1";

/// Status for a raw request target before routing: 0 when acceptable, else 400 (not an
/// origin-form path: absolute URL, `..` segment after percent-decoding, backslash, NUL, `//`,
/// bad escape) or 414 (too long).
int checkTarget(std::string_view target, const ServerLimits& limits = {});

/// Blocks SIGINT and SIGTERM in the calling thread and every thread it starts afterwards (worker
/// pools of the libraries included), so that runUntilSignal() receives them. Call first thing.
void blockStopSignals();

class ViewServer {
 public:
  /// `assets`: URL path ("/", "/viewer.js", "/data/view.json") -> document.
  explicit ViewServer(std::map<std::string, Asset> assets, ServerLimits limits = {});
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  /// Binds 127.0.0.1:`port` (0: any free port). @returns the port. @throws std::runtime_error.
  int bind(int port);
  /// Serves until stop(). Call after bind().
  void run();
  /// Thread-safe; run() returns soon after.
  void stop();
  /// Serves until SIGINT or SIGTERM arrives (or stop()), then returns. Blocks both signals in the
  /// calling thread (every other thread must have them blocked too: blockStopSignals() before any
  /// thread starts) and waits for them on a helper thread, so no work happens inside a signal
  /// handler. @returns the signal number, or 0 when stopped otherwise.
  int runUntilSignal();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace manava::viewer
