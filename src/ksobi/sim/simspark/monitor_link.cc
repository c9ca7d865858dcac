#include "ksobi/sim/simspark/monitor_link.h"

#include <algorithm>
#include <chrono>

namespace ksobi::sim {

namespace {
using Clock = std::chrono::steady_clock;
using net::MsLeft;
}  // namespace

std::string MonitorLink::Connect(const std::string& host, int port, int timeout_ms) {
  Close();
  if (net::IoResult r = net::Connect(host, port, timeout_ms, &socket_); !r.ok())
    return "monitor port " + std::to_string(port) + ": " + r.Message();
  net::SetQuickAck(socket_, true);
  return "";
}

void MonitorLink::Close() {
  socket_ = net::Socket{};
  decoder_ = net::FrameDecoder{};
  state_ = net::MonitorDecoder{};
}

std::string MonitorLink::Send(std::string_view commands, int timeout_ms) {
  const net::IoResult r = net::SendFrame(socket_, commands, timeout_ms, &scratch_);
  if (r.ok()) return "";
  return r.status == net::IoStatus::kClosed ? std::string("monitor connection closed")
                                            : "trainer: " + r.Message();
}

std::string MonitorLink::Drain(Wait wait, int quiet_ms, bool* got, int send_timeout_ms) {
  const auto deadline =
      Clock::now() + std::chrono::milliseconds(wait == Wait::kFrame ? quiet_ms : 100);
  bool frame = false;
  for (;;) {
    if (wait == Wait::kQuiet) {
      const int w = std::min(quiet_ms, MsLeft(deadline));
      if (w <= 0 || !net::WaitReadable(socket_, w).ok()) return "";  // quiet
    } else if (wait == Wait::kFrame && !frame) {
      const int w = MsLeft(deadline);
      if (w <= 0 || !net::WaitReadable(socket_, w).ok()) return "";  // none came
    }
    const net::IoResult r = net::Receive(socket_, &decoder_);
    net::SetQuickAck(socket_, true);
    std::string_view payload;
    while (decoder_.Next(&payload) == net::FrameDecoder::Status::kFrame) {
      const net::ParseStatus st = state_.Parse(payload);
      ++messages_;
      frame = true;
      if (st.ok()) {
        *got = true;
      } else if (!state_.has_full_state()) {
        // a delta that does not match our scene: ask for a full state
        std::string cmd;
        net::AppendTrainerCommand(net::ReqFullStateCommand{}, &cmd);
        if (!net::SendFrame(socket_, cmd, send_timeout_ms, &scratch_).ok())
          return "monitor connection closed";
      }
    }
    if (decoder_.failed()) return "monitor stream: " + decoder_.error();
    if (r.status == net::IoStatus::kClosed) return "monitor connection closed";
    if (r.status == net::IoStatus::kError) return "monitor: " + r.Message();
    if (r.status == net::IoStatus::kWouldBlock && wait != Wait::kQuiet &&
        (wait == Wait::kNone || frame))
      return "";
  }
}

}  // namespace ksobi::sim
