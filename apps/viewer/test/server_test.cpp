// The viewer server: target vetting, refusals over a raw socket (no client-side normalisation),
// the loopback-only bind read back from the kernel, and clean exits of `manava view` on signals.
#include "manava/viewer/server.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "manava_build_paths.h"

namespace manava::viewer {
namespace {

/// Sends raw bytes to 127.0.0.1:port, returns everything the server answered until it closed.
std::string rawRequest(int port, const std::string& bytes, const char* host = "127.0.0.1") {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  inet_pton(AF_INET, host, &addr.sin_addr);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    return "<connect failed>";
  }
  timeval tv{5, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may close early on an oversized request
    sent += static_cast<std::size_t>(n);
  }
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = recv(fd, buf, sizeof buf, 0)) > 0;) out.append(buf, static_cast<std::size_t>(n));
  close(fd);
  return out;
}

int statusOf(const std::string& response) {
  if (response.rfind("HTTP/1.", 0) != 0 || response.size() < 12) return -1;
  return std::stoi(response.substr(9, 3));
}

std::string get(const std::string& target, const std::string& extra = "") {
  return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n" + extra + "\r\n";
}

class ServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<ViewServer>(std::map<std::string, Asset>{
        {"/", {"text/html", "<p>page</p>"}}, {"/data/view.json", {"application/json", "{\"ok\":1}"}}});
    port_ = server_->bind(0);
    thread_ = std::thread([this] { server_->run(); });
    // run() starts accepting asynchronously; wait until it answers.
    for (int i = 0; i < 100 && statusOf(rawRequest(port_, get("/"))) != 200; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  void TearDown() override {
    server_->stop();
    thread_.join();
  }
  std::unique_ptr<ViewServer> server_;
  int port_ = 0;
  std::thread thread_;
};

TEST(CheckTarget, AcceptsPlainPathsAndRefusesTraversalAbsoluteAndLong) {
  EXPECT_EQ(checkTarget("/"), 0);
  EXPECT_EQ(checkTarget("/viewer.js"), 0);
  EXPECT_EQ(checkTarget("/data/view.json?x=1"), 0);
  EXPECT_EQ(checkTarget("/etc/passwd"), 0);  // well formed: routed, and not in the table (404)
  EXPECT_EQ(checkTarget("/../etc/passwd"), 400);
  EXPECT_EQ(checkTarget("/data/../../etc/passwd"), 400);
  EXPECT_EQ(checkTarget("/%2e%2e/etc/passwd"), 400);
  EXPECT_EQ(checkTarget("/%2E%2E%2fetc%2fpasswd"), 400);
  EXPECT_EQ(checkTarget("/./viewer.js"), 400);
  EXPECT_EQ(checkTarget("/a\\..\\b"), 400);
  EXPECT_EQ(checkTarget("/a%5c..%5cb"), 400);
  EXPECT_EQ(checkTarget("/%00"), 400);
  EXPECT_EQ(checkTarget("/%zz"), 400);
  EXPECT_EQ(checkTarget("/%2"), 400);
  EXPECT_EQ(checkTarget("//etc/passwd"), 400);
  EXPECT_EQ(checkTarget("http://127.0.0.1/etc/passwd"), 400);
  EXPECT_EQ(checkTarget("*"), 400);
  EXPECT_EQ(checkTarget(""), 400);
  EXPECT_EQ(checkTarget("/" + std::string(1023, 'a')), 0);
  EXPECT_EQ(checkTarget("/" + std::string(1024, 'a')), 414);
}

TEST_F(ServerTest, ServesItsTableAndNothingElse) {
  const std::string page = rawRequest(port_, get("/"));
  EXPECT_EQ(statusOf(page), 200);
  EXPECT_NE(page.find("<p>page</p>"), std::string::npos);
  EXPECT_NE(page.find("Cache-Control: no-store"), std::string::npos);
  // Served as is (no Brotli at quality 11 for a browser's Accept-Encoding), byte for byte.
  const std::string data = rawRequest(port_, get("/data/view.json", "Accept-Encoding: gzip, deflate, br\r\n"));
  EXPECT_EQ(statusOf(data), 200);
  EXPECT_EQ(data.find("Content-Encoding"), std::string::npos);
  EXPECT_EQ(data.substr(data.size() - 8), "{\"ok\":1}");
  const std::string missing = rawRequest(port_, get("/etc/passwd"));
  EXPECT_EQ(statusOf(missing), 404);
  EXPECT_EQ(missing.find("root:"), std::string::npos);
}

TEST_F(ServerTest, RefusesTraversalAndAbsolutePaths) {
  for (const std::string target :
       {"/../../../../etc/passwd", "/data/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/..%2f..%2fetc%2fpasswd",
        "//etc/passwd", "http://127.0.0.1/etc/passwd", "/a%5c..%5c..%5cetc%5cpasswd"}) {
    const std::string r = rawRequest(port_, get(target));
    EXPECT_EQ(statusOf(r), 400) << target << "\n" << r;
    EXPECT_EQ(r.find("root:"), std::string::npos) << target;
  }
}

TEST_F(ServerTest, RefusesOversizedRequestsAndWrites) {
  EXPECT_EQ(statusOf(rawRequest(port_, get("/" + std::string(5000, 'a')))), 414);
  // Beyond httplib's own 8 KiB line limit the request is refused before routing.
  const std::string huge = rawRequest(port_, get("/" + std::string(100000, 'a')));
  EXPECT_NE(statusOf(huge), 200);
  EXPECT_EQ(huge.find("<p>page</p>"), std::string::npos);
  const std::string header = rawRequest(port_, get("/", "X-Big: " + std::string(100000, 'b') + "\r\n"));
  EXPECT_NE(statusOf(header), 200);
  EXPECT_EQ(header.find("<p>page</p>"), std::string::npos);
  const std::string body(2000, 'x');
  EXPECT_EQ(statusOf(rawRequest(port_, "GET / HTTP/1.1\r\nHost: a\r\nContent-Length: 2000\r\n\r\n" + body)), 413);
  EXPECT_EQ(statusOf(rawRequest(port_, "POST /data/view.json HTTP/1.1\r\nHost: a\r\nContent-Length: 4\r\n\r\nabcd")),
            405);
  EXPECT_EQ(statusOf(rawRequest(port_, "DELETE / HTTP/1.1\r\nHost: a\r\n\r\n")), 405);
  // Still serving after all that.
  EXPECT_EQ(statusOf(rawRequest(port_, get("/"))), 200);
}

/// Local addresses of listening TCP sockets on `port`, read from the kernel (hex, as in /proc/net/tcp).
std::vector<std::string> listeningAddresses(int port) {
  std::vector<std::string> out;
  for (const char* file : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state;
      fields >> slot >> local >> remote >> state;
      const auto colon = local.rfind(':');
      if (state == "0A" && std::stoi(local.substr(colon + 1), nullptr, 16) == port)
        out.push_back(local.substr(0, colon));
    }
  }
  return out;
}

TEST_F(ServerTest, ListensOnLoopbackOnly) {
  const auto addrs = listeningAddresses(port_);
  ASSERT_EQ(addrs.size(), 1u);
  EXPECT_EQ(addrs[0], "0100007F");  // 127.0.0.1, little-endian hex
  // Every other IPv4 address of this machine is refused.
  ifaddrs* list = nullptr;
  ASSERT_EQ(getifaddrs(&list), 0);
  for (ifaddrs* a = list; a; a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
    char host[INET_ADDRSTRLEN];
    inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(a->ifa_addr)->sin_addr, host, sizeof host);
    if (std::string(host).rfind("127.", 0) == 0) continue;
    EXPECT_EQ(rawRequest(port_, get("/"), host), "<connect failed>") << host;
  }
  freeifaddrs(list);
}

/// Starts `manava view --port 0` and returns its pid and port (read from its first line).
std::pair<pid_t, int> startView() {
  int out[2];
  EXPECT_EQ(pipe(out), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    execl(MANAVA_EXE, MANAVA_EXE, "view", "--port", "0", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  FILE* f = fdopen(out[0], "r");
  char line[512] = {0};
  int port = 0;
  if (std::fgets(line, sizeof line, f)) std::sscanf(line, "manava view: serving http://127.0.0.1:%d/", &port);
  std::thread([f] {  // keep draining so the child never blocks on a full pipe
    char sink[512];
    while (std::fgets(sink, sizeof sink, f)) {
    }
    std::fclose(f);
  })
      .detach();
  return {pid, port};
}

int waitExit(pid_t pid, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

TEST(ViewProcess, ServesThePageAndExitsCleanlyOnSigtermAndSigint) {
  for (const int sig : {SIGTERM, SIGINT}) {
    const auto [pid, port] = startView();
    ASSERT_GT(port, 0) << "manava view printed no URL";
    const std::string page = rawRequest(port, get("/"));
    EXPECT_EQ(statusOf(page), 200);
    EXPECT_NE(page.find("<html"), std::string::npos);
    const std::string data = rawRequest(port, get("/data/view.json"));
    EXPECT_EQ(statusOf(data), 200);
    EXPECT_NE(data.find("\"bodies\""), std::string::npos);
    EXPECT_EQ(listeningAddresses(port), std::vector<std::string>{"0100007F"});
    kill(pid, sig);
    EXPECT_EQ(waitExit(pid, 10.0), 0) << "signal " << sig;
    EXPECT_EQ(rawRequest(port, get("/")), "<connect failed>");
  }
}

/// Runs `manava <args>` and returns its exit code and stderr.
std::pair<int, std::string> runManava(const std::string& args) {
  const std::string cmd = std::string(MANAVA_EXE) + " " + args + " 2>&1 >/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string err;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) err += buf;
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err};
}

TEST(ViewProcess, BadInputIsExitCodeTwoNamingTheFileAndServesNothing) {
  const auto dir = std::filesystem::temp_directory_path() / "manava_view_bad";
  std::filesystem::create_directories(dir);
  const auto bad = (dir / "facts.json").string();
  std::ofstream(bad) << "{\"facts\": [";
  const auto other = (dir / "other.json").string();
  std::ofstream(other) << "{\"facts\": []}";
  const auto html = (dir / "out.html").string();
  for (const auto& [args, file] :
       std::vector<std::pair<std::string, std::string>>{{"--facts " + bad, bad},
                                                        {"--run " + other + " --map x.yaml", other},
                                                        {"--run " + dir.string() + "/none.json", "none.json"}}) {
    const auto [code, err] = runManava("view --port 0 --html " + html + " " + args);
    EXPECT_EQ(code, 2) << args << "\n" << err;
    EXPECT_NE(err.find(file), std::string::npos) << err;
    EXPECT_FALSE(std::filesystem::exists(html));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace manava::viewer
