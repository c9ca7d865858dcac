#pragma once
/// Small RAII helpers over POSIX TCP sockets (IPv4, as SimSpark), for the server and the
/// network client.
///
/// Every socket made here is non-blocking; the blocking-with-timeout helpers (Connect,
/// SendAll, ReceiveFrame) wait with poll(). Outcomes of the network (refused, closed by the
/// peer, timed out, would block) are IoResult values, never exceptions; only bad
/// configuration throws InputError (common/error.h): an address that does not parse or
/// resolve, a port outside [0, 65535]. SIGPIPE is never raised (MSG_NOSIGNAL).
///
/// Server:
///   TcpListener listener;
///   if (IoResult r = listener.Listen("127.0.0.1", 3100); !r.ok()) Fail(r.Message());
///   Poller poller;  // each cycle: listener + clients
///   poller.Clear(); poller.Add(listener.fd()); for (c : clients) poller.Add(c.socket.fd());
///   poller.Wait(timeout_ms);
///   Socket s; while (listener.Accept(&s).ok()) clients.push_back(std::move(s));
///   Receive(client.socket, &client.decoder) then client.decoder.Next(&msg) ...
/// Client:
///   Socket s;
///   if (IoResult r = Connect("127.0.0.1", 3100, 2000, &s); !r.ok()) Fail(r.Message());
///   SendFrame(s, "(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)", 1000, &scratch);
///   ReceiveFrame(s, &decoder, 1000, &msg);

#include <poll.h>

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "ksobi/net/framing.h"

namespace ksobi::net {

/// An owned file descriptor, closed on destruction. Move-only.
class Socket {
 public:
  Socket() = default;
  explicit Socket(int fd) : fd_(fd) {}
  ~Socket() { Close(); }
  Socket(Socket&& o) noexcept : fd_(o.Release()) {}
  Socket& operator=(Socket&& o) noexcept;
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;

  int fd() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  /// Closes the descriptor (no-op when not valid).
  void Close();
  /// Gives up ownership and returns the descriptor.
  int Release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_ = -1;
};

/// How an operation ended.
enum class IoStatus {
  kOk,          ///< done (for Receive: at least one byte arrived)
  kWouldBlock,  ///< nothing to do now (no pending connection, no bytes available)
  kTimeout,     ///< the timeout passed first
  kClosed,      ///< the peer closed or reset the connection
  kBadFrame,    ///< the peer sent a frame longer than the decoder's limit: drop it
  kError,       ///< a system call failed (see error)
};

/// Result of a socket operation.
struct IoResult {
  IoStatus status = IoStatus::kOk;
  size_t bytes = 0;     ///< bytes moved (also when ending in kTimeout / kClosed); for Poller::
                        ///< Wait the number of ready descriptors
  int error = 0;        ///< errno for kError (and for kClosed by a reset)
  const char* op = "";  ///< the failing operation ("connect", "bind", ...), static text

  bool ok() const { return status == IoStatus::kOk; }
  /// "connect: Connection refused", "connect: timed out", "recv: connection closed", ...
  std::string Message() const;
};

/// An IPv4 host and a port.
struct Endpoint {
  std::string host = "127.0.0.1";  ///< dotted IPv4, "localhost", or a resolvable name
  int port = 0;                    ///< 0 = any free port (listening only)
};

/// Parses "HOST:PORT" or "PORT" (host 127.0.0.1). Throws InputError naming `source` when the
/// text is not of that form or the port is outside [0, 65535].
Endpoint ParseEndpoint(std::string_view text, std::string_view source = "address");

/// A listening TCP socket.
class TcpListener {
 public:
  /// Binds host:port (SO_REUSEADDR) and listens. host: a dotted IPv4 address, "localhost",
  /// or "0.0.0.0" / "*" / "" for every interface; port 0 picks a free port (see port()).
  /// Throws InputError for a bad host or port; returns an error result when the system
  /// refuses (address in use, no permission).
  IoResult Listen(std::string_view host, int port, int backlog = 16);
  /// The same for an Endpoint (default: 127.0.0.1, a free port).
  IoResult Listen(const Endpoint& endpoint = {}, int backlog = 16) {
    return Listen(endpoint.host, endpoint.port, backlog);
  }
  /// Takes one pending connection without waiting: kOk with *client set (non-blocking,
  /// TCP_NODELAY on), kWouldBlock when none is pending, or an error.
  IoResult Accept(Socket* client);
  void Close();

  bool listening() const { return socket_.valid(); }
  int fd() const { return socket_.fd(); }
  /// The bound port (the chosen one after Listen(..., 0)); 0 when not listening.
  int port() const { return port_; }

 private:
  Socket socket_;
  int port_ = 0;
};

/// Connects to host:port within timeout_ms (< 0 = the system's own timeout). On kOk *out
/// is connected, non-blocking, TCP_NODELAY on. Throws InputError when host does not resolve
/// to an IPv4 address or the port is outside [1, 65535].
IoResult Connect(std::string_view host, int port, int timeout_ms, Socket* out);
inline IoResult Connect(const Endpoint& endpoint, int timeout_ms, Socket* out) {
  return Connect(endpoint.host, endpoint.port, timeout_ms, out);
}

/// Sends all of `data`, waiting for the socket to drain when its buffer is full, for at most
/// timeout_ms in total (< 0 = no limit). kTimeout / kClosed report the bytes sent before;
/// after a partial send the stream's framing is broken, so drop the connection.
IoResult SendAll(const Socket& socket, std::string_view data, int timeout_ms);

/// Appends the bytes available now (up to max_bytes) to *out, without waiting. kOk when at
/// least one byte arrived, kWouldBlock when none, kClosed when the peer closed (bytes = what
/// came before the end: process it, then drop the connection).
IoResult Receive(const Socket& socket, std::string* out, size_t max_bytes = 65536);
/// The same, straight into a frame decoder's buffer (no copy); follow with decoder->Next.
IoResult Receive(const Socket& socket, FrameDecoder* decoder, size_t max_bytes = 65536);

/// Waits until the socket is readable (data, end of stream or error) for at most timeout_ms
/// (< 0 = no limit): kOk or kTimeout.
IoResult WaitReadable(const Socket& socket, int timeout_ms);

/// Milliseconds from now until `deadline`, 0 once it has passed (a budget for the calls above).
int MsLeft(std::chrono::steady_clock::time_point deadline);

/// Frames `payload` (in *scratch, reused) and sends it with SendAll.
IoResult SendFrame(const Socket& socket, std::string_view payload, int timeout_ms,
                   std::string* scratch);
/// Returns the next complete frame of the stream, receiving as needed for at most
/// timeout_ms (< 0 = no limit): kOk with *payload (valid until the decoder is fed again),
/// kTimeout, kClosed (no complete frame before the end), kBadFrame, or kError.
IoResult ReceiveFrame(const Socket& socket, FrameDecoder* decoder, int timeout_ms,
                      std::string_view* payload);

/// TCP_NODELAY (Nagle off). False when setsockopt fails.
bool SetNoDelay(const Socket& socket, bool on);
/// TCP_QUICKACK (Linux; the kernel clears it again, so re-arm after every receive on a
/// read-only monitor connection, simspark-domain.md 6). False when not supported.
bool SetQuickAck(const Socket& socket, bool on);

/// poll() over many descriptors; the vector keeps its capacity between cycles.
class Poller {
 public:
  /// Removes every descriptor.
  void Clear() { fds_.clear(); }
  /// Adds a descriptor; returns its index for readable()/writable()/failed().
  int Add(int fd, bool want_read = true, bool want_write = false);
  /// Waits until a descriptor is ready or timeout_ms passed (< 0 = no limit; 0 = just
  /// look). kOk with bytes = the number of ready descriptors, kTimeout, or kError. An
  /// interrupted wait (EINTR) resumes with the remaining time.
  IoResult Wait(int timeout_ms);

  size_t size() const { return fds_.size(); }
  bool readable(int i) const { return (fds_[i].revents & POLLIN) != 0; }
  bool writable(int i) const { return (fds_[i].revents & POLLOUT) != 0; }
  /// Hang-up, error or invalid descriptor (a readable hang-up still delivers its bytes).
  bool failed(int i) const { return (fds_[i].revents & (POLLERR | POLLHUP | POLLNVAL)) != 0; }

 private:
  std::vector<pollfd> fds_;
};

}  // namespace ksobi::net
