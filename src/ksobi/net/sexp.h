#pragma once
/// S-expressions as SimSpark's protocols use them: a parser whose nodes are views into the
/// caller's buffer and an appending writer.
///
/// Grammar (docs/protocol.md):
///   message := ws* (list ws*)*          top-level lists, concatenated, no outer wrapper
///   list    := '(' ws* (item ws*)* ')'
///   item    := list | atom
///   atom    := 1..max_atom_bytes bytes, none of them whitespace, '(', ')' or a control byte
///   ws      := ' ' | '\t' | '\n' | '\r'
/// There is no quoting and no escape (SimSpark never sends either). Control bytes (0x00-0x1F
/// other than the whitespace above, and 0x7F) are errors; bytes >= 0x80 are atom bytes. A
/// top-level atom is an error; an empty list "()" is a valid list with no children.
///
/// Usage (the parser is reused from message to message, so its node buffer keeps its
/// capacity and a parse does not allocate once it has seen a message of that size):
///   SexpParser parser;
///   if (ParseStatus st = parser.Parse(text); !st.ok()) return st;   // never throws
///   for (Sexp top : parser.roots())
///     if (top.head() == "time") top.Find("now").child(1).ToDouble(&now);
///
/// Parsing is one pass over the bytes with an explicit stack (no recursion): linear time,
/// bounded memory (SexpLimits), on any input.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ksobi::net {

/// Bounds on what a parser accepts. Exceeding one is an error, never a crash or truncation.
struct SexpLimits {
  size_t max_message_bytes = size_t{1} << 20;  ///< whole message (1 MiB); < 4 GiB
  int max_depth = 64;                          ///< list nesting, >= 1
  size_t max_atom_bytes = 4096;                ///< one atom
  size_t max_nodes = size_t{1} << 17;          ///< atoms + lists in one message (131072)
};

/// What went wrong in a parse (kNone = success).
enum class ParseError : uint8_t {
  kNone = 0,
  kMessageTooLong,   ///< more than max_message_bytes
  kTooDeep,          ///< nesting deeper than max_depth
  kTooManyNodes,     ///< more than max_nodes atoms + lists
  kAtomTooLong,      ///< an atom longer than max_atom_bytes
  kUnclosedList,     ///< '(' without its ')' (offset = that '(')
  kUnexpectedClose,  ///< ')' without an open list
  kInvalidByte,      ///< a control byte
  kTopLevelAtom,     ///< an atom outside every list
  kMalformed,        ///< valid s-expressions, but not the message expected (see detail)
};

/// Result of a parse: no allocation, on success or failure. `detail` is a static string.
struct ParseStatus {
  ParseError code = ParseError::kNone;
  size_t offset = 0;             ///< byte offset in the parsed text where the error is
  const char* detail = nullptr;  ///< what is wrong (static text); nullptr on success

  bool ok() const { return code == ParseError::kNone; }
  /// "byte 12: unexpected ')'" ("ok" on success).
  std::string ToString() const;

  static ParseStatus Ok() { return {}; }
  static ParseStatus Error(ParseError code, size_t offset, const char* detail) {
    return {code, offset, detail};
  }
};

/// Static name of an error code ("unclosed '('", "atom too long", ...).
const char* ToString(ParseError code);

/// One node of a parsed message. Nodes are stored in pre-order, so a list's children follow
/// it and its next sibling is `span` nodes further on.
struct SexpNode {
  std::string_view text;      ///< the atom, or the whole list from '(' to ')'
  uint32_t offset = 0;        ///< byte offset of `text` in the parsed buffer
  uint32_t span = 1;          ///< nodes in this subtree, the node itself included
  uint32_t num_children = 0;  ///< lists: direct children; atoms: 0
  bool is_list = false;
};

class SexpRange;

/// A cheap, copyable view of one parsed node (or of nothing: a default or not-found Sexp,
/// on which every accessor is safe and returns empty / false). Valid while the parser that
/// made it is neither destroyed nor used for another Parse, and the text is alive.
class Sexp {
 public:
  Sexp() = default;
  explicit Sexp(const SexpNode* node) : node_(node) {}

  bool valid() const { return node_ != nullptr; }
  explicit operator bool() const { return valid(); }
  bool is_list() const { return node_ && node_->is_list; }
  bool is_atom() const { return node_ && !node_->is_list; }
  /// The atom's text, or the whole list's source text; "" when not valid.
  std::string_view text() const { return node_ ? node_->text : std::string_view(); }
  /// Byte offset in the parsed buffer (0 when not valid).
  size_t offset() const { return node_ ? node_->offset : 0; }
  /// Number of direct children (0 for atoms and invalid nodes).
  int size() const { return node_ ? static_cast<int>(node_->num_children) : 0; }
  /// The direct children, in order (empty for atoms).
  SexpRange children() const;
  /// The i-th direct child (0-based, linear in i); invalid when out of range.
  Sexp child(int i) const;
  /// A list's first child when that is an atom (the name of "(name ...)"), else "".
  std::string_view head() const;
  /// The first direct child that is a list with head `name`; invalid when none.
  Sexp Find(std::string_view name) const;
  /// The atom as a finite double (decimal or exponent notation, optional sign); false when
  /// this is not such an atom (then *value is unchanged).
  bool ToDouble(double* value) const;
  /// The atom as a decimal int (optional sign); false when it is not one or out of range.
  bool ToInt(int* value) const;

  const SexpNode* node() const { return node_; }

 private:
  const SexpNode* node_ = nullptr;
};

/// A range of sibling nodes, iterated as Sexp values.
class SexpRange {
 public:
  class Iterator {
   public:
    using value_type = Sexp;
    using difference_type = std::ptrdiff_t;
    Iterator() = default;
    explicit Iterator(const SexpNode* p) : p_(p) {}
    Sexp operator*() const { return Sexp(p_); }
    Iterator& operator++() {
      p_ += p_->span;
      return *this;
    }
    Iterator operator++(int) {
      Iterator it = *this;
      ++*this;
      return it;
    }
    bool operator==(const Iterator& o) const { return p_ == o.p_; }

   private:
    const SexpNode* p_ = nullptr;
  };

  SexpRange() = default;
  SexpRange(const SexpNode* begin, const SexpNode* end) : begin_(begin), end_(end) {}
  Iterator begin() const { return Iterator(begin_); }
  Iterator end() const { return Iterator(end_); }
  bool empty() const { return begin_ == end_; }

 private:
  const SexpNode* begin_ = nullptr;
  const SexpNode* end_ = nullptr;
};

// ---- reading helpers for "(name values...)" lists, as the protocol messages use them ----

/// "(name V1 .. Vn)": the n items after the head as finite numbers, and nothing more.
bool ReadNumbers(Sexp list, double* values, int n);
/// "(name V)": one finite number.
inline bool ReadDouble(Sexp list, double* value) { return ReadNumbers(list, value, 1); }
/// "(name N)": one integer.
bool ReadInt(Sexp list, int* value);
/// "(name ATOM)": one atom.
bool ReadAtom(Sexp list, std::string_view* atom);
/// A kMalformed status at `at` (offset 0 when `at` is not valid).
inline ParseStatus MalformedAt(Sexp at, const char* detail) {
  return ParseStatus::Error(ParseError::kMalformed, at.offset(), detail);
}

/// True for text that the grammar reads back as one atom: 1..4096 bytes, no whitespace,
/// parenthesis or control byte.
bool IsAtomText(std::string_view text);

/// Parses messages into a node buffer it owns and reuses. Not thread-safe; use one per
/// connection or thread.
class SexpParser {
 public:
  explicit SexpParser(SexpLimits limits = {});

  /// Parses `text`, which is not copied: the nodes view into it, so keep it alive and
  /// unchanged while using roots(). On failure roots() is empty. Never throws.
  ParseStatus Parse(std::string_view text);

  /// The top-level lists of the last successful Parse, in order.
  SexpRange roots() const { return SexpRange(nodes_.data(), nodes_.data() + nodes_.size()); }
  /// Atoms + lists of the last successful Parse.
  size_t num_nodes() const { return nodes_.size(); }
  const SexpLimits& limits() const { return limits_; }

 private:
  SexpLimits limits_;
  std::vector<SexpNode> nodes_;
  std::vector<uint32_t> open_;  // indices of the open lists, innermost last
};

/// Appends s-expressions to a string (which it does not clear), inserting the separators:
/// a space between the items of a list, nothing between top-level lists. With
/// set_space_between_lists(false) a list directly after another list of the same list gets
/// no space either: "(init (unum 1)(teamname X))". Nothing is allocated beyond the string's
/// own growth. Writing an invalid atom (IsAtomText false) is a bug (KSOBI_CHECK).
class SexpWriter {
 public:
  explicit SexpWriter(std::string* out);

  /// "(name": opens a list whose first item is the atom `name`.
  SexpWriter& Open(std::string_view name);
  /// "(": opens a list with no head.
  SexpWriter& Open();
  /// ")": closes the innermost open list (a bug when none is open).
  SexpWriter& Close();
  /// One atom.
  SexpWriter& Atom(std::string_view atom);
  /// A number in fixed notation with `decimals` digits after the point (0..17), like the
  /// server's perceptors ("-0.00", "12.34"); non-finite values print as "nan" / "inf".
  SexpWriter& Fixed(double value, int decimals = 2);
  /// A number with at most `significant` significant digits in %g style ("30", "0.042",
  /// "-8.74228e-08"), like the server's monitor stream (1..17).
  SexpWriter& General(double value, int significant = 6);
  /// A number that reads back as exactly the same double (shortest round trip).
  SexpWriter& Exact(double value);
  /// An integer.
  SexpWriter& Int(int64_t value);

  /// Helpers for the common "(name value)" lists.
  SexpWriter& AtomList(std::string_view name, std::string_view atom) {
    return Open(name).Atom(atom).Close();
  }
  SexpWriter& IntList(std::string_view name, int64_t value) {
    return Open(name).Int(value).Close();
  }
  SexpWriter& FixedList(std::string_view name, double value, int decimals = 2) {
    return Open(name).Fixed(value, decimals).Close();
  }

  void set_space_between_lists(bool on) { space_between_lists_ = on; }
  /// Number of open lists.
  int depth() const { return depth_; }
  std::string* out() const { return out_; }

 private:
  void BeforeItem(bool is_list);
  void AppendNumber(const char* begin, const char* end);

  std::string* out_;
  int depth_ = 0;
  bool has_items_ = false;      // the innermost open list already has an item
  bool last_was_list_ = false;  // and its last item is a list
  bool space_between_lists_ = true;
};

}  // namespace ksobi::net
