#pragma once
/// Message framing of SimSpark's agent and monitor protocols (simspark-domain.md 5.1, 6):
/// every message is a 4-byte unsigned length in network byte order (big-endian) followed by
/// that many payload bytes; no terminator.
///
/// Usage, receiving side (bytes arrive in arbitrary chunks):
///   FrameDecoder dec;                     // one per connection
///   dec.Feed(chunk);                      // partial headers and payloads are kept
///   std::string_view msg;
///   while (dec.Next(&msg) == FrameDecoder::Status::kFrame) Handle(msg);
///   if (dec.failed()) DropConnection(dec.error());
/// Sending side: AppendFrame(&out, payload), or BeginFrame / write the payload into the same
/// string / EndFrame, which saves a copy.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ksobi::net {

inline constexpr size_t kFrameHeaderBytes = 4;
/// Default bound on one frame's payload (1 MiB, the SexpLimits default).
inline constexpr size_t kDefaultMaxFrameBytes = size_t{1} << 20;

/// Appends the 4-byte big-endian length of `payload` and the payload to *out.
void AppendFrame(std::string* out, std::string_view payload);
/// Appends a 4-byte length placeholder to *out and returns its position, for EndFrame.
size_t BeginFrame(std::string* out);
/// Writes the length of everything appended after the placeholder at `begin`.
void EndFrame(std::string* out, size_t begin);

/// Incremental decoder of a framed byte stream. It keeps at most one partial frame (plus
/// what one Feed brings); its buffer keeps its capacity, so a steady stream does not
/// allocate. A length above max_frame_bytes puts it in a permanent error state: the stream
/// can no longer be resynchronized and the connection must be dropped.
class FrameDecoder {
 public:
  enum class Status {
    kFrame,     ///< *payload is the next complete payload
    kNeedMore,  ///< no complete frame buffered: Feed more bytes
    kError,     ///< the stream is broken (see error()); drop the connection
  };

  explicit FrameDecoder(size_t max_frame_bytes = kDefaultMaxFrameBytes);

  /// Appends received bytes (any split: partial headers, several frames). Ignored in the
  /// error state. Invalidates the payloads returned by Next.
  void Feed(std::string_view bytes);
  /// For receiving without a copy: a writable area of at least `min_bytes` at the end of the
  /// buffer; after writing k bytes into it call Commit(k). Invalidates earlier payloads.
  std::span<char> PrepareWrite(size_t min_bytes);
  void Commit(size_t bytes);

  /// The next complete payload (a view into the decoder's buffer, valid until the next
  /// Feed, PrepareWrite or Reset). Checks the length as soon as a header is complete.
  Status Next(std::string_view* payload);

  bool failed() const { return failed_; }
  /// Why the decoder failed ("" when it did not).
  const std::string& error() const { return error_; }
  /// Bytes received but not yet returned by Next (headers included).
  size_t buffered() const { return end_ - begin_; }
  size_t max_frame_bytes() const { return max_frame_bytes_; }
  /// Back to the initial state (keeps the buffer's capacity).
  void Reset();

 private:
  void Compact();

  std::vector<char> buf_;  // valid bytes are [begin_, end_)
  size_t begin_ = 0;
  size_t end_ = 0;
  size_t max_frame_bytes_;
  bool failed_ = false;
  std::string error_;
};

}  // namespace ksobi::net
