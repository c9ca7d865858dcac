// libFuzzer target: the s-expression parser on arbitrary bytes. Besides "no crash, no hang,
// no sanitizer report", checks that a successful parse is consistent and that writing the
// tree back and parsing it again gives the same tree.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "ksobi/net/sexp.h"

namespace {

using ksobi::net::Sexp;
using ksobi::net::SexpLimits;
using ksobi::net::SexpParser;
using ksobi::net::SexpWriter;

void Require(bool cond, const char* what) {
  if (!cond) {
    std::fprintf(stderr, "sexp_fuzz: invariant failed: %s\n", what);
    std::abort();
  }
}

// checks one subtree (depth: of this node, the top-level lists are 1); returns its node count
size_t Check(Sexp s, std::string_view text, const SexpLimits& lim, int depth) {
  Require(s.valid(), "valid node");
  Require(s.is_atom() || depth <= lim.max_depth, "list depth within the limit");
  const std::string_view t = s.text();
  Require(t.data() >= text.data() && t.data() + t.size() <= text.data() + text.size(),
          "node text inside the buffer");
  Require(s.offset() == static_cast<size_t>(t.data() - text.data()), "offset = text position");
  if (s.is_atom()) {
    Require(!t.empty() && t.size() <= lim.max_atom_bytes, "atom length");
    for (char ch : t)
      Require(ch != ' ' && ch != '(' && ch != ')' && ch != '\n' && ch != '\t' && ch != '\r',
              "atom bytes");
    double d;
    int i;
    (void)s.ToDouble(&d);
    (void)s.ToInt(&i);
    return 1;
  }
  Require(t.size() >= 2 && t.front() == '(' && t.back() == ')', "list text in parentheses");
  size_t nodes = 1;
  int children = 0;
  for (Sexp c : s.children()) {
    nodes += Check(c, text, lim, depth + 1);
    ++children;
  }
  Require(children == s.size(), "child count");
  Require(nodes == s.node()->span, "span = subtree size");
  (void)s.head();
  (void)s.Find("x");
  (void)s.child(children);
  return nodes;
}

void Write(Sexp s, SexpWriter* w) {
  if (s.is_atom()) {
    w->Atom(s.text());
    return;
  }
  w->Open();
  for (Sexp c : s.children()) Write(c, w);
  w->Close();
}

// the atoms and list sizes in pre-order
void Shape(Sexp s, std::string* out) {
  if (s.is_atom()) {
    out->append(s.text());
    out->push_back('\x01');
    return;
  }
  out->append(std::to_string(s.size()));
  out->push_back('\x02');
  for (Sexp c : s.children()) Shape(c, out);
}

void RunOne(SexpParser* parser, std::string_view text) {
  const ksobi::net::ParseStatus st = parser->Parse(text);
  if (!st.ok()) {
    Require(st.offset <= text.size() || st.code == ksobi::net::ParseError::kMessageTooLong,
            "error offset inside the input");
    Require(parser->roots().empty(), "no roots after an error");
    (void)st.ToString();
    return;
  }
  size_t nodes = 0;
  for (Sexp r : parser->roots()) {
    Require(r.is_list(), "top-level nodes are lists");
    nodes += Check(r, text, parser->limits(), 1);
  }
  Require(nodes == parser->num_nodes(), "all nodes reached");

  std::string written, shape;
  SexpWriter w(&written);
  for (Sexp r : parser->roots()) {
    Write(r, &w);
    Shape(r, &shape);
  }
  SexpLimits lim = parser->limits();  // the writer may add spaces: allow for them
  lim.max_message_bytes = 2 * text.size() + 16;
  SexpParser again(lim);
  Require(again.Parse(written).ok(), "written text parses");
  std::string shape2;
  for (Sexp r : again.roots()) Shape(r, &shape2);
  Require(shape == shape2, "written text parses to the same tree");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static SexpParser parser;  // default limits
  static SexpParser tight([] {
    SexpLimits l;
    l.max_depth = 3;
    l.max_atom_bytes = 5;
    l.max_nodes = 40;
    l.max_message_bytes = 200;
    return l;
  }());
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  RunOne(&parser, text);
  RunOne(&tight, text);
  return 0;
}
