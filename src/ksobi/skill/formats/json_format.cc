#include "ksobi/skill/formats/json_format.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "ksobi/common/error.h"

namespace ksobi::skill {

namespace {

using nlohmann::json;

int LineOf(const std::string& text, size_t byte) {
  int line = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

double Number(const json& v, const std::string& source, const std::string& field) {
  if (!v.is_number()) throw InputError(source, 0, field + ": expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(source, 0, field + ": not a finite number");
  return d;
}

int Joint(const std::string& name, const std::string& source, const std::string& field) {
  const auto j = robot::JointFromName(name);
  if (!j) throw InputError(source, 0, field + ": unknown joint '" + name + "'");
  return *j;
}

Skill ParseOne(const json& o, const std::string& source, const std::string& where) {
  if (!o.is_object()) throw InputError(source, 0, where + ": expected an object");
  Skill s;
  if (!o.contains("name") || !o["name"].is_string())
    throw InputError(source, 0, where + ".name: missing or not a string");
  s.name = o["name"].get<std::string>();
  if (o.contains("metadata")) {
    if (!o["metadata"].is_object())
      throw InputError(source, 0, where + ".metadata: expected an object");
    for (const auto& [k, v] : o["metadata"].items()) {
      if (!v.is_string())
        throw InputError(source, 0, where + ".metadata." + k + ": expected a string");
      s.metadata[k] = v.get<std::string>();
    }
  }
  if (!o.contains("keyframes") || !o["keyframes"].is_array()) {
    throw InputError(source, 0, where + ".keyframes: missing or not an array");
  }
  const auto nao = robot::MakeNao(4);
  for (size_t i = 0; i < o["keyframes"].size(); ++i) {
    const json& kf = o["keyframes"][i];
    const std::string kw = where + ".keyframes[" + std::to_string(i) + "]";
    if (!kf.is_object()) throw InputError(source, 0, kw + ": expected an object");
    for (const auto& [k, v] : kf.items()) {
      if (k != "hold" && k != "set" && k != "inc" && k != "scale")
        throw InputError(source, 0, kw + ": unknown field '" + k + "'");
    }
    Keyframe key;
    if (!kf.contains("hold")) throw InputError(source, 0, kw + ".hold: missing");
    key.hold = Number(kf["hold"], source, kw + ".hold");
    if (key.hold <= 0) throw InputError(source, 0, kw + ".hold: hold time must be > 0");
    for (const char* part : {"set", "inc", "scale"}) {
      if (!kf.contains(part)) continue;
      const json& m = kf[part];
      const std::string pw = kw + "." + part;
      if (!m.is_object()) throw InputError(source, 0, pw + ": expected an object of joint: value");
      for (const auto& [name, v] : m.items()) {
        const int j = Joint(name, source, pw);
        const double d = Number(v, source, pw + "." + name);
        const std::string p = part;
        if (p == "scale") {
          if (d < 0) throw InputError(source, 0, pw + "." + name + ": scale must be >= 0");
          key.joints[j].scale = d;
        } else if (p == "set") {
          const auto& spec = nao.joints[j];
          if (d < spec.min_deg || d > spec.max_deg) {
            throw InputError(source, 0,
                             pw + "." + name + ": angle " + std::to_string(d) +
                                 " outside the joint range " + std::to_string(spec.min_deg) +
                                 " .. " + std::to_string(spec.max_deg));
          }
          if (key.joints[j].mode == TargetMode::kRelative)
            throw InputError(source, 0, pw + "." + name + ": joint both set and incremented");
          key.joints[j].mode = TargetMode::kAbsolute;
          key.joints[j].angle = d;
        } else {
          if (key.joints[j].mode == TargetMode::kAbsolute)
            throw InputError(source, 0, pw + "." + name + ": joint both set and incremented");
          key.joints[j].mode = TargetMode::kRelative;
          key.joints[j].angle = d;
        }
      }
    }
    s.keyframes.push_back(key);
  }
  return s;
}

json WriteOne(const Skill& s) {
  json o = {{"format", "ksobi-skill"}, {"version", kJsonFormatVersion}, {"name", s.name}};
  o["units"] = {
      {"angle", "deg"}, {"hold", "s"}, {"scale", "share of the joint's drive (1 = full)"}};
  o["metadata"] = json::object();
  for (const auto& [k, v] : s.metadata) o["metadata"][k] = v;
  json frames = json::array();
  for (const auto& k : s.keyframes) {
    json kf = {{"hold", k.hold}};
    json set = json::object(), inc = json::object(), scale = json::object();
    for (int j = 0; j < robot::kMaxJoints; ++j) {
      const auto& t = k.joints[j];
      const std::string name(robot::EffectorName(j));
      if (t.mode == TargetMode::kAbsolute) set[name] = t.angle;
      if (t.mode == TargetMode::kRelative) inc[name] = t.angle;
      if (t.scale) scale[name] = *t.scale;
    }
    if (!set.empty()) kf["set"] = set;
    if (!inc.empty()) kf["inc"] = inc;
    if (!scale.empty()) kf["scale"] = scale;
    frames.push_back(kf);
  }
  o["keyframes"] = frames;
  return o;
}

}  // namespace

std::vector<Skill> ParseSkillJson(const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(source, LineOf(text, e.byte == 0 ? 0 : e.byte - 1),
                     std::string("malformed JSON: ") + e.what());
  }
  if (!doc.is_object()) throw InputError(source, 1, "expected a JSON object");
  if (doc.contains("format") && doc["format"] != "ksobi-skill")
    throw InputError(source, 0, "format: expected \"ksobi-skill\"");
  if (doc.contains("version")) {
    if (!doc["version"].is_number_integer() || doc["version"].get<int>() > kJsonFormatVersion ||
        doc["version"].get<int>() < 1) {
      throw InputError(source, 0,
                       "version: unsupported (this ksobi reads version " +
                           std::to_string(kJsonFormatVersion) + ")");
    }
  }
  std::vector<Skill> out;
  if (doc.contains("skills")) {
    if (!doc["skills"].is_array() || doc["skills"].empty())
      throw InputError(source, 0, "skills: expected a non-empty array");
    for (size_t i = 0; i < doc["skills"].size(); ++i)
      out.push_back(ParseOne(doc["skills"][i], source, "skills[" + std::to_string(i) + "]"));
  } else {
    out.push_back(ParseOne(doc, source, "skill"));
  }
  return out;
}

std::string WriteSkillJson(const std::vector<Skill>& skills) {
  if (skills.size() == 1) return WriteOne(skills[0]).dump(1) + "\n";
  json doc = {
      {"format", "ksobi-skill"}, {"version", kJsonFormatVersion}, {"skills", json::array()}};
  for (const auto& s : skills) {
    json o = WriteOne(s);
    o.erase("format");
    o.erase("version");
    doc["skills"].push_back(o);
  }
  return doc.dump(1) + "\n";
}

}  // namespace ksobi::skill
