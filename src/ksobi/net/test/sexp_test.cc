#include "ksobi/net/sexp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ksobi/common/rng.h"

namespace ksobi::net {
namespace {

// "(" + body + ")" (built by appending: GCC 12 warns wrongly about operator+ on literals)
std::string Wrap(const std::string& body) {
  std::string s = "(";
  s += body;
  s += ')';
  return s;
}

std::vector<std::string_view> Heads(const SexpParser& p) {
  std::vector<std::string_view> h;
  for (Sexp s : p.roots()) h.push_back(s.head());
  return h;
}

TEST(SexpParser, ParsesConcatenatedTopLevelLists) {
  const std::string msg =
      "(time (now 12.34))(GS (t 0.00) (pm BeforeKickOff))(HJ (n hj1) (ax -0.00))";
  SexpParser p;
  const ParseStatus st = p.Parse(msg);
  ASSERT_TRUE(st.ok()) << st.ToString();
  EXPECT_EQ(Heads(p), (std::vector<std::string_view>{"time", "GS", "HJ"}));

  const Sexp time = *p.roots().begin();
  EXPECT_TRUE(time.is_list());
  EXPECT_EQ(time.size(), 2);
  EXPECT_EQ(time.text(), "(time (now 12.34))");
  EXPECT_EQ(time.offset(), 0u);
  double now = 0;
  ASSERT_TRUE(time.Find("now").child(1).ToDouble(&now));
  EXPECT_DOUBLE_EQ(now, 12.34);

  Sexp gs;
  for (Sexp s : p.roots())
    if (s.head() == "GS") gs = s;
  ASSERT_TRUE(gs.valid());
  EXPECT_EQ(gs.offset(), msg.find("(GS"));
  EXPECT_EQ(gs.Find("pm").child(1).text(), "BeforeKickOff");
  EXPECT_FALSE(gs.Find("nope").valid());
  // (time (now 12.34)): 2 lists + 3 atoms; GS and HJ: 3 lists + 5 atoms each
  EXPECT_EQ(p.num_nodes(), 5u + 8u + 8u);
}

TEST(SexpParser, NavigationOnInvalidNodesIsSafe) {
  const Sexp none;
  EXPECT_FALSE(none.valid());
  EXPECT_FALSE(none.is_list());
  EXPECT_FALSE(none.is_atom());
  EXPECT_EQ(none.size(), 0);
  EXPECT_EQ(none.head(), "");
  EXPECT_FALSE(none.child(0).valid());
  EXPECT_FALSE(none.Find("x").child(3).Find("y").valid());
  double d = 7;
  int i = 7;
  EXPECT_FALSE(none.ToDouble(&d));
  EXPECT_FALSE(none.ToInt(&i));
  EXPECT_EQ(d, 7);
  EXPECT_EQ(i, 7);
  EXPECT_TRUE(none.children().empty());
}

TEST(SexpParser, ChildrenIterateOverDirectChildrenOnly) {
  SexpParser p;
  ASSERT_TRUE(p.Parse("(a (b (c d) e) f ((g)) ())").ok());
  const Sexp a = *p.roots().begin();
  std::vector<std::string> texts;
  for (Sexp c : a.children()) texts.emplace_back(c.text());
  EXPECT_EQ(texts, (std::vector<std::string>{"a", "(b (c d) e)", "f", "((g))", "()"}));
  EXPECT_EQ(a.size(), 5);
  EXPECT_EQ(a.child(1).head(), "b");
  EXPECT_EQ(a.child(3).head(), "");  // first child is a list
  EXPECT_EQ(a.child(4).size(), 0);
  EXPECT_FALSE(a.child(5).valid());
  EXPECT_FALSE(a.child(-1).valid());
  EXPECT_EQ(a.Find("b").Find("c").child(1).text(), "d");
}

TEST(SexpParser, EmptyAndWhitespaceMessagesHaveNoRoots) {
  SexpParser p;
  ASSERT_TRUE(p.Parse("").ok());
  EXPECT_TRUE(p.roots().empty());
  ASSERT_TRUE(p.Parse(" \t\r\n ").ok());
  EXPECT_TRUE(p.roots().empty());
  ASSERT_TRUE(p.Parse("\n(a)\r\n(b)\t").ok());
  EXPECT_EQ(Heads(p), (std::vector<std::string_view>{"a", "b"}));
}

TEST(SexpParser, Numbers) {
  SexpParser p;
  ASSERT_TRUE(p.Parse("(n 1.5 -0.00 +2 1e-3 7 x 1.5x nan inf 0x10 99999999999 - + +-1)").ok());
  const Sexp n = *p.roots().begin();
  double d = 0;
  int i = 0;
  ASSERT_TRUE(n.child(1).ToDouble(&d));
  EXPECT_EQ(d, 1.5);
  ASSERT_TRUE(n.child(2).ToDouble(&d));
  EXPECT_EQ(d, 0.0);
  EXPECT_TRUE(std::signbit(d));
  ASSERT_TRUE(n.child(3).ToDouble(&d));
  EXPECT_EQ(d, 2.0);
  ASSERT_TRUE(n.child(3).ToInt(&i));
  EXPECT_EQ(i, 2);
  ASSERT_TRUE(n.child(4).ToDouble(&d));
  EXPECT_EQ(d, 1e-3);
  ASSERT_TRUE(n.child(5).ToInt(&i));
  EXPECT_EQ(i, 7);
  EXPECT_FALSE(n.child(1).ToInt(&i));  // 1.5 is no int
  for (int k = 6; k <= 14; ++k) {
    EXPECT_FALSE(n.child(k).ToDouble(&d) && k != 11) << n.child(k).text();
    EXPECT_FALSE(n.child(k).ToInt(&i)) << n.child(k).text();
  }
  EXPECT_FALSE(n.ToDouble(&d));  // a list
}

TEST(SexpParser, ReadingHelpers) {
  SexpParser p;
  ASSERT_TRUE(p.Parse("(v 1 2 3)(i 4)(a x)(bad 1 y)((x) 1)").ok());
  std::vector<Sexp> r(p.roots().begin(), p.roots().end());
  double v[3];
  ASSERT_TRUE(ReadNumbers(r[0], v, 3));
  EXPECT_EQ(v[2], 3);
  EXPECT_FALSE(ReadNumbers(r[0], v, 2));  // exactly n
  int i = 0;
  ASSERT_TRUE(ReadInt(r[1], &i));
  EXPECT_EQ(i, 4);
  std::string_view a;
  ASSERT_TRUE(ReadAtom(r[2], &a));
  EXPECT_EQ(a, "x");
  EXPECT_FALSE(ReadNumbers(r[3], v, 2));
  EXPECT_FALSE(ReadDouble(r[4], v));  // no atom head
  EXPECT_FALSE(ReadAtom(r[0], &a));
}

struct BadCase {
  const char* name;
  std::string text;
  ParseError code;
  size_t offset;
};

TEST(SexpParser, MalformedInputGivesErrorsWithOffsets) {
  const std::vector<BadCase> cases = {
      {"truncated", "(time (now 12.3", ParseError::kUnclosedList, 6},
      {"unclosed", "(a)(b", ParseError::kUnclosedList, 3},
      {"only open", "(", ParseError::kUnclosedList, 0},
      {"extra close", "(a))", ParseError::kUnexpectedClose, 3},
      {"close first", ")(a)", ParseError::kUnexpectedClose, 0},
      {"top-level atom", "(a) b", ParseError::kTopLevelAtom, 4},
      {"bare atom", "atom", ParseError::kTopLevelAtom, 0},
      {"nul", std::string("(a \0 b)", 7), ParseError::kInvalidByte, 3},
      {"nul in atom", std::string("(ab\0c)", 6), ParseError::kInvalidByte, 3},
      {"control", "(a \x01)", ParseError::kInvalidByte, 3},
      {"del", "(a \x7f)", ParseError::kInvalidByte, 3},
      {"escape", "(a \x1b[0m)", ParseError::kInvalidByte, 3},
  };
  SexpParser p;
  for (const BadCase& c : cases) {
    const ParseStatus st = p.Parse(c.text);
    EXPECT_EQ(st.code, c.code) << c.name << ": " << st.ToString();
    EXPECT_EQ(st.offset, c.offset) << c.name;
    EXPECT_TRUE(p.roots().empty()) << c.name;
    EXPECT_NE(st.ToString().find("byte"), std::string::npos);
  }
  // the parser is usable again after an error
  ASSERT_TRUE(p.Parse("(ok)").ok());
  EXPECT_EQ(Heads(p), (std::vector<std::string_view>{"ok"}));
}

TEST(SexpParser, EnforcesLimits) {
  SexpLimits lim;
  lim.max_depth = 4;
  lim.max_atom_bytes = 8;
  lim.max_nodes = 10;
  lim.max_message_bytes = 64;
  SexpParser p(lim);
  EXPECT_TRUE(p.Parse("((((a))))").ok());
  ParseStatus st = p.Parse("(((((a)))))");
  EXPECT_EQ(st.code, ParseError::kTooDeep);
  EXPECT_EQ(st.offset, 4u);
  EXPECT_TRUE(p.Parse("(12345678)").ok());
  st = p.Parse("(x 123456789)");
  EXPECT_EQ(st.code, ParseError::kAtomTooLong);
  EXPECT_EQ(st.offset, 3u);
  EXPECT_TRUE(p.Parse("(a b c d e f g h i)").ok());  // 10 nodes
  EXPECT_EQ(p.Parse("(a b c d e f g h i j)").code, ParseError::kTooManyNodes);
  EXPECT_EQ(p.Parse("()()()()()()()()()()()").code, ParseError::kTooManyNodes);
  EXPECT_EQ(p.Parse(std::string(65, ' ')).code, ParseError::kMessageTooLong);
  EXPECT_TRUE(p.Parse(std::string(64, ' ')).ok());
}

TEST(SexpParser, DefaultLimitsRejectDeepAndLongInputWithoutCrashing) {
  SexpParser p;
  const std::string deep = std::string(100000, '(') + std::string(100000, ')');
  EXPECT_EQ(p.Parse(deep).code, ParseError::kTooDeep);
  const std::string ok_deep = std::string(64, '(') + std::string(64, ')');
  EXPECT_TRUE(p.Parse(ok_deep).ok());
  EXPECT_EQ(p.Parse(std::string(65, '(') + std::string(65, ')')).code, ParseError::kTooDeep);
  const std::string long_atom = Wrap(std::string(4097, 'x'));
  EXPECT_EQ(p.Parse(long_atom).code, ParseError::kAtomTooLong);
  EXPECT_TRUE(p.Parse(Wrap(std::string(4096, 'x'))).ok());
  EXPECT_EQ(p.Parse(std::string((1 << 20) + 1, ' ')).code, ParseError::kMessageTooLong);
  std::string many;
  for (int i = 0; i < 70000; ++i) many += "(a)";  // 140000 nodes
  EXPECT_EQ(p.Parse(many).code, ParseError::kTooManyNodes);
}

TEST(SexpParser, RandomBytesNeverCrash) {
  // random mixes of the grammar's bytes and garbage; any outcome but a crash is fine, and a
  // successful parse must be consistent
  Rng rng(42);
  const std::string alphabet = "(()) \n\tab1.-\x01\x7f\x80\xff";
  SexpParser p;
  int ok = 0;
  for (int t = 0; t < 20000; ++t) {
    std::string s(rng() % 40, ' ');
    for (char& ch : s) ch = alphabet[rng() % alphabet.size()];
    const ParseStatus st = p.Parse(s);
    if (!st.ok()) {
      EXPECT_LE(st.offset, s.size());
      continue;
    }
    ++ok;
    size_t spans = 0;
    for (Sexp r : p.roots()) spans += r.node()->span;
    ASSERT_EQ(spans, p.num_nodes()) << s;
  }
  EXPECT_GT(ok, 100);
}

TEST(SexpWriter, SeparatorsAndNumbers) {
  std::string out;
  SexpWriter w(&out);
  w.Open("time").Open("now").Fixed(7.18).Close().Close();
  w.Open("GS").IntList("sl", 0).FixedList("t", 0).AtomList("pm", "BeforeKickOff").Close();
  w.Open("HJ").AtomList("n", "hj1").FixedList("ax", -0.001).Close();
  w.Open("x").Fixed(1.23456, 4).General(0.042).General(30).General(-8.742278e-08).Int(-12);
  w.Exact(0.1).Close();
  EXPECT_EQ(out,
            "(time (now 7.18))(GS (sl 0) (t 0.00) (pm BeforeKickOff))(HJ (n hj1) (ax -0.00))"
            "(x 1.2346 0.042 30 -8.74228e-08 -12 0.1)");
  EXPECT_EQ(w.depth(), 0);

  std::string tight;
  SexpWriter t(&tight);
  t.set_space_between_lists(false);
  t.Open("init").IntList("unum", 1).AtomList("teamname", "KSOBI").Close();
  t.Open().Open("a").Close().Open("b").Close().Atom("c").Close();
  EXPECT_EQ(tight, "(init (unum 1)(teamname KSOBI))((a)(b) c)");
}

TEST(SexpWriter, OutputParsesBack) {
  std::string out = "prefix-kept";
  SexpWriter w(&out);
  w.Open("a").Open().Close().Open("b").Fixed(-1.005, 2).Close().Close();
  EXPECT_EQ(out.substr(0, 11), "prefix-kept");
  SexpParser p;
  ASSERT_TRUE(p.Parse(std::string_view(out).substr(11)).ok());
  const Sexp a = *p.roots().begin();
  EXPECT_EQ(a.size(), 3);
  double v = 0;
  ASSERT_TRUE(a.Find("b").child(1).ToDouble(&v));
  EXPECT_NEAR(v, -1.0, 0.011);
}

TEST(IsAtomText, Rules) {
  EXPECT_TRUE(IsAtomText("rsg/agent/nao/nao_hetero.rsg"));
  EXPECT_TRUE(IsAtomText("-0.00"));
  EXPECT_FALSE(IsAtomText(""));
  EXPECT_FALSE(IsAtomText("a b"));
  EXPECT_FALSE(IsAtomText("a(b"));
  EXPECT_FALSE(IsAtomText("a)"));
  EXPECT_FALSE(IsAtomText(std::string("a\0", 2)));
  EXPECT_FALSE(IsAtomText(std::string(4097, 'x')));
}

}  // namespace
}  // namespace ksobi::net
