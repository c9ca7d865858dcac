#include "ksobi/net/socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>
#include <string>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"

namespace ksobi::net {

int MsLeft(std::chrono::steady_clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now());
  return left.count() > 0 ? static_cast<int>(left.count()) : 0;
}

namespace {

using Clock = std::chrono::steady_clock;

IoResult Fail(const char* op, int err = errno) {
  IoResult r;
  r.status = IoStatus::kError;
  r.error = err;
  r.op = op;
  return r;
}

IoResult With(IoStatus status, const char* op, size_t bytes = 0, int err = 0) {
  IoResult r;
  r.status = status;
  r.op = op;
  r.bytes = bytes;
  r.error = err;
  return r;
}

bool SetNonBlocking(int fd) {
  const int flags = fcntl(fd, F_GETFL, 0);
  return flags >= 0 && fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

void SetCloseOnExec(int fd) { fcntl(fd, F_SETFD, FD_CLOEXEC); }

void CheckPort(int port, int lowest, std::string_view host) {
  if (port < lowest || port > 65535)
    throw InputError(
        std::string(host), 0,
        "port " + std::to_string(port) + " is outside [" + std::to_string(lowest) + ", 65535]");
}

// dotted IPv4, "localhost", the wildcard forms (when allowed), or a name through getaddrinfo
in_addr ResolveIpv4(std::string_view host, bool allow_any) {
  in_addr addr{};
  const std::string h(host);
  if (allow_any && (h.empty() || h == "*" || h == "0.0.0.0")) {
    addr.s_addr = htonl(INADDR_ANY);
    return addr;
  }
  if (h.empty()) throw InputError("address", 0, "empty host");
  if (h == "localhost") {
    addr.s_addr = htonl(INADDR_LOOPBACK);
    return addr;
  }
  if (inet_pton(AF_INET, h.c_str(), &addr) == 1) return addr;
  // only a well-formed host name goes to the resolver
  for (char ch : h)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_'))
      throw InputError("address", 0, "host '" + h + "' is not an IPv4 address or a host name");
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(h.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr)
    throw InputError(
        "address", 0,
        "host '" + h + "' is not an IPv4 address and does not resolve (" + gai_strerror(rc) + ")");
  addr = reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr;
  freeaddrinfo(found);
  return addr;
}

// milliseconds left until the deadline; -1 = no deadline
int Remaining(bool bounded, Clock::time_point deadline) { return bounded ? MsLeft(deadline) : -1; }

// poll one descriptor for `events`, resuming after EINTR; kOk, kTimeout or kError
IoResult PollOne(int fd, short events, int timeout_ms, const char* op) {
  const bool bounded = timeout_ms >= 0;
  const auto deadline = Clock::now() + std::chrono::milliseconds(bounded ? timeout_ms : 0);
  for (;;) {
    pollfd p{fd, events, 0};
    const int rc = poll(&p, 1, Remaining(bounded, deadline));
    if (rc > 0) return With(IoStatus::kOk, op, 1);
    if (rc == 0) return With(IoStatus::kTimeout, op);
    if (errno != EINTR) return Fail(op);
  }
}

}  // namespace

// ---- Socket ----

Socket& Socket::operator=(Socket&& o) noexcept {
  if (this != &o) {
    Close();
    fd_ = o.Release();
  }
  return *this;
}

void Socket::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::string IoResult::Message() const {
  std::string s = op && *op ? std::string(op) + ": " : std::string();
  switch (status) {
    case IoStatus::kOk:
      return s + "ok";
    case IoStatus::kWouldBlock:
      return s + "would block";
    case IoStatus::kTimeout:
      return s + "timed out";
    case IoStatus::kClosed:
      return s + (error ? std::string("connection closed (") + std::strerror(error) + ")"
                        : std::string("connection closed by the peer"));
    case IoStatus::kBadFrame:
      return s + "frame longer than the limit";
    case IoStatus::kError:
      return s + std::strerror(error);
  }
  return s + "unknown";
}

Endpoint ParseEndpoint(std::string_view text, std::string_view source) {
  Endpoint e;
  std::string_view port_text = text;
  if (const size_t colon = text.rfind(':'); colon != std::string_view::npos) {
    e.host = std::string(text.substr(0, colon));
    port_text = text.substr(colon + 1);
    if (e.host.empty())
      throw InputError(std::string(source), 0, "'" + std::string(text) + "': empty host");
  }
  int port = -1;
  const auto r = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (port_text.empty() || r.ec != std::errc() || r.ptr != port_text.data() + port_text.size())
    throw InputError(std::string(source), 0,
                     "'" + std::string(text) + "' is not HOST:PORT or PORT");
  CheckPort(port, 0, source);
  e.port = port;
  return e;
}

// ---- listener ----

IoResult TcpListener::Listen(std::string_view host, int port, int backlog) {
  CheckPort(port, 0, host.empty() ? "address" : host);
  const in_addr addr = ResolveIpv4(host, /*allow_any=*/true);
  Close();
  Socket s(::socket(AF_INET, SOCK_STREAM, 0));
  if (!s.valid()) return Fail("socket");
  SetCloseOnExec(s.fd());
  const int one = 1;
  setsockopt(s.fd(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(static_cast<uint16_t>(port));
  sa.sin_addr = addr;
  if (bind(s.fd(), reinterpret_cast<const sockaddr*>(&sa), sizeof sa) != 0) return Fail("bind");
  if (listen(s.fd(), backlog) != 0) return Fail("listen");
  if (!SetNonBlocking(s.fd())) return Fail("fcntl");
  socklen_t len = sizeof sa;
  if (getsockname(s.fd(), reinterpret_cast<sockaddr*>(&sa), &len) != 0) return Fail("getsockname");
  port_ = ntohs(sa.sin_port);
  socket_ = std::move(s);
  return With(IoStatus::kOk, "listen");
}

IoResult TcpListener::Accept(Socket* client) {
  if (!socket_.valid()) return Fail("accept", EBADF);
  for (;;) {
    const int fd = ::accept(socket_.fd(), nullptr, nullptr);
    if (fd >= 0) {
      Socket s(fd);
      SetCloseOnExec(fd);
      if (!SetNonBlocking(fd)) return Fail("fcntl");
      SetNoDelay(s, true);
      *client = std::move(s);
      return With(IoStatus::kOk, "accept");
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return With(IoStatus::kWouldBlock, "accept");
    // the client gave up before we took it: nothing pending from our side
    if (errno == ECONNABORTED) continue;
    return Fail("accept");
  }
}

void TcpListener::Close() {
  socket_.Close();
  port_ = 0;
}

// ---- client ----

IoResult Connect(std::string_view host, int port, int timeout_ms, Socket* out) {
  CheckPort(port, 1, host);
  const in_addr addr = ResolveIpv4(host, /*allow_any=*/false);
  Socket s(::socket(AF_INET, SOCK_STREAM, 0));
  if (!s.valid()) return Fail("socket");
  SetCloseOnExec(s.fd());
  if (!SetNonBlocking(s.fd())) return Fail("fcntl");
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(static_cast<uint16_t>(port));
  sa.sin_addr = addr;
  if (::connect(s.fd(), reinterpret_cast<const sockaddr*>(&sa), sizeof sa) != 0) {
    if (errno != EINPROGRESS && errno != EINTR) return Fail("connect");
    const IoResult w = PollOne(s.fd(), POLLOUT, timeout_ms, "connect");
    if (!w.ok()) return w;
    int err = 0;
    socklen_t len = sizeof err;
    if (getsockopt(s.fd(), SOL_SOCKET, SO_ERROR, &err, &len) != 0) return Fail("getsockopt");
    if (err != 0) return Fail("connect", err);
  }
  SetNoDelay(s, true);
  *out = std::move(s);
  return With(IoStatus::kOk, "connect");
}

IoResult SendAll(const Socket& socket, std::string_view data, int timeout_ms) {
  const bool bounded = timeout_ms >= 0;
  const auto deadline = Clock::now() + std::chrono::milliseconds(bounded ? timeout_ms : 0);
  size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(socket.fd(), data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      const IoResult w = PollOne(socket.fd(), POLLOUT, Remaining(bounded, deadline), "send");
      if (!w.ok()) return With(w.status, "send", sent, w.error);
      continue;
    }
    if (n < 0 && (errno == EPIPE || errno == ECONNRESET))
      return With(IoStatus::kClosed, "send", sent, errno);
    IoResult r = Fail("send");
    r.bytes = sent;
    return r;
  }
  return With(IoStatus::kOk, "send", sent);
}

namespace {

// recv into [dst, dst + cap) until EAGAIN, the end of the stream or a full buffer
IoResult ReceiveSome(int fd, char* dst, size_t cap) {
  size_t got = 0;
  while (got < cap) {
    const ssize_t n = ::recv(fd, dst + got, cap - got, 0);
    if (n > 0) {
      got += static_cast<size_t>(n);
      continue;
    }
    if (n == 0) return With(IoStatus::kClosed, "recv", got);
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) break;
    if (errno == ECONNRESET) return With(IoStatus::kClosed, "recv", got, errno);
    IoResult r = Fail("recv");
    r.bytes = got;
    return r;
  }
  return With(got > 0 ? IoStatus::kOk : IoStatus::kWouldBlock, "recv", got);
}

}  // namespace

IoResult Receive(const Socket& socket, std::string* out, size_t max_bytes) {
  const size_t old = out->size();
  out->resize(old + max_bytes);
  const IoResult r = ReceiveSome(socket.fd(), out->data() + old, max_bytes);
  out->resize(old + r.bytes);
  return r;
}

IoResult Receive(const Socket& socket, FrameDecoder* decoder, size_t max_bytes) {
  const std::span<char> dst = decoder->PrepareWrite(max_bytes);
  const IoResult r = ReceiveSome(socket.fd(), dst.data(), max_bytes);
  decoder->Commit(r.bytes);
  return r;
}

IoResult WaitReadable(const Socket& socket, int timeout_ms) {
  return PollOne(socket.fd(), POLLIN, timeout_ms, "poll");
}

IoResult SendFrame(const Socket& socket, std::string_view payload, int timeout_ms,
                   std::string* scratch) {
  scratch->clear();
  AppendFrame(scratch, payload);
  return SendAll(socket, *scratch, timeout_ms);
}

IoResult ReceiveFrame(const Socket& socket, FrameDecoder* decoder, int timeout_ms,
                      std::string_view* payload) {
  const bool bounded = timeout_ms >= 0;
  const auto deadline = Clock::now() + std::chrono::milliseconds(bounded ? timeout_ms : 0);
  for (;;) {
    switch (decoder->Next(payload)) {
      case FrameDecoder::Status::kFrame:
        return With(IoStatus::kOk, "recv", payload->size());
      case FrameDecoder::Status::kError:
        return With(IoStatus::kBadFrame, "recv");
      case FrameDecoder::Status::kNeedMore:
        break;
    }
    const IoResult r = Receive(socket, decoder);
    if (r.status == IoStatus::kOk) continue;
    if (r.status == IoStatus::kClosed) {
      // a frame may have completed just before the end
      if (decoder->Next(payload) == FrameDecoder::Status::kFrame)
        return With(IoStatus::kOk, "recv", payload->size());
      return r;
    }
    if (r.status != IoStatus::kWouldBlock) return r;
    const IoResult w = WaitReadable(socket, Remaining(bounded, deadline));
    if (!w.ok()) return With(w.status, "recv", 0, w.error);
  }
}

bool SetNoDelay(const Socket& socket, bool on) {
  const int v = on ? 1 : 0;
  return setsockopt(socket.fd(), IPPROTO_TCP, TCP_NODELAY, &v, sizeof v) == 0;
}

bool SetQuickAck(const Socket& socket, bool on) {
#ifdef TCP_QUICKACK
  const int v = on ? 1 : 0;
  return setsockopt(socket.fd(), IPPROTO_TCP, TCP_QUICKACK, &v, sizeof v) == 0;
#else
  return false;
#endif
}

// ---- poller ----

int Poller::Add(int fd, bool want_read, bool want_write) {
  pollfd p{};
  p.fd = fd;
  p.events = static_cast<short>((want_read ? POLLIN : 0) | (want_write ? POLLOUT : 0));
  fds_.push_back(p);
  return static_cast<int>(fds_.size() - 1);
}

IoResult Poller::Wait(int timeout_ms) {
  const bool bounded = timeout_ms >= 0;
  const auto deadline = Clock::now() + std::chrono::milliseconds(bounded ? timeout_ms : 0);
  for (auto& p : fds_) p.revents = 0;
  for (;;) {
    const int rc = poll(fds_.data(), fds_.size(), Remaining(bounded, deadline));
    if (rc > 0) return With(IoStatus::kOk, "poll", static_cast<size_t>(rc));
    if (rc == 0) return With(IoStatus::kTimeout, "poll");
    if (errno != EINTR) return Fail("poll");
  }
}

}  // namespace ksobi::net
