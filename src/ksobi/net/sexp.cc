#include "ksobi/net/sexp.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>

#include "ksobi/common/check.h"

namespace ksobi::net {

namespace {

// byte classes: 0 atom byte, 1 whitespace, 2 '(', 3 ')', 4 control (invalid)
enum : uint8_t { kAtomByte = 0, kSpace = 1, kOpen = 2, kClose = 3, kControl = 4 };

constexpr auto kClasses = [] {
  std::array<uint8_t, 256> c{};
  for (int b = 0; b < 0x20; ++b) c[b] = kControl;
  c[0x7F] = kControl;
  c[' '] = c['\t'] = c['\n'] = c['\r'] = kSpace;
  c['('] = kOpen;
  c[')'] = kClose;
  return c;
}();

inline uint8_t ClassOf(char ch) { return kClasses[static_cast<unsigned char>(ch)]; }

// from_chars does not accept a leading '+'
std::string_view StripPlus(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  return s;
}

}  // namespace

const char* ToString(ParseError code) {
  switch (code) {
    case ParseError::kNone:
      return "ok";
    case ParseError::kMessageTooLong:
      return "message too long";
    case ParseError::kTooDeep:
      return "lists nested too deeply";
    case ParseError::kTooManyNodes:
      return "too many nodes";
    case ParseError::kAtomTooLong:
      return "atom too long";
    case ParseError::kUnclosedList:
      return "unclosed '('";
    case ParseError::kUnexpectedClose:
      return "unexpected ')'";
    case ParseError::kInvalidByte:
      return "invalid (control) byte";
    case ParseError::kTopLevelAtom:
      return "atom outside a list";
    case ParseError::kMalformed:
      return "malformed message";
  }
  return "unknown error";
}

std::string ParseStatus::ToString() const {
  if (ok()) return "ok";
  std::string s = "byte " + std::to_string(offset) + ": ";
  s += detail ? detail : net::ToString(code);
  return s;
}

// ---- Sexp ----

SexpRange Sexp::children() const {
  if (!is_list()) return {};
  return SexpRange(node_ + 1, node_ + node_->span);
}

Sexp Sexp::child(int i) const {
  if (!is_list() || i < 0 || i >= size()) return {};
  const SexpNode* p = node_ + 1;
  for (; i > 0; --i) p += p->span;
  return Sexp(p);
}

std::string_view Sexp::head() const {
  if (!is_list() || node_->num_children == 0 || node_[1].is_list) return {};
  return node_[1].text;
}

Sexp Sexp::Find(std::string_view name) const {
  for (Sexp c : children())
    if (c.is_list() && c.head() == name) return c;
  return {};
}

bool Sexp::ToDouble(double* value) const {
  if (!is_atom()) return false;
  const std::string_view s = StripPlus(node_->text);
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

bool Sexp::ToInt(int* value) const {
  if (!is_atom()) return false;
  const std::string_view s = StripPlus(node_->text);
  int v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return false;
  *value = v;
  return true;
}

bool ReadNumbers(Sexp list, double* values, int n) {
  if (!list.is_list() || list.size() != n + 1 || !list.child(0).is_atom()) return false;
  int i = -1;
  for (Sexp c : list.children()) {
    if (i >= 0 && !c.ToDouble(&values[i])) return false;
    ++i;
  }
  return true;
}

bool ReadInt(Sexp list, int* value) {
  return list.is_list() && list.size() == 2 && list.child(0).is_atom() &&
         list.child(1).ToInt(value);
}

bool ReadAtom(Sexp list, std::string_view* atom) {
  if (!list.is_list() || list.size() != 2 || !list.child(0).is_atom()) return false;
  const Sexp a = list.child(1);
  if (!a.is_atom()) return false;
  *atom = a.text();
  return true;
}

bool IsAtomText(std::string_view text) {
  if (text.empty() || text.size() > SexpLimits{}.max_atom_bytes) return false;
  for (char ch : text)
    if (ClassOf(ch) != kAtomByte) return false;
  return true;
}

// ---- parser ----

SexpParser::SexpParser(SexpLimits limits) : limits_(limits) {
  KSOBI_CHECK(limits_.max_depth >= 1);
  KSOBI_CHECK(limits_.max_message_bytes < (size_t{1} << 32));
  KSOBI_CHECK(limits_.max_nodes < (size_t{1} << 32));
  open_.reserve(static_cast<size_t>(limits_.max_depth));
}

ParseStatus SexpParser::Parse(std::string_view text) {
  nodes_.clear();
  open_.clear();
  const auto fail = [this](ParseError code, size_t offset) {
    nodes_.clear();
    open_.clear();
    return ParseStatus::Error(code, offset, nullptr);
  };
  if (text.size() > limits_.max_message_bytes)
    return fail(ParseError::kMessageTooLong, limits_.max_message_bytes);

  const char* const data = text.data();
  const size_t n = text.size();
  const size_t max_depth = static_cast<size_t>(limits_.max_depth);
  size_t i = 0;
  while (i < n) {
    switch (ClassOf(data[i])) {
      case kSpace:
        ++i;
        break;
      case kOpen: {
        if (open_.size() >= max_depth) return fail(ParseError::kTooDeep, i);
        if (nodes_.size() >= limits_.max_nodes) return fail(ParseError::kTooManyNodes, i);
        if (!open_.empty()) ++nodes_[open_.back()].num_children;
        open_.push_back(static_cast<uint32_t>(nodes_.size()));
        SexpNode& node = nodes_.emplace_back();
        node.offset = static_cast<uint32_t>(i);
        node.is_list = true;
        ++i;
        break;
      }
      case kClose: {
        if (open_.empty()) return fail(ParseError::kUnexpectedClose, i);
        SexpNode& node = nodes_[open_.back()];
        open_.pop_back();
        node.span = static_cast<uint32_t>(nodes_.size() - (&node - nodes_.data()));
        node.text = std::string_view(data + node.offset, i + 1 - node.offset);
        ++i;
        break;
      }
      case kControl:
        return fail(ParseError::kInvalidByte, i);
      default: {
        const size_t begin = i;
        if (open_.empty()) return fail(ParseError::kTopLevelAtom, begin);
        const size_t stop = std::min(n, begin + limits_.max_atom_bytes + 1);
        while (i < stop && ClassOf(data[i]) == kAtomByte) ++i;
        if (i - begin > limits_.max_atom_bytes) return fail(ParseError::kAtomTooLong, begin);
        if (nodes_.size() >= limits_.max_nodes) return fail(ParseError::kTooManyNodes, begin);
        ++nodes_[open_.back()].num_children;
        SexpNode& node = nodes_.emplace_back();
        node.text = std::string_view(data + begin, i - begin);
        node.offset = static_cast<uint32_t>(begin);
        break;
      }
    }
  }
  if (!open_.empty()) return fail(ParseError::kUnclosedList, nodes_[open_.back()].offset);
  return ParseStatus::Ok();
}

// ---- writer ----

SexpWriter::SexpWriter(std::string* out) : out_(out) { KSOBI_CHECK(out != nullptr); }

void SexpWriter::BeforeItem(bool is_list) {
  if (depth_ > 0 && has_items_ && (!is_list || !last_was_list_ || space_between_lists_))
    out_->push_back(' ');
  has_items_ = true;
  last_was_list_ = is_list;
}

SexpWriter& SexpWriter::Open(std::string_view name) {
  Open();
  return Atom(name);
}

SexpWriter& SexpWriter::Open() {
  BeforeItem(true);
  out_->push_back('(');
  ++depth_;
  has_items_ = false;
  return *this;
}

SexpWriter& SexpWriter::Close() {
  KSOBI_CHECK(depth_ > 0);
  out_->push_back(')');
  --depth_;
  has_items_ = true;
  last_was_list_ = true;
  return *this;
}

SexpWriter& SexpWriter::Atom(std::string_view atom) {
  KSOBI_CHECK(depth_ > 0);
  KSOBI_CHECK(IsAtomText(atom));
  BeforeItem(false);
  out_->append(atom);
  return *this;
}

void SexpWriter::AppendNumber(const char* begin, const char* end) {
  KSOBI_CHECK(depth_ > 0);
  BeforeItem(false);
  out_->append(begin, end);
}

SexpWriter& SexpWriter::Fixed(double value, int decimals) {
  KSOBI_CHECK(decimals >= 0 && decimals <= 17);
  char buf[400];  // DBL_MAX has 309 integer digits
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  KSOBI_CHECK(r.ec == std::errc());
  AppendNumber(buf, r.ptr);
  return *this;
}

SexpWriter& SexpWriter::General(double value, int significant) {
  KSOBI_CHECK(significant >= 1 && significant <= 17);
  char buf[64];
  const auto r =
      std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, significant);
  KSOBI_CHECK(r.ec == std::errc());
  AppendNumber(buf, r.ptr);
  return *this;
}

SexpWriter& SexpWriter::Exact(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  KSOBI_CHECK(r.ec == std::errc());
  AppendNumber(buf, r.ptr);
  return *this;
}

SexpWriter& SexpWriter::Int(int64_t value) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  AppendNumber(buf, r.ptr);
  return *this;
}

}  // namespace ksobi::net
