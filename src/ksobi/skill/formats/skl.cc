#include "ksobi/skill/formats/skl.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/robot/joints.h"
#include "ksobi/robot/nao.h"

namespace ksobi::skill {

namespace {

// UT's effector names in robot::JointId order
constexpr std::array<std::string_view, robot::kMaxJoints> kUtNames = {
    "EFF_H1",  "EFF_H2",  "EFF_LA1", "EFF_LA2", "EFF_LA3", "EFF_LA4", "EFF_RA1", "EFF_RA2",
    "EFF_RA3", "EFF_RA4", "EFF_LL1", "EFF_LL2", "EFF_LL3", "EFF_LL4", "EFF_LL5", "EFF_LL6",
    "EFF_RL1", "EFF_RL2", "EFF_RL3", "EFF_RL4", "EFF_RL5", "EFF_RL6", "EFF_LL7", "EFF_RL7"};

constexpr std::string_view kMetaTag = "ksobi-meta";
constexpr int kMaxExprDepth = 200;

std::optional<int> JointFromSklName(std::string_view name) {
  for (int j = 0; j < robot::kMaxJoints; ++j) {
    if (kUtNames[j] == name || robot::EffectorName(j) == name) return j;
  }
  return std::nullopt;
}

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsNameChar(char c) {
  return IsDigit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

bool IsKeyword(std::string_view w) {
  static constexpr std::array<std::string_view, 16> kKeywords = {
      "STARTSKILL", "ENDSKILL", "STARTSTATE",   "ENDSTATE", "REFLECTSKILL", "settar",
      "inctar",     "setscale", "reset",        "wait",     "end",          "setfoot",
      "STARTCURVE", "ENDCURVE", "controlpoint", "stabilize"};
  for (auto k : kKeywords) {
    if (k == w) return true;
  }
  return false;
}

bool IsUnsupported(std::string_view w) {
  return w == "setfoot" || w == "STARTCURVE" || w == "ENDCURVE" || w == "controlpoint" ||
         w == "stabilize";
}

// shortest text that reads back as exactly v
std::string FormatNumber(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

std::string Quote(std::string_view s) {
  std::string q = "'";  // appended, not inserted in front of a temporary (GCC 12's -Wrestrict)
  q += s;
  q += '\'';
  return q;
}

// splits on '\n'; a final newline does not start another line
std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

// %XX-escaping of metadata keys and values
std::string EncodeMeta(const std::string& s, bool is_key) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    bool escape = c == '%' || c < 0x20 || c == 0x7f;
    if (c == ' ' && (is_key || i == 0 || i + 1 == s.size())) escape = true;
    if (escape) {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

int HexValue(char c) {
  if (IsDigit(c)) return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::string DecodeMeta(std::string_view s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && HexValue(s[i + 1]) >= 0 && HexValue(s[i + 2]) >= 0) {
      out += static_cast<char>(HexValue(s[i + 1]) * 16 + HexValue(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

struct MetaLine {
  int line;
  std::string key, value;
};

// parses the text after '#' of a whole-line comment; nullopt if it is no metadata line
std::optional<std::pair<std::string, std::string>> ParseMetaComment(std::string_view c) {
  if (!c.empty() && c.back() == '\r') c.remove_suffix(1);
  size_t i = 0;
  while (i < c.size() && (c[i] == ' ' || c[i] == '\t')) ++i;
  c.remove_prefix(i);
  if (c.substr(0, kMetaTag.size()) != kMetaTag) return std::nullopt;
  c.remove_prefix(kMetaTag.size());
  if (c.empty()) return std::nullopt;
  if (c[0] != ' ' && c[0] != '\t') return std::nullopt;
  c.remove_prefix(1);
  const size_t sep = c.find_first_of(" \t");
  std::string_view key = c.substr(0, sep);
  std::string_view value = sep == std::string_view::npos ? std::string_view() : c.substr(sep + 1);
  return std::make_pair(DecodeMeta(key), DecodeMeta(value));
}

// what the current macro is doing to a keyframe under construction
struct StateBuild {
  Keyframe keyframe;
  bool has_wait = false;
};

class Parser {
 public:
  Parser(const std::string& text, const std::string& source, const SklParams& params,
         const RangePolicy& range)
      : source_(source), robot_(robot::MakeNao(4)), range_(range) {
    std::vector<std::string> raw = SplitLines(text);
    last_line_ = static_cast<int>(raw.size());
    for (size_t i = 0; i < raw.size(); ++i) {
      const int line = static_cast<int>(i) + 1;
      const std::string& l = raw[i];
      const size_t hash = l.find('#');
      std::string code = l.substr(0, hash);
      if (hash != std::string::npos && code.find_first_not_of(" \t\r\v\f") == std::string::npos) {
        if (auto m = ParseMetaComment(std::string_view(l).substr(hash + 1))) {
          meta_.push_back({line, std::move(m->first), std::move(m->second)});
        }
      }
      pasted_.emplace_back();
      code = Substitute(code, line, params, &pasted_.back());
      // a '#' pasted in from a parameter value starts a comment too (as in UT)
      if (size_t h = code.find('#'); h != std::string::npos) code.resize(h);
      lines_.push_back(std::move(code));
    }
  }

  std::vector<Skill> Run() {
    std::vector<Skill> skills;
    while (!AtEnd()) {
      const int line = Line();
      const std::string w = ReadName();
      if (w.empty()) FailUnexpected(line);
      if (w == "STARTSKILL") {
        skills.push_back(ParseSkill(line));
      } else if (w == "REFLECTSKILL") {
        skills.push_back(ParseReflect(line, skills));
      } else {
        CheckSupported(w, line);
        if (IsKeyword(w)) Fail(line, "unexpected " + Quote(w) + " outside a skill");
        Fail(line, "unknown keyword " + Quote(w));
      }
    }
    if (skills.empty()) Fail(0, "no skills in file");
    return skills;
  }

 private:
  // a parameter's value pasted into a line: [begin, end) of the substituted code
  struct Pasted {
    size_t begin, end;
    std::string name;
    const SklParam* param;
  };

  // an error in text pasted from a parameter file names that file's line, and where the
  // .skl file uses it
  [[noreturn]] void Fail(int line, const std::string& what) const {
    if (tok_li_ < pasted_.size()) {
      for (const Pasted& p : pasted_[tok_li_]) {
        if (tok_col_ < p.begin || tok_col_ >= p.end || p.param->source.empty()) continue;
        throw InputError(p.param->source, p.param->line,
                         "the value " + Quote(p.param->value) + " of parameter " + Quote(p.name) +
                             " does not fit where " + source_ + ":" + std::to_string(tok_li_ + 1) +
                             " uses $" + p.name + ": " + what);
      }
    }
    throw InputError(source_, line, what);
  }

  std::string Substitute(const std::string& code, int line, const SklParams& params,
                         std::vector<Pasted>* pasted) const {
    if (code.find('$') == std::string::npos) return code;
    std::string out;
    for (size_t i = 0; i < code.size();) {
      if (code[i] != '$') {
        out += code[i++];
        continue;
      }
      size_t j = i + 1;
      while (j < code.size() && IsNameChar(code[j])) ++j;
      const std::string name = code.substr(i + 1, j - i - 1);
      if (name.empty()) Fail(line, "'$' without a parameter name");
      auto it = params.values.find(name);
      if (it == params.values.end()) FailUnknownParameter(name, line, params);
      pasted->push_back({out.size(), out.size() + it->second.value.size(), name, &it->second});
      out += it->second.value;
      i = j;
    }
    return out;
  }

  [[noreturn]] void FailUnknownParameter(const std::string& name, int line,
                                         const SklParams& params) const {
    const std::string use = source_ + ":" + std::to_string(line) + " uses $" + name;
    if (auto s = params.skipped.find(name); s != params.skipped.end()) {
      throw InputError(s->second.source, s->second.line,
                       s->second.why + ", and " + use + " (league agents skip the line too)");
    }
    if (params.from_files && params.files.empty()) {
      Fail(line,
           "the skill uses parameter " + Quote(name) + ": give its parameter file with --params");
    }
    std::string files;
    for (const std::string& f : params.files) files += (files.empty() ? "" : ", ") + f;
    Fail(line,
         "unknown parameter '$" + name + "'" + (files.empty() ? "" : " (not in " + files + ")"));
  }

  // --- cursor over the substituted code ---

  void SkipSpace() {
    while (li_ < lines_.size()) {
      const std::string& l = lines_[li_];
      while (col_ < l.size() && IsSpace(l[col_])) ++col_;
      if (col_ < l.size()) break;
      ++li_;
      col_ = 0;
    }
    tok_li_ = li_;
    tok_col_ = col_;
  }
  bool AtEnd() {
    SkipSpace();
    return li_ >= lines_.size();
  }
  // line of the next token, the last line at the end
  int Line() {
    SkipSpace();
    return li_ < lines_.size() ? static_cast<int>(li_) + 1 : std::max(last_line_, 1);
  }
  char Peek() {
    SkipSpace();
    return li_ < lines_.size() ? lines_[li_][col_] : '\0';
  }
  std::string ReadWhile(bool (*pred)(char)) {
    SkipSpace();
    if (li_ >= lines_.size()) return "";
    const std::string& l = lines_[li_];
    const size_t start = col_;
    while (col_ < l.size() && pred(l[col_])) ++col_;
    return l.substr(start, col_ - start);
  }
  std::string ReadName() { return ReadWhile(IsNameChar); }
  std::string ReadWord() {
    return ReadWhile([](char c) { return !IsSpace(c); });
  }
  std::string PeekName() {
    const size_t li = li_, col = col_;
    std::string w = ReadName();
    li_ = li;
    col_ = col;
    return w;
  }
  // the next token for messages
  std::string Describe() {
    if (AtEnd()) return "end of file";
    const std::string w = PeekName();
    if (!w.empty()) return Quote(w);
    return Quote(std::string(1, Peek()));
  }
  [[noreturn]] void FailUnexpected(int line) {
    if (Peek() == ')') Fail(line, "unbalanced parenthesis");
    Fail(line, "unexpected character " + Describe());
  }
  void CheckSupported(const std::string& w, int line) const {
    if (IsUnsupported(w)) Fail(line, Quote(w) + " is not supported yet (needs inverse kinematics)");
  }

  // --- skills ---

  // a skill name after STARTSKILL / REFLECTSKILL: any run of non-space characters
  std::string ReadSkillName(const std::string& after) {
    const size_t li = li_, col = col_;
    const std::string w = ReadWord();
    if (w.empty() || IsKeyword(w)) {
      li_ = li;
      col_ = col;
      Fail(Line(), "missing skill name after " + after + " (found " + Describe() + ")");
    }
    return w;
  }

  void CheckNewName(const std::string& name, int line) {
    auto [it, inserted] = names_.emplace(name, line);
    if (!inserted) {
      Fail(line, "duplicate skill name " + Quote(name) + " (first defined at line " +
                     std::to_string(it->second) + ")");
    }
  }

  // moves metadata comments before `line` into `meta`
  void TakeMeta(int line, std::map<std::string, std::string>& meta) {
    while (meta_next_ < meta_.size() && meta_[meta_next_].line < line) {
      meta[meta_[meta_next_].key] = meta_[meta_next_].value;
      ++meta_next_;
    }
  }

  Skill ParseReflect(int line, const std::vector<Skill>& skills) {
    const int src_line = Line();
    const std::string src = ReadSkillName("REFLECTSKILL");
    const int dst_line = Line();
    const std::string dst = ReadSkillName("REFLECTSKILL " + src);
    const Skill* found = nullptr;
    for (const Skill& s : skills) {
      if (s.name == src) found = &s;
    }
    if (!found) Fail(src_line, "REFLECTSKILL of unknown skill " + Quote(src));
    CheckNewName(dst, dst_line);
    Skill m = Mirror(*found, dst);
    TakeMeta(line, m.metadata);
    return m;
  }

  Skill ParseSkill(int start_line) {
    Skill s;
    const int name_line = Line();
    s.name = ReadSkillName("STARTSKILL");
    CheckNewName(s.name, name_line);
    target_ = {};  // a skill starts from targets it does not know
    while (true) {
      if (AtEnd()) {
        Fail(Line(), "missing ENDSKILL of skill " + Quote(s.name) + " (started at line " +
                         std::to_string(start_line) + ")");
      }
      const int line = Line();
      const std::string w = ReadName();
      if (w.empty()) FailUnexpected(line);
      if (w == "ENDSKILL") {
        if (s.keyframes.empty()) Fail(line, "skill " + Quote(s.name) + " has no states");
        TakeMeta(line, s.metadata);
        return s;
      }
      if (w == "STARTSTATE") {
        s.keyframes.push_back(ParseState(line));
        continue;
      }
      CheckSupported(w, line);
      if (w == "STARTSKILL" || w == "REFLECTSKILL") {
        Fail(line, "missing ENDSKILL of skill " + Quote(s.name) + " before " + Quote(w));
      }
      if (IsKeyword(w)) Fail(line, "unexpected " + Quote(w) + " outside a state");
      Fail(line, "unknown keyword " + Quote(w));
    }
  }

  Keyframe ParseState(int start_line) {
    StateBuild st;
    state_start_ = target_;
    while (true) {
      if (AtEnd()) {
        Fail(Line(), "missing ENDSTATE (state started at line " + std::to_string(start_line) + ")");
      }
      const int line = Line();
      const std::string w = ReadName();
      if (w.empty()) FailUnexpected(line);
      if (w == "ENDSTATE") {
        if (!st.has_wait) Fail(line, "state without wait");
        return st.keyframe;
      }
      CheckSupported(w, line);
      if (w == "settar" || w == "inctar" || w == "setscale") {
        ParseTargets(w, line, st);
      } else if (w == "reset") {
        ParseReset(line, st);
      } else if (w == "wait") {
        ParseWait(line, st);
      } else if (w == "STARTSKILL" || w == "ENDSKILL" || w == "STARTSTATE" || w == "REFLECTSKILL") {
        Fail(line, "missing ENDSTATE before " + Quote(w));
      } else if (w == "end") {
        Fail(line, "unexpected 'end'");
      } else {
        Fail(line, "unknown keyword " + Quote(w));
      }
    }
  }

  // reads the next name inside macro `macro`; "" means the macro's `end` was read
  std::string NextMacroName(const std::string& macro, int macro_line, const char* expected) {
    if (AtEnd()) {
      Fail(Line(), "missing 'end' of " + Quote(macro) + " (line " + std::to_string(macro_line) +
                       ") at end of file");
    }
    const int line = Line();
    const std::string w = ReadName();
    if (w.empty()) {
      if (Peek() == ')') Fail(line, "unbalanced parenthesis");
      Fail(line, std::string("expected ") + expected + " or 'end', found " + Describe());
    }
    if (w == "end") return "";
    if (IsKeyword(w)) {
      Fail(line, "missing 'end' of " + Quote(macro) + " (line " + std::to_string(macro_line) +
                     ") before " + Quote(w));
    }
    return w;
  }

  // the target `deg` the file sets for `joint` as UT's executor sets it: clamped to the
  // joint's range (reported through range_), or refused if range_ is strict; `how` tells
  // how an increment made it
  double Limit(int joint, const std::string& name, double deg, int line,
               const std::string& how = "") const {
    const auto& spec = robot_.joints[joint];
    if (!OutsideRange(spec, deg)) return deg;
    const double used = ClampToRange(spec, deg);
    range_.Clamped(source_, line,
                   "angle " + FormatNumber(deg) + how + " of " + name + " outside the range " +
                       FormatNumber(spec.min_deg) + " .. " + FormatNumber(spec.max_deg),
                   FormatNumber(used));
    return used;
  }

  // inctar `inc` on `joint`, whose target UT's executor knows (the skill has set it): the
  // increment adds to the clamped target and the sum is clamped again
  void Increment(int joint, const std::string& name, double inc, int line, JointTarget& t) {
    std::optional<double>& target = target_[joint];
    const double want = *target + inc;
    const double used =
        Limit(joint, name, want, line,
              " (inctar " + FormatNumber(inc) + " on " + FormatNumber(*target) + ")");
    if (t.mode == TargetMode::kAbsolute) {
      t.angle = used;
    } else if (used != want) {
      // relative to the state's start, which is known too: the target was set before it
      t.mode = TargetMode::kRelative;
      t.angle = used - *state_start_[joint];
    } else {
      t.angle = t.mode == TargetMode::kNone ? inc : t.angle + inc;
      t.mode = TargetMode::kRelative;
    }
    target = used;
  }

  void ParseTargets(const std::string& macro, int macro_line, StateBuild& st) {
    int count = 0;
    while (true) {
      const int line = Line();
      const std::string name = NextMacroName(macro, macro_line, "a joint name");
      if (name.empty()) break;
      const auto joint = JointFromSklName(name);
      if (!joint) Fail(line, "unknown joint " + Quote(name));
      const double v = ParseExpression();
      JointTarget& t = st.keyframe.joints[*joint];
      if (macro == "settar") {
        t.mode = TargetMode::kAbsolute;
        t.angle = Limit(*joint, name, v, line);
        target_[*joint] = t.angle;
      } else if (macro == "inctar") {
        if (target_[*joint]) {
          Increment(*joint, name, v, line, t);
        } else if (t.mode == TargetMode::kNone) {
          // on a target the skill has not set: the executor clamps it when it runs
          t.mode = TargetMode::kRelative;
          t.angle = v;
        } else {
          const double sum = t.angle + v;
          if (!std::isfinite(sum)) Fail(line, "target of " + name + " is not finite");
          t.angle = sum;
        }
      } else {
        if (v < 0) Fail(line, "scale of " + name + " must be >= 0 (got " + FormatNumber(v) + ")");
        t.scale = v;
      }
      ++count;
    }
    if (count == 0) Fail(macro_line, Quote(macro) + " without joints");
  }

  void ParseReset(int macro_line, StateBuild& st) {
    static const robot::JointArray<double> kPose = DefaultResetPose();
    int count = 0;
    while (true) {
      const int line = Line();
      const std::string part = NextMacroName("reset", macro_line, "a body part");
      if (part.empty()) break;
      int first = 0, last = -1;  // joint id range of the part
      if (part == "HEAD") {
        first = robot::kHe1, last = robot::kHe2;
      } else if (part == "ARM_LEFT") {
        first = robot::kLae1, last = robot::kLae4;
      } else if (part == "ARM_RIGHT") {
        first = robot::kRae1, last = robot::kRae4;
      } else if (part == "LEG_LEFT") {
        first = robot::kLle1, last = robot::kLle6;
      } else if (part == "LEG_RIGHT") {
        first = robot::kRle1, last = robot::kRle6;
      } else {
        Fail(line, "unknown body part " + Quote(part));
      }
      for (int j = first; j <= last; ++j) {
        st.keyframe.joints[j].mode = TargetMode::kAbsolute;
        st.keyframe.joints[j].angle = kPose[j];
        target_[j] = kPose[j];
      }
      ++count;
    }
    if (count == 0) Fail(macro_line, "'reset' without body parts");
  }

  void ParseWait(int macro_line, StateBuild& st) {
    if (st.has_wait) Fail(macro_line, "state with more than one wait");
    if (AtEnd()) {
      Fail(Line(),
           "missing 'end' of 'wait' (line " + std::to_string(macro_line) + ") at end of file");
    }
    const double hold = ParseExpression();
    if (hold <= 0) Fail(macro_line, "hold time must be > 0");
    if (AtEnd()) {
      Fail(Line(),
           "missing 'end' of 'wait' (line " + std::to_string(macro_line) + ") at end of file");
    }
    const int line = Line();
    const std::string w = ReadName();
    if (w != "end") {
      if (w.empty() && Peek() == ')') Fail(line, "unbalanced parenthesis");
      if (IsKeyword(w)) {
        Fail(line, "missing 'end' of 'wait' (line " + std::to_string(macro_line) + ") before " +
                       Quote(w));
      }
      Fail(line,
           "expected 'end' after the time of 'wait', found " + (w.empty() ? Describe() : Quote(w)));
    }
    st.keyframe.hold = hold;
    st.has_wait = true;
  }

  // --- expressions ---

  double ParseExpression() {
    depth_ = 0;
    const double v = ParseSum();
    if (Peek() == ')') Fail(Line(), "unbalanced parenthesis");
    return v;
  }

  double Checked(double v, int line) const {
    if (!std::isfinite(v)) Fail(line, "expression result is not finite");
    return v;
  }

  double ParseSum() {
    double v = ParseProduct();
    while (Peek() == '+' || Peek() == '-') {
      const char op = Peek();
      const int line = Line();
      ++col_;
      const double r = ParseProduct();
      v = Checked(op == '+' ? v + r : v - r, line);
    }
    return v;
  }

  double ParseProduct() {
    double v = ParseUnary();
    while (Peek() == '*' || Peek() == '/') {
      const char op = Peek();
      const int line = Line();
      ++col_;
      const double r = ParseUnary();
      if (op == '/' && r == 0) Fail(line, "division by zero");
      v = Checked(op == '*' ? v * r : v / r, line);
    }
    return v;
  }

  double ParseUnary() {
    const char c = Peek();
    if (c == '+' || c == '-') {
      if (++depth_ > kMaxExprDepth) Fail(Line(), "expression nested too deeply");
      ++col_;
      const double v = ParseUnary();
      --depth_;
      return c == '-' ? -v : v;
    }
    return ParsePrimary();
  }

  double ParsePrimary() {
    const char c = Peek();
    const int line = Line();
    if (c == '(') {
      if (++depth_ > kMaxExprDepth) Fail(line, "expression nested too deeply");
      ++col_;
      const double v = ParseSum();
      if (Peek() != ')') Fail(line, "unbalanced parenthesis");
      ++col_;
      --depth_;
      return v;
    }
    if (IsDigit(c) || c == '.') return ParseNumber();
    Fail(line, "expected a number, found " + Describe());
  }

  double ParseNumber() {
    SkipSpace();
    const int line = Line();
    const std::string& l = lines_[li_];
    const size_t start = col_;
    size_t i = col_;
    int digits = 0;
    while (i < l.size() && IsDigit(l[i])) ++i, ++digits;
    if (i < l.size() && l[i] == '.') {
      ++i;
      while (i < l.size() && IsDigit(l[i])) ++i, ++digits;
    }
    bool ok = digits > 0;
    if (ok && i < l.size() && (l[i] == 'e' || l[i] == 'E')) {
      size_t k = i + 1;
      if (k < l.size() && (l[k] == '+' || l[k] == '-')) ++k;
      const size_t exp_start = k;
      while (k < l.size() && IsDigit(l[k])) ++k;
      if (k == exp_start) ok = false;
      i = k;
    }
    // a number glued to a name ("25end") is malformed too
    size_t end = i;
    while (end < l.size() && (IsNameChar(l[end]) || l[end] == '.')) ++end;
    if (end != i) ok = false;
    const std::string text = l.substr(start, end - start);
    if (!ok) Fail(line, "malformed number " + Quote(text));
    double v = 0;
    const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
    if (res.ec == std::errc::result_out_of_range) Fail(line, "number out of range " + Quote(text));
    if (res.ec != std::errc() || res.ptr != text.data() + text.size()) {
      Fail(line, "malformed number " + Quote(text));
    }
    col_ = end;
    return v;
  }

  std::string source_;
  robot::NaoDescription robot_;
  RangePolicy range_;
  // UT's target of each joint during the current skill where the skill has set it (clamped),
  // and as it was when the current state started
  robot::JointArray<std::optional<double>> target_{}, state_start_{};
  std::vector<std::string> lines_;  // code after substitution, comments removed
  int last_line_ = 0;
  size_t li_ = 0, col_ = 0;
  // where the last token looked at starts (an error there may be in a pasted value)
  size_t tok_li_ = SIZE_MAX, tok_col_ = 0;
  std::vector<std::vector<Pasted>> pasted_;  // per line
  int depth_ = 0;
  std::vector<MetaLine> meta_;
  size_t meta_next_ = 0;
  std::map<std::string, int> names_;  // skill name -> line
};

}  // namespace

SklParams ReadSklParams(const std::vector<std::string>& paths, std::vector<std::string>* warnings) {
  SklParams params;
  params.from_files = true;
  params.files = paths;
  auto warn = [&](const std::string& path, int line, const std::string& what) {
    if (warnings) warnings->push_back(path + ":" + std::to_string(line) + ": warning: " + what);
  };
  for (const std::string& path : paths) {
    const std::vector<std::string> lines = SplitLines(ReadFile(path));
    int comment_start = 0;  // line of an open "/*", 0 if none
    for (size_t i = 0; i < lines.size(); ++i) {
      const int line = static_cast<int>(i) + 1;
      std::string l = lines[i];
      if (!l.empty() && l.back() == '\r') l.pop_back();
      if (comment_start > 0) {
        if (l == "*/") comment_start = 0;
        continue;
      }
      if (l.rfind("/*", 0) == 0) {
        comment_start = line;
        continue;
      }
      if (!l.empty() && l[0] == '#') continue;
      const size_t tab = l.find('\t');
      // UT's agents skip a line without a value ("//" comments work so), silently
      const bool blank = l.find_first_not_of(" \t\v\f") == std::string::npos;
      if (blank || l.rfind("//", 0) == 0) continue;
      // a value of spaces would paste nothing either
      if (tab == std::string::npos ||
          l.find_first_not_of(" \t\v\f", tab + 1) == std::string::npos) {
        const size_t name_end = std::min(l.find_first_of(" \t\v\f"), l.size());
        const std::string name = l.substr(0, name_end);
        const std::string why = tab == std::string::npos
                                    ? "no TAB in " + Quote(l) + " (a parameter is name<TAB>value)"
                                    : "parameter " + Quote(name) + " has no value";
        warn(path, line, why + ": skipped, as league agents do");
        params.skipped[name] = {why, path, line};
        continue;
      }
      params.values[l.substr(0, tab)] = {l.substr(tab + 1), path, line};
    }
    if (comment_start > 0) {
      warn(path, comment_start,
           "block comment not closed by a line '*/': the rest of the file is skipped, as league "
           "agents do");
    }
  }
  return params;
}

std::map<std::string, std::string> ReadParamFiles(const std::vector<std::string>& paths) {
  std::map<std::string, std::string> values;
  for (auto& [name, p] : ReadSklParams(paths).values) values[name] = p.value;
  return values;
}

std::vector<Skill> ParseSkl(const std::string& text, const std::string& source,
                            const std::map<std::string, std::string>& params,
                            const RangePolicy& range) {
  SklParams from_no_file;
  for (const auto& [name, value] : params) from_no_file.values[name] = {value, "", 0};
  return Parser(text, source, from_no_file, range).Run();
}

std::vector<Skill> ReadSkl(const std::string& path, const std::vector<std::string>& param_files,
                           const RangePolicy& range, std::vector<std::string>* param_warnings) {
  const SklParams params = ReadSklParams(param_files, param_warnings);
  return Parser(ReadFile(path), path, params, range).Run();
}

std::string WriteSkl(const std::vector<Skill>& skills) {
  std::string out;
  for (const Skill& s : skills) {
    const std::string where = "skill " + Quote(s.name);
    if (s.name.empty() || s.name.find_first_of("#$") != std::string::npos ||
        std::any_of(s.name.begin(), s.name.end(), IsSpace) || IsKeyword(s.name)) {
      throw InputError(where, 0,
                       "name cannot be written to .skl (empty, a keyword, whitespace, '#' or '$')");
    }
    for (const auto& [key, value] : s.metadata) {
      out += "# ";
      out += kMetaTag;
      out += ' ';
      out += EncodeMeta(key, true);
      if (!value.empty()) out += ' ' + EncodeMeta(value, false);
      out += '\n';
    }
    out += "STARTSKILL " + s.name + "\n";
    for (size_t i = 0; i < s.keyframes.size(); ++i) {
      const Keyframe& k = s.keyframes[i];
      const std::string kwhere = "keyframe " + std::to_string(i);
      auto number = [&](double v, int joint, const char* what) {
        if (!std::isfinite(v)) {
          std::string msg = kwhere;
          if (joint >= 0) msg += ", " + std::string(kUtNames[joint]);
          throw InputError(where, 0, msg + ": " + what + " is not finite");
        }
        return FormatNumber(v);
      };
      out += "STARTSTATE\n";
      std::string settar, inctar, setscale;
      for (int j = 0; j < robot::kMaxJoints; ++j) {
        const JointTarget& t = k.joints[j];
        const std::string name(kUtNames[j]);
        if (t.mode == TargetMode::kAbsolute)
          settar += " " + name + " " + number(t.angle, j, "angle");
        if (t.mode == TargetMode::kRelative)
          inctar += " " + name + " " + number(t.angle, j, "angle");
        if (t.scale) setscale += " " + name + " " + number(*t.scale, j, "scale");
      }
      if (!settar.empty()) out += "settar" + settar + " end\n";
      if (!inctar.empty()) out += "inctar" + inctar + " end\n";
      if (!setscale.empty()) out += "setscale" + setscale + " end\n";
      out += "wait " + number(k.hold, -1, "hold time") + " end\n";
      out += "ENDSTATE\n";
    }
    out += "ENDSKILL\n\n";
  }
  return out;
}

}  // namespace ksobi::skill
