#include "ksobi/sampling/observation.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/format.h"

namespace ksobi::sampling {

ObservationSource::~ObservationSource() = default;

void FootData(const robot::NaoDescription& nao, const sim::Perception& p, double force[2],
              double height[2]) {
  // forward kinematics: every body's pose relative to the construction pose, parents first
  const int nb = static_cast<int>(nao.bodies.size());
  std::vector<Eigen::Isometry3d> pose(nb, Eigen::Isometry3d::Identity());
  std::vector<int> joint_of(nb, -1);
  for (int j = 0; j < nao.num_joints(); ++j) joint_of[nao.joints[j].child] = j;
  for (int b = 0; b < nb; ++b) {
    Eigen::Isometry3d t =
        nao.bodies[b].parent < 0 ? Eigen::Isometry3d::Identity() : pose[nao.bodies[b].parent];
    if (const int j = joint_of[b]; j >= 0) {
      const robot::JointSpec& js = nao.joints[j];
      const double angle = DegToRad(p.joint_deg[js.id]);
      t = t * Eigen::Translation3d(js.anchor) * Eigen::AngleAxisd(angle, js.axis) *
          Eigen::Translation3d(-js.anchor);
    }
    pose[b] = t;
  }
  const char* names[2] = {"lfoot", "rfoot"};
  const int sensors[2] = {sim::kLeftFoot, sim::kRightFoot};
  for (int side = 0; side < 2; ++side) {
    const int b = nao.FindBody(names[side]);
    const Vec3 centre = p.torso_pos + p.torso_rot * (pose[b] * nao.bodies[b].pos);
    height[side] = centre.z();
    const sim::ForceResistance& f = p.frp[sensors[side]];
    force[side] = f.contact ? (p.torso_rot * (pose[b].linear() * f.force)).z() : 0.0;
  }
}

void ObservationFromPerception(const robot::NaoDescription& nao, const sim::Perception& p,
                               double t0, Observation* out) {
  out->time = p.time - t0;
  out->num_joints = p.num_joints;
  out->angles = p.joint_deg;
  out->has_feet = true;
  FootData(nao, p, out->foot_force, out->foot_height);
  out->has_pose = true;
  out->torso_dx = p.torso_pos.x() - p.ball_pos.x();
  out->torso_dy = p.torso_pos.y() - p.ball_pos.y();
  out->heading_deg = sim::Heading(p.torso_rot);
}

// ---------------------------------------------------------------------------------------
// live teacher

LiveTeacher::LiveTeacher(sim::Simulator& world, int robot, const robot::NaoDescription& nao,
                         const skill::Skill& skill, double dx, double dy, double yaw_deg,
                         double settle, skill::ExecutorKind executor)
    : world_(&world),
      robot_(robot),
      nao_(&nao),
      skill_(skill),
      episode_(world, robot, nao, &skill_, executor, skill::Handover::kFresh) {
  if (const std::string e = skill::Validate(skill_, nao); !e.empty())
    throw InputError("skill " + skill_.name, 0, e);
  skill::BeginAtCentreSpot(world, episode_, dx, dy, yaw_deg, settle);
  t0_ = world.time();
}

LiveTeacher::LiveTeacher(sim::Simulator& world, int robot, const robot::NaoDescription& nao,
                         const skill::Skill& skill, double dx, double dy, double yaw_deg,
                         double settle, bool slot)
    : LiveTeacher(world, robot, nao, skill, dx, dy, yaw_deg, settle, skill::ExecutorKindOf(slot)) {}

bool LiveTeacher::Next(Observation* out) {
  if (faulted_ || episode_.done()) return false;
  ObservationFromPerception(*nao_, world_->perception(robot_), t0_, out);
  episode_.Cycle();
  faulted_ = world_->fault().active;
  return true;
}

// ---------------------------------------------------------------------------------------
// recording

namespace {

std::string Trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(Trim(std::string_view(line).substr(
        start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

RecordingSource::RecordingSource(const std::string& path, int num_joints) : source_(path) {
  ParseText(ReadFile(path, "the recording"), num_joints);
}

RecordingSource RecordingSource::Parse(const std::string& text, const std::string& source,
                                       int num_joints) {
  RecordingSource r;
  r.source_ = source;
  r.ParseText(text, num_joints);
  return r;
}

void RecordingSource::ParseText(const std::string& text, int num_joints) {
  const std::string& src = source_;
  // lines, numbered from 1, blank ones skipped
  std::vector<std::pair<int, std::string>> lines;
  {
    std::istringstream is(text);
    std::string line;
    for (int n = 1; std::getline(is, line); ++n) {
      if (!Trim(line).empty()) lines.emplace_back(n, line);
    }
  }
  if (lines.empty()) throw InputError(src, 0, "empty file (expected a header row and data rows)");

  // header
  const int header_line = lines[0].first;
  const std::vector<std::string> header = SplitFields(lines[0].second);
  int time_col = -1;
  robot::JointArray<int> joint_col;
  joint_col.fill(-1);
  int foot_col[4] = {-1, -1, -1, -1};  // lf_force, rf_force, lf_height, rf_height
  const char* foot_names[4] = {"lf_force", "rf_force", "lf_height", "rf_height"};
  for (int c = 0; c < static_cast<int>(header.size()); ++c) {
    const std::string& h = header[c];
    if (h == "time") {
      if (time_col >= 0)
        throw InputError(src, header_line,
                         "two time columns (" + std::to_string(time_col + 1) + " and " +
                             std::to_string(c + 1) + ")");
      time_col = c;
      continue;
    }
    for (int f = 0; f < 4; ++f) {
      if (h == foot_names[f]) foot_col[f] = c;
    }
    const std::optional<int> j = robot::JointFromName(h);
    if (!j || *j >= num_joints) continue;
    if (joint_col[*j] >= 0) {
      throw InputError(src, header_line,
                       "columns \"" + header[joint_col[*j]] + "\" and \"" + h +
                           "\" both name joint " + std::string(robot::EffectorName(*j)));
    }
    joint_col[*j] = c;
  }
  if (time_col < 0)
    throw InputError(src, header_line, "no time column (a column named \"time\" is required)");
  std::string missing;
  for (int j = 0; j < num_joints; ++j) {
    if (joint_col[j] >= 0) continue;
    if (!missing.empty()) missing += ", ";
    missing +=
        std::string(robot::PerceptorName(j)) + " (" + std::string(robot::EffectorName(j)) + ")";
  }
  if (!missing.empty()) throw InputError(src, header_line, "missing joint columns: " + missing);
  const int num_feet_cols =
      (foot_col[0] >= 0) + (foot_col[1] >= 0) + (foot_col[2] >= 0) + (foot_col[3] >= 0);
  if (num_feet_cols != 0 && num_feet_cols != 4) {
    std::string m;
    for (int f = 0; f < 4; ++f) {
      if (foot_col[f] < 0) m += (m.empty() ? "" : ", ") + std::string(foot_names[f]);
    }
    throw InputError(src, header_line, "foot columns come all four together; missing " + m);
  }
  const bool has_feet = num_feet_cols == 4;
  if (lines.size() < 2) throw InputError(src, header_line, "no data rows after the header");

  // rows
  std::vector<int> row_line;
  for (size_t i = 1; i < lines.size(); ++i) {
    const int ln = lines[i].first;
    const std::vector<std::string> fields = SplitFields(lines[i].second);
    if (fields.size() != header.size()) {
      throw InputError(
          src, ln,
          std::to_string(fields.size()) + " fields, expected " + std::to_string(header.size()));
    }
    auto number = [&](int c) {
      const std::string& s = fields[c];
      double v = 0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) {
        throw InputError(src, ln, "column " + header[c] + ": \"" + s + "\" is not a finite number");
      }
      return v;
    };
    Observation o;
    o.num_joints = num_joints;
    o.time = number(time_col);
    for (int j = 0; j < num_joints; ++j) o.angles[j] = number(joint_col[j]);
    if (has_feet) {
      o.has_feet = true;
      for (int side = 0; side < 2; ++side) {
        o.foot_force[side] = number(foot_col[side]);
        o.foot_height[side] = number(foot_col[2 + side]);
      }
    }
    if (!rows_.empty() && !(o.time > rows_.back().time)) {
      throw InputError(src, ln,
                       "time " + ShortestDouble(o.time) + " is not after the previous row's " +
                           ShortestDouble(rows_.back().time));
    }
    rows_.push_back(o);
    row_line.push_back(ln);
  }

  // gaps: a step above 1.5 x the median step
  if (rows_.size() >= 2) {
    std::vector<double> steps;
    for (size_t i = 1; i < rows_.size(); ++i) steps.push_back(rows_[i].time - rows_[i - 1].time);
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    auto g = [](double v) {
      std::ostringstream os;
      os.precision(6);
      os << v;
      return os.str();
    };
    for (size_t i = 0; i < steps.size(); ++i) {
      if (steps[i] > 1.5 * median) {
        throw InputError(src, row_line[i + 1],
                         "gap: time step " + g(steps[i]) +
                             " s is more than 1.5 x the median step " + g(median) + " s");
      }
    }
  }
  const double first = rows_.front().time;
  for (Observation& o : rows_) o.time -= first;
}

bool RecordingSource::Next(Observation* out) {
  if (next_ >= rows_.size()) return false;
  *out = rows_[next_++];
  return true;
}

// ---------------------------------------------------------------------------------------
// self-observation

SelfObservation::SelfObservation(sim::Simulator& world, int robot, Controller controller)
    : world_(&world), robot_(robot), controller_(std::move(controller)), t0_(world.time()) {}

bool SelfObservation::Next(Observation* out) {
  if (over_) return false;
  const sim::Perception& p = world_->perception(robot_);
  robot::JointArray<double> cmd{};
  if (!controller_(p, &cmd)) {
    over_ = true;
    return false;
  }
  ObservationFromPerception(world_->description(robot_), p, t0_, out);
  for (int j = 0; j < world_->num_joints(robot_); ++j) world_->SetJointVelocity(robot_, j, cmd[j]);
  world_->Step();
  over_ = world_->fault().active;
  return true;
}

}  // namespace ksobi::sampling
