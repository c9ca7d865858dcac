#pragma once
/// A monitor / trainer connection to a SimSpark server (simspark-domain.md 6): the TCP socket
/// of its monitor port, the framing, and the state the stream describes (net::MonitorDecoder),
/// with the trainer's commands sent the other way. The network world (SimsparkWorld) reads
/// its ground truth through one; a game's referee and watcher on a league server
/// (ServerGame) is one.
///
/// Network outcomes are return values with a message, never exceptions (but a host that
/// does not resolve: InputError, from net::Connect).
///
///   MonitorLink m;
///   if (std::string e = m.Connect("127.0.0.1", 3200, 5000); !e.empty()) Fail(e);
///   bool got = false;
///   if (std::string e = m.Drain(MonitorLink::Wait::kNone, 0, &got); !e.empty()) Fail(e);
///   if (m.has_full_state()) use(m.state());

#include <string>
#include <string_view>

#include "ksobi/net/framing.h"
#include "ksobi/net/monitor.h"
#include "ksobi/net/socket.h"

namespace ksobi::sim {

class MonitorLink {
 public:
  /// "" or what failed ("monitor port 3200: connection refused").
  std::string Connect(const std::string& host, int port, int timeout_ms);
  void Close();
  bool valid() const { return socket_.valid(); }

  enum class Wait {
    kNone,   ///< read what has arrived, then return
    kQuiet,  ///< read until the stream has been quiet for `quiet_ms` (at most 100 ms)
    kFrame,  ///< wait up to `quiet_ms` for at least one frame, then read what has arrived
  };
  /// Reads the stream into state(); *got is set when a message parsed. A delta that does not
  /// fit the scene asks for a full state ((reqfullstate)). "" or what failed (closed, a bad
  /// frame, a send error).
  std::string Drain(Wait wait, int quiet_ms, bool* got, int send_timeout_ms = 1000);
  /// Sends trainer commands (net::AppendTrainerCommand's text) as one frame; "" or what
  /// failed.
  std::string Send(std::string_view commands, int timeout_ms);

  bool has_full_state() const { return state_.has_full_state(); }
  const net::MonitorState& state() const { return state_.state(); }
  /// monitor messages received since construction
  long long messages() const { return messages_; }

 private:
  net::Socket socket_;
  net::FrameDecoder decoder_;
  net::MonitorDecoder state_;
  std::string scratch_;
  long long messages_ = 0;
};

}  // namespace ksobi::sim
