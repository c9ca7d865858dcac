#include "ksobi/skill/formats/fcp_xml.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include <pugixml.hpp>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/robot/nao.h"

namespace ksobi::skill {

using robot::EffectorName;
using robot::JointArray;
using robot::JointSpec;
using robot::kMaxJoints;
using robot::MakeNao;
using robot::NaoDescription;

namespace {

// ksobi joint of each FCP index
constexpr std::array<int, kMaxJoints> kFcpToJoint = {
    robot::kHe1,  robot::kHe2,  robot::kLle1, robot::kRle1, robot::kLle2, robot::kRle2,
    robot::kLle3, robot::kRle3, robot::kLle4, robot::kRle4, robot::kLle5, robot::kRle5,
    robot::kLle6, robot::kRle6, robot::kLae1, robot::kRae1, robot::kLae2, robot::kRae2,
    robot::kLae3, robot::kRae3, robot::kLae4, robot::kRae4, robot::kLle7, robot::kRle7};

constexpr std::string_view kWhitespace = " \t\r\n";

std::string_view Trim(std::string_view s) {
  const size_t b = s.find_first_not_of(kWhitespace);
  if (b == std::string_view::npos) return {};
  const size_t e = s.find_last_not_of(kWhitespace);
  return s.substr(b, e - b + 1);
}

// shortest text that reads back as the same double; -0 is written as 0
std::string FormatNumber(double v) {
  if (v == 0) v = 0;
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

enum class NumberStatus { kOk, kNotANumber, kNotFinite };

// a decimal number with optional surrounding whitespace and leading '+'
NumberStatus ParseNumber(std::string_view text, double* out) {
  std::string_view s = Trim(text);
  if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
  if (s.empty()) return NumberStatus::kNotANumber;
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ptr != s.data() + s.size()) return NumberStatus::kNotANumber;
  if (r.ec == std::errc::result_out_of_range) return NumberStatus::kNotFinite;
  if (r.ec != std::errc()) return NumberStatus::kNotANumber;
  if (!std::isfinite(v)) return NumberStatus::kNotFinite;
  *out = v;
  return NumberStatus::kOk;
}

std::string Quote(std::string_view s) {
  std::string q = "\"";  // appended, not inserted in front of a temporary (GCC 12's -Wrestrict)
  q += s;
  q += '"';
  return q;
}

// metadata key -> attribute name: [A-Za-z0-9_-] kept, other bytes ".HH"
std::string EncodeKey(const std::string& key) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out = kFcpMetaPrefix;
  for (const char ch : key) {
    const auto c = static_cast<unsigned char>(ch);
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '-';
    if (plain) {
      out += ch;
    } else {
      out += '.';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// inverse of EncodeKey for the part after the prefix; nullopt if malformed
std::optional<std::string> DecodeKey(std::string_view encoded) {
  std::string out;
  for (size_t i = 0; i < encoded.size(); ++i) {
    if (encoded[i] != '.') {
      out += encoded[i];
      continue;
    }
    if (i + 2 >= encoded.size()) return std::nullopt;
    const int hi = HexDigit(encoded[i + 1]), lo = HexDigit(encoded[i + 2]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

// parses one document; errors carry source:line
class Parser {
 public:
  Parser(const std::string& text, const std::string& source, const RangePolicy& range)
      : text_(text), source_(source), range_(range) {
    for (size_t i = 0; i < text_.size(); ++i) {
      if (text_[i] == '\n') newlines_.push_back(i);
    }
  }

  Skill Parse(const std::string& name) {
    pugi::xml_document doc;
    // utf-8 without conversion keeps pugixml's offsets equal to offsets into text_
    const pugi::xml_parse_result result =
        doc.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!result) {
      size_t offset = std::min<size_t>(static_cast<size_t>(std::max<ptrdiff_t>(result.offset, 0)),
                                       text_.size());
      std::string what = std::string("malformed XML: ") + result.description();
      if (Trim(std::string_view(text_).substr(offset)).empty()) {
        // at the end: report the last line with content
        const size_t last = text_.find_last_not_of(kWhitespace);
        offset = last == std::string::npos ? 0 : last;
        if (result.status != pugi::status_no_document_element) what += " (unexpected end of file)";
      }
      Fail(LineAt(offset), what);
    }

    // pugixml drops text after the root element; a document must end with a '>'
    const size_t last = text_.find_last_not_of(kWhitespace);
    if (last != std::string::npos && text_[last] != '>') {
      const size_t close = text_.rfind('>', last);
      const size_t junk =
          close == std::string::npos ? 0 : text_.find_first_not_of(kWhitespace, close + 1);
      Fail(LineAt(junk), "text after the root element");
    }

    pugi::xml_node root;
    for (pugi::xml_node n : doc.children()) {
      if (IsText(n)) CheckBlank(n, "the document");
      if (n.type() != pugi::node_element) continue;
      if (root) Fail(Line(n), "more than one root element");
      root = n;
    }
    if (!root) Fail(1, "no root element");
    if (std::string_view(root.name()) != "behavior") {
      Fail(Line(root), "root element is <" + std::string(root.name()) + ">, expected <behavior>");
    }

    Skill skill;
    skill.name = name;
    ReadBehaviorAttributes(root, &skill);
    for (pugi::xml_node n : root.children()) {
      if (IsText(n)) CheckBlank(n, "<behavior>");
      if (n.type() != pugi::node_element) continue;
      if (std::string_view(n.name()) != "slot") UnknownElement(n, "behavior");
      skill.keyframes.push_back(ReadSlot(n));
    }
    if (skill.keyframes.empty()) Fail(Line(root), "behavior has no slots");
    return skill;
  }

 private:
  [[noreturn]] void Fail(int line, const std::string& what) const {
    throw InputError(source_, line, what);
  }

  int LineAt(size_t offset) const {
    return static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) -
                            newlines_.begin()) +
           1;
  }

  int Line(pugi::xml_node n) const {
    const ptrdiff_t offset = n.offset_debug();
    if (offset < 0) return 0;
    return LineAt(static_cast<size_t>(offset));
  }

  // line of an attribute: scans the element's start tag (pugixml keeps no attribute offsets)
  int Line(pugi::xml_node n, pugi::xml_attribute attr) const {
    const ptrdiff_t start = n.offset_debug();
    if (start < 0) return 0;
    // which occurrence of this name (duplicates are reported at the second one)
    int occurrence = 0;
    for (pugi::xml_attribute a = n.first_attribute(); a && a != attr; a = a.next_attribute()) {
      occurrence += std::string_view(a.name()) == attr.name();
    }
    const std::string_view t = text_;
    size_t p = static_cast<size_t>(start);
    auto is_space = [](char c) { return kWhitespace.find(c) != std::string_view::npos; };
    while (p < t.size() && !is_space(t[p]) && t[p] != '/' && t[p] != '>') ++p;
    while (true) {
      while (p < t.size() && is_space(t[p])) ++p;
      if (p >= t.size() || t[p] == '/' || t[p] == '>') break;
      const size_t name_start = p;
      while (p < t.size() && !is_space(t[p]) && t[p] != '=') ++p;
      const std::string_view attr_name = t.substr(name_start, p - name_start);
      while (p < t.size() && is_space(t[p])) ++p;
      if (p >= t.size() || t[p] != '=') break;
      ++p;
      while (p < t.size() && is_space(t[p])) ++p;
      if (p >= t.size() || (t[p] != '"' && t[p] != '\'')) break;
      const size_t close = t.find(t[p], p + 1);
      if (close == std::string_view::npos) break;
      p = close + 1;
      if (attr_name == attr.name() && occurrence-- == 0) return LineAt(name_start);
    }
    return Line(n);
  }

  static bool IsText(pugi::xml_node n) {
    return n.type() == pugi::node_pcdata || n.type() == pugi::node_cdata;
  }

  void CheckBlank(pugi::xml_node n, const std::string& where) const {
    if (!Trim(n.value()).empty()) Fail(Line(n), "unexpected text in " + where);
  }

  [[noreturn]] void UnknownElement(pugi::xml_node n, const std::string& parent) const {
    Fail(Line(n), "unknown element <" + std::string(n.name()) + "> in <" + parent + ">");
  }

  // rejects duplicate attributes and those not in `known` (nor prefixed, if allowed)
  void CheckAttributes(pugi::xml_node n, std::initializer_list<std::string_view> known,
                       bool allow_meta_prefix) const {
    std::set<std::string_view> seen;
    for (pugi::xml_attribute a : n.attributes()) {
      const std::string_view an = a.name();
      if (!seen.insert(an).second) {
        Fail(Line(n, a), "duplicate attribute " + Quote(an) + " on <" + n.name() + ">");
      }
      const bool ok = std::find(known.begin(), known.end(), an) != known.end() ||
                      (allow_meta_prefix && an.starts_with(kFcpMetaPrefix));
      if (!ok) Fail(Line(n, a), "unknown attribute " + Quote(an) + " on <" + n.name() + ">");
    }
  }

  void ReadBehaviorAttributes(pugi::xml_node root, Skill* skill) const {
    CheckAttributes(root, {kMetaDescription, kMetaAutoHead}, true);
    const std::string_view prefix = kFcpMetaPrefix;
    for (pugi::xml_attribute a : root.attributes()) {
      const std::string_view an = a.name();
      std::string key;
      if (an == kMetaAutoHead) {
        const std::string_view v = a.value();
        if (v != "0" && v != "1") {
          Fail(Line(root, a), "auto_head must be \"0\" or \"1\" (got " + Quote(v) + ")");
        }
        key = kMetaAutoHead;
      } else if (an == kMetaDescription) {
        key = kMetaDescription;
      } else {
        const auto decoded = DecodeKey(an.substr(prefix.size()));
        if (!decoded) Fail(Line(root, a), "bad metadata attribute name " + Quote(an));
        key = *decoded;
      }
      if (!skill->metadata.try_emplace(key, a.value()).second) {
        Fail(Line(root, a), "metadata key " + Quote(key) + " given twice");
      }
    }
  }

  Keyframe ReadSlot(pugi::xml_node slot) const {
    CheckAttributes(slot, {"delta"}, false);
    const pugi::xml_attribute delta = slot.attribute("delta");
    if (!delta) Fail(Line(slot), "<slot> has no delta attribute");
    Keyframe k;
    if (ParseNumber(delta.value(), &k.hold) != NumberStatus::kOk || k.hold <= 0) {
      Fail(Line(slot, delta), "slot delta must be a number > 0 (got " + Quote(delta.value()) + ")");
    }
    for (pugi::xml_node n : slot.children()) {
      if (IsText(n)) CheckBlank(n, "<slot>");
      if (n.type() != pugi::node_element) continue;
      if (std::string_view(n.name()) != "move") UnknownElement(n, "slot");
      ReadMove(n, &k);
    }
    return k;
  }

  void ReadMove(pugi::xml_node move, Keyframe* k) const {
    CheckAttributes(move, {"id", "angle"}, false);
    for (pugi::xml_node n : move.children()) {
      if (IsText(n)) CheckBlank(n, "<move>");
      if (n.type() == pugi::node_element) UnknownElement(n, "move");
    }
    const pugi::xml_attribute id = move.attribute("id");
    const pugi::xml_attribute angle = move.attribute("angle");
    if (!id) Fail(Line(move), "<move> has no id attribute");
    if (!angle) Fail(Line(move), "<move> has no angle attribute");

    std::string_view id_text = Trim(id.value());
    if (id_text.size() > 1 && id_text[0] == '+' && id_text[1] != '-') id_text.remove_prefix(1);
    long long index = -1;
    const auto r = std::from_chars(id_text.data(), id_text.data() + id_text.size(), index);
    const bool integer = !id_text.empty() && r.ptr == id_text.data() + id_text.size();
    if (!integer) {
      Fail(Line(move, id), "joint index " + Quote(id.value()) + " is not an integer");
    }
    if (r.ec != std::errc() || index < 0 || index >= kMaxJoints) {
      Fail(Line(move, id), "unknown joint index " + std::string(id_text));
    }
    const int joint = JointFromFcpIndex(static_cast<int>(index));
    const std::string joint_desc =
        "joint " + std::string(EffectorName(joint)) + " (id " + std::to_string(index) + ")";
    if (k->joints[joint].mode != TargetMode::kNone) {
      Fail(Line(move, id), "joint index " + std::to_string(index) + " appears twice in one slot");
    }

    double fcp = 0;
    switch (ParseNumber(angle.value(), &fcp)) {
      case NumberStatus::kNotANumber:
        Fail(Line(move, angle),
             "angle " + Quote(angle.value()) + " of " + joint_desc + " is not a number");
      case NumberStatus::kNotFinite:
        Fail(Line(move, angle),
             "angle " + Quote(angle.value()) + " of " + joint_desc + " is not a finite number");
      case NumberStatus::kOk:
        break;
    }
    const double sign = FcpSign(joint);
    double deg = sign * fcp;
    if (deg == 0) deg = 0;  // no -0 from the sign flip

    static const NaoDescription kNao = MakeNao(4);
    const JointSpec& spec = kNao.joints[joint];
    if (OutsideRange(spec, deg)) {
      // the server's hinge stops (and FCP's joint limits) hold the joint at the range's end
      const double used = ClampToRange(spec, deg);
      // the range as written in the file's convention, and ksobi's if that differs
      const double lo = sign > 0 ? spec.min_deg : -spec.max_deg;
      const double hi = sign > 0 ? spec.max_deg : -spec.min_deg;
      std::string what = "angle " + FormatNumber(fcp) + " of " + joint_desc +
                         " outside its range " + FormatNumber(lo) + " .. " + FormatNumber(hi);
      if (sign < 0) {
        what += " (ksobi convention: " + FormatNumber(deg) + " outside " +
                FormatNumber(spec.min_deg) + " .. " + FormatNumber(spec.max_deg) + ")";
      }
      range_.Clamped(source_, Line(move, angle), what, FormatNumber(sign * used));
      deg = used;
    }
    k->Set(joint, deg);
  }

  const std::string& text_;
  const std::string& source_;
  const RangePolicy& range_;
  std::vector<size_t> newlines_;
};

}  // namespace

int FcpIndex(int joint) {
  KSOBI_CHECK(joint >= 0 && joint < kMaxJoints);
  for (int i = 0; i < kMaxJoints; ++i) {
    if (kFcpToJoint[i] == joint) return i;
  }
  KSOBI_CHECK(false);
  return -1;
}

int JointFromFcpIndex(int index) {
  KSOBI_CHECK(index >= 0 && index < kMaxJoints);
  return kFcpToJoint[index];
}

double FcpSign(int joint) {
  switch (joint) {
    case robot::kRle2:
    case robot::kRle6:
    case robot::kRae2:
    case robot::kLae3:
    case robot::kLae4:
      return -1.0;
    default:
      return 1.0;
  }
}

Skill ParseFcpXml(const std::string& text, const std::string& source, const std::string& name,
                  const RangePolicy& range) {
  return Parser(text, source, range).Parse(name);
}

Skill ReadFcpXml(const std::string& path, const RangePolicy& range) {
  return ParseFcpXml(ReadFile(path), path, std::filesystem::path(path).stem().string(), range);
}

std::string WriteFcpXml(const Skill& s) {
  const std::string source = s.name.empty() ? "skill" : s.name;
  if (s.keyframes.empty()) {
    throw InputError(source, 0, "a slot behavior needs at least one keyframe");
  }
  for (size_t i = 0; i < s.keyframes.size(); ++i) {
    const Keyframe& k = s.keyframes[i];
    const std::string where = "keyframe " + std::to_string(i);
    if (!std::isfinite(k.hold) || k.hold <= 0) {
      throw InputError(source, 0, where + ": hold must be a finite number > 0");
    }
    for (int j = 0; j < kMaxJoints; ++j) {
      if (k.joints[j].mode != TargetMode::kNone && !std::isfinite(k.joints[j].angle)) {
        throw InputError(
            source, 0, where + ", joint " + std::string(EffectorName(j)) + ": angle is not finite");
      }
    }
  }
  std::string auto_head = "1";
  if (auto it = s.metadata.find(kMetaAutoHead); it != s.metadata.end()) auto_head = it->second;
  if (auto_head != "0" && auto_head != "1") {
    throw InputError(source, 0, "auto_head must be \"0\" or \"1\" (got " + Quote(auto_head) + ")");
  }

  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "utf-8";
  pugi::xml_node behavior = doc.append_child("behavior");
  if (auto it = s.metadata.find(kMetaDescription); it != s.metadata.end()) {
    behavior.append_attribute(kMetaDescription) = it->second.c_str();
  }
  behavior.append_attribute(kMetaAutoHead) = auto_head.c_str();
  for (const auto& [key, value] : s.metadata) {
    if (key == kMetaDescription || key == kMetaAutoHead) continue;
    behavior.append_attribute(EncodeKey(key).c_str()) = value.c_str();
  }

  const JointArray<double> zero{};
  const std::vector<JointArray<double>> targets = AccumulatedTargets(s, zero);
  for (size_t i = 0; i < s.keyframes.size(); ++i) {
    const Keyframe& k = s.keyframes[i];
    pugi::xml_node slot = behavior.append_child("slot");
    slot.append_attribute("delta") = FormatNumber(k.hold).c_str();
    for (int index = 0; index < kMaxJoints; ++index) {
      const int j = JointFromFcpIndex(index);
      if (k.joints[j].mode == TargetMode::kNone) continue;
      pugi::xml_node move = slot.append_child("move");
      move.append_attribute("id") = index;
      move.append_attribute("angle") = FormatNumber(FcpSign(j) * targets[i][j]).c_str();
    }
  }
  std::ostringstream out;
  doc.save(out, "    ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

}  // namespace ksobi::skill
