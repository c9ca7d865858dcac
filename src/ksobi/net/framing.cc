#include "ksobi/net/framing.h"

#include <cstring>

#include "ksobi/common/check.h"

namespace ksobi::net {

namespace {

void PutLength(char* p, size_t length) {
  KSOBI_CHECK(length <= UINT32_MAX);
  const auto v = static_cast<uint32_t>(length);
  p[0] = static_cast<char>(v >> 24);
  p[1] = static_cast<char>(v >> 16);
  p[2] = static_cast<char>(v >> 8);
  p[3] = static_cast<char>(v);
}

uint32_t GetLength(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return (uint32_t{u[0]} << 24) | (uint32_t{u[1]} << 16) | (uint32_t{u[2]} << 8) | uint32_t{u[3]};
}

}  // namespace

void AppendFrame(std::string* out, std::string_view payload) {
  char header[kFrameHeaderBytes];
  PutLength(header, payload.size());
  out->append(header, kFrameHeaderBytes);
  out->append(payload);
}

size_t BeginFrame(std::string* out) {
  const size_t begin = out->size();
  out->append(kFrameHeaderBytes, '\0');
  return begin;
}

void EndFrame(std::string* out, size_t begin) {
  KSOBI_CHECK(begin + kFrameHeaderBytes <= out->size());
  PutLength(out->data() + begin, out->size() - begin - kFrameHeaderBytes);
}

FrameDecoder::FrameDecoder(size_t max_frame_bytes) : max_frame_bytes_(max_frame_bytes) {
  KSOBI_CHECK(max_frame_bytes <= UINT32_MAX);
}

void FrameDecoder::Compact() {
  if (begin_ == 0) return;
  if (end_ > begin_) std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
  end_ -= begin_;
  begin_ = 0;
}

std::span<char> FrameDecoder::PrepareWrite(size_t min_bytes) {
  Compact();
  if (buf_.size() - end_ < min_bytes) buf_.resize(end_ + min_bytes);
  return std::span<char>(buf_.data() + end_, buf_.size() - end_);
}

void FrameDecoder::Commit(size_t bytes) {
  KSOBI_CHECK(bytes <= buf_.size() - end_);
  if (failed_) return;
  end_ += bytes;
}

void FrameDecoder::Feed(std::string_view bytes) {
  if (failed_ || bytes.empty()) return;
  const std::span<char> dst = PrepareWrite(bytes.size());
  std::memcpy(dst.data(), bytes.data(), bytes.size());
  end_ += bytes.size();
}

FrameDecoder::Status FrameDecoder::Next(std::string_view* payload) {
  if (failed_) return Status::kError;
  if (end_ - begin_ < kFrameHeaderBytes) return Status::kNeedMore;
  const size_t length = GetLength(buf_.data() + begin_);
  if (length > max_frame_bytes_) {
    failed_ = true;
    error_ = "frame of " + std::to_string(length) + " bytes exceeds the limit of " +
             std::to_string(max_frame_bytes_);
    begin_ = end_ = 0;
    return Status::kError;
  }
  if (end_ - begin_ - kFrameHeaderBytes < length) return Status::kNeedMore;
  *payload = std::string_view(buf_.data() + begin_ + kFrameHeaderBytes, length);
  begin_ += kFrameHeaderBytes + length;
  return Status::kFrame;
}

void FrameDecoder::Reset() {
  begin_ = end_ = 0;
  failed_ = false;
  error_.clear();
}

}  // namespace ksobi::net
