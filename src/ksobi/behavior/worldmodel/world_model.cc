#include "ksobi/behavior/worldmodel/world_model.h"

#include <algorithm>
#include <cmath>

#include "ksobi/common/error.h"
#include "ksobi/sim/vision.h"

namespace ksobi::behavior {

namespace {

constexpr double kGravityNorm = 9.81;
constexpr double kRestAccTolerance = 0.7;    // m/s^2: |acc| this near g counts as near rest
constexpr double kCalibrationSigma = 0.005;  // m, the camera's fixed error (per axis, bound)
// rad, the angular noise of an observation (the larger of azimuth / elevation, 5.3)
constexpr double kAngleSigma = DegToRad(0.148);

// the torso's heading (rad): its forward axis (+y) in the field plane, as sim::Heading
double HeadingOf(const Quat& q) {
  const Vec3 fwd = q * Vec3::UnitY();
  return std::atan2(fwd.y(), fwd.x());
}

Quat Yaw(double rad) { return Quat(Eigen::AngleAxisd(rad, Vec3::UnitZ())); }

// 1 sigma of one observation at distance d (m): calibration plus angles and distance noise
double ObservationSigma(double d) {
  return std::hypot(kCalibrationSigma, std::max(kAngleSigma, 0.000965) * d);
}

bool Usable(const Polar& p) {
  return std::isfinite(p.distance) && std::isfinite(p.azimuth_deg) &&
         std::isfinite(p.elevation_deg) && p.distance > 0 && std::abs(p.azimuth_deg) <= 180 &&
         std::abs(p.elevation_deg) <= 90;
}

}  // namespace

WorldModel::WorldModel(const robot::NaoDescription& robot, const WorldModelConfig& config)
    : config_(config), km_(robot) {
  head_body_ = km_.FindBody("head");
  if (head_body_ < 0) throw InputError("world model: the robot has no head body");
  Reset();
}

void WorldModel::Reset() {
  started_ = false;
  oriented_ = false;
  time_ = 0;
  self_ = SelfEstimate{};
  last_fix_pos_.setZero();
  ball_ = BallEstimate{};
  ball_cov_ = Eigen::Matrix4d::Identity() * 1e6;
  players_.clear();
  fixes_missed_ = 0;
  head_ = kinematics::Pose{};
}

void WorldModel::SetPose(const Pose2& pose, double sigma_m) {
  // keeps the tilt, replaces the heading
  const Quat tilt = Yaw(-HeadingOf(self_.torso_rot)) * self_.torso_rot;
  self_.torso_rot = (Yaw(pose.heading) * tilt).normalized();
  self_.torso_pos.x() = pose.x;
  self_.torso_pos.y() = pose.y;
  self_.sigma_m = sigma_m;
  self_.sigma_heading_rad = DegToRad(2.0);
  self_.velocity.setZero();
  self_.localized = true;
  last_fix_pos_ = Vec2(pose.x, pose.y);
  RefreshPose();
}

void WorldModel::Update(const sim::Perception& p) {
  if (started_ && p.time < time_) Reset();  // the world went back (a reset)
  const double dt = started_ ? p.time - time_ : 0.0;
  started_ = true;
  time_ = p.time;
  Predict(p, dt);
  if (p.has_vision) {
    kinematics::ForwardKinematics(km_, p.joint_deg, &poses_);
    head_ = poses_.body[head_body_];
    Localize(p.vision);
    if (self_.localized) {
      SeeBall(p.vision);
      SeePlayers(p.vision);
    }
  }
  RefreshPose();
}

void WorldModel::Predict(const sim::Perception& p, double dt) {
  Quat& q = self_.torso_rot;
  const Vec3& acc = p.acc;
  const bool at_rest =
      std::isfinite(acc.norm()) && std::abs(acc.norm() - kGravityNorm) < kRestAccTolerance;
  if (!oriented_) {
    // the tilt from gravity; the heading is unknown until a fix
    if (at_rest) q = Quat::FromTwoVectors(acc.normalized(), Vec3::UnitZ());
    oriented_ = true;
  } else if (dt > 0) {
    // the gyro: the torso's turn over the cycle, in its own frame
    const Vec3 w = p.gyro.unaryExpr([](double d) { return DegToRad(d); });
    const double angle = w.norm() * dt;
    if (std::isfinite(angle) && angle > 1e-12)
      q = (q * Quat(Eigen::AngleAxisd(angle, w.normalized()))).normalized();
    if (at_rest && config_.tilt_gain > 0) {
      // gravity as measured, in the field frame, pulled toward up
      const Quat corr = Quat::FromTwoVectors(q * acc.normalized(), Vec3::UnitZ());
      q = (Quat::Identity().slerp(config_.tilt_gain, corr) * q).normalized();
    }
  }
  if (dt <= 0) return;
  // the place: carried at the fixes' velocity, less sure with time
  if (self_.localized) {
    self_.torso_pos.head<2>() += self_.velocity * dt;
    self_.sigma_m += config_.self_drift_mps * dt;
    self_.sigma_heading_rad =
        std::min(kPi, self_.sigma_heading_rad + config_.heading_drift_radps * dt);
  }
  // the ball rolls and slows
  if (ball_.known) {
    const double e = std::exp(-dt / config_.ball_decay_s);
    const double g = config_.ball_decay_s * (1 - e);
    Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
    F(0, 2) = F(1, 3) = g;
    F(2, 2) = F(3, 3) = e;
    ball_.pos += g * ball_.vel;
    ball_.vel *= e;
    const double qa = config_.ball_accel_noise * config_.ball_accel_noise;
    Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
    for (int k = 0; k < 2; ++k) {
      Q(k, k) = qa * dt * dt * dt / 3;
      Q(k, k + 2) = Q(k + 2, k) = qa * dt * dt / 2;
      Q(k + 2, k + 2) = qa * dt;
    }
    ball_cov_ = F * ball_cov_ * F.transpose() + Q;
    ball_.sigma_m = std::sqrt(std::max(ball_cov_(0, 0), ball_cov_(1, 1)));
  }
  // players seen long ago are forgotten
  std::erase_if(players_, [&](const PlayerEstimate& e) {
    return time_ - e.last_seen_time > config_.player_forget_s;
  });
}

void WorldModel::Localize(const sim::Vision& v) {
  // each usable landmark: its field place w and its place v relative to the torso centre in
  // the torso frame turned by the current tilt only (heading 0): w = Yaw(h) v + torso
  const Quat& q = self_.torso_rot;
  const double h0 = HeadingOf(q);
  const Quat tilt = Yaw(-h0) * q;
  struct Obs {
    Vec3 w, v;
    double d, a;  // distance, weight
  };
  Obs obs[8];
  int n = 0;
  for (const SeenObject& o : v.landmarks) {
    const sim::Landmark* l = sim::FindLandmark(o.name);
    if (!l || !Usable(o.pol) || n >= 8) continue;
    bool dup = false;
    for (int i = 0; i < n; ++i) dup = dup || obs[i].w == l->pos;
    if (dup) continue;
    const double s = ObservationSigma(o.pol.distance);
    obs[n++] = {l->pos, tilt * (head_ * sim::FromPolar(o.pol)), o.pol.distance, 1 / (s * s)};
  }
  double heading = h0, sigma_h = self_.sigma_heading_rad, sigma_p = 0;
  Vec3 pos = Vec3::Zero();
  if (n >= 2) {
    double sa = 0;
    Vec3 wm = Vec3::Zero(), vm = Vec3::Zero();
    for (int i = 0; i < n; ++i) {
      sa += obs[i].a;
      wm += obs[i].a * obs[i].w;
      vm += obs[i].a * obs[i].v;
    }
    wm /= sa;
    vm /= sa;
    double dot = 0, cross = 0, spread = 0;
    for (int i = 0; i < n; ++i) {
      const Vec2 vv = (obs[i].v - vm).head<2>(), ww = (obs[i].w - wm).head<2>();
      dot += obs[i].a * vv.dot(ww);
      cross += obs[i].a * (vv.x() * ww.y() - vv.y() * ww.x());
      spread += obs[i].a * vv.squaredNorm();
    }
    spread /= sa;
    if (spread < 0.25 || !std::isfinite(dot + cross)) {
      ++fixes_missed_;  // the landmarks (nearly) in one place: no heading from them
      return;
    }
    heading = std::atan2(cross, dot);
    pos = wm - Yaw(heading) * vm;
    // the fit's residuals reject garbled sets
    for (int i = 0; i < n; ++i) {
      const double r = (obs[i].w - (Yaw(heading) * obs[i].v + pos)).norm();
      if (r > config_.max_residual_m + config_.max_residual_frac * obs[i].d) {
        ++fixes_missed_;
        return;
      }
    }
    const double s_obs = std::sqrt(1 / sa) * std::sqrt(static_cast<double>(n));  // rms sigma
    sigma_h = s_obs / std::sqrt(spread * (n - 1));
    sigma_p = std::hypot(s_obs / std::sqrt(static_cast<double>(n)), vm.head<2>().norm() * sigma_h);
  } else if (n == 1 && self_.localized && self_.sigma_heading_rad < DegToRad(10)) {
    // one landmark: the place at the carried heading
    pos = obs[0].w - Yaw(h0) * obs[0].v;
    sigma_h = 1e9;  // no heading information
    sigma_p =
        std::hypot(ObservationSigma(obs[0].d), obs[0].v.head<2>().norm() * self_.sigma_heading_rad);
  } else {
    ++fixes_missed_;
    return;
  }
  // a Kalman step for the heading and for the place (each axis alike)
  if (!self_.localized) {
    self_.torso_rot = (Yaw(heading - h0) * q).normalized();
    self_.sigma_heading_rad = sigma_h;
    self_.torso_pos = pos;
    self_.sigma_m = sigma_p;
    self_.velocity.setZero();
    self_.localized = true;
  } else {
    const double vh = self_.sigma_heading_rad * self_.sigma_heading_rad;
    const double kh = vh / (vh + sigma_h * sigma_h);
    const double innov = std::remainder(heading - h0, 2 * kPi);
    self_.torso_rot = (Yaw(kh * innov) * q).normalized();
    self_.sigma_heading_rad = std::sqrt((1 - kh) * vh);
    const double vp = self_.sigma_m * self_.sigma_m;
    const double kp = vp / (vp + sigma_p * sigma_p);
    self_.torso_pos += kp * (pos - self_.torso_pos);
    self_.sigma_m = std::sqrt((1 - kp) * vp);
    const double since = time_ - self_.last_fix_time;
    if (since > 0 && since < 0.5) {
      const Vec2 vel = (self_.torso_pos.head<2>() - last_fix_pos_) / since;
      self_.velocity = 0.7 * self_.velocity + 0.3 * vel;
    } else {
      self_.velocity.setZero();
    }
  }
  self_.last_fix_time = time_;
  self_.landmarks_used = n;
  last_fix_pos_ = self_.torso_pos.head<2>();
}

Vec3 WorldModel::ToField(const Vec3& cam) const {
  return self_.torso_pos + self_.torso_rot * (head_ * cam);
}

void WorldModel::SeeBall(const sim::Vision& v) {
  if (!v.ball || !Usable(*v.ball)) return;
  const Vec3 b = ToField(sim::FromPolar(*v.ball));
  const double d = v.ball->distance;
  const double s = std::hypot(ObservationSigma(d), self_.sigma_m, d * self_.sigma_heading_rad);
  const Vec2 z = b.head<2>();
  ball_.z = b.z();
  ball_.last_seen_time = time_;
  auto restart = [&] {
    ball_.pos = z;
    ball_.vel.setZero();
    ball_cov_.setZero();
    ball_cov_(0, 0) = ball_cov_(1, 1) = s * s;
    ball_cov_(2, 2) = ball_cov_(3, 3) = 4.0;  // (2 m/s)^2: it may be rolling
    ball_.known = true;
  };
  if (!ball_.known) {
    restart();
  } else {
    const Eigen::Matrix2d S = ball_cov_.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() * s * s;
    const Vec2 innov = z - ball_.pos;
    if (innov.dot(S.ldlt().solve(innov)) > 25.0) {
      restart();  // far from where it should be (a kick, a placement): start over there
    } else {
      const Eigen::Matrix<double, 4, 2> K = ball_cov_.leftCols<2>() * S.inverse();
      ball_.pos += K.topRows<2>() * innov;
      ball_.vel += K.bottomRows<2>() * innov;
      ball_cov_ =
          (Eigen::Matrix4d::Identity() - K * Eigen::Matrix<double, 2, 4>::Identity()) * ball_cov_;
      ball_cov_ = 0.5 * (ball_cov_ + ball_cov_.transpose()).eval();
    }
  }
  ball_.sigma_m = std::sqrt(std::max(ball_cov_(0, 0), ball_cov_(1, 1)));
}

void WorldModel::SeePlayers(const sim::Vision& v) {
  for (const SeenPlayer& sp : v.players) {
    if (sp.team == config_.team && sp.id == config_.unum) continue;  // its own arms and feet
    Vec2 sum = Vec2::Zero();
    int k = 0;
    for (const SeenBodyPart& part : sp.parts) {
      if (!Usable(part.pol)) continue;
      sum += ToField(sim::FromPolar(part.pol)).head<2>();
      ++k;
    }
    if (k == 0) continue;
    auto it = std::find_if(players_.begin(), players_.end(), [&](const PlayerEstimate& e) {
      return e.team == sp.team && e.unum == sp.id;
    });
    if (it == players_.end()) {
      players_.push_back({sp.team, sp.id, sp.team == config_.team, Vec2::Zero(), kNever});
      it = players_.end() - 1;
    }
    it->pos = sum / k;
    it->last_seen_time = time_;
  }
}

void WorldModel::RefreshPose() {
  self_.pose = {self_.torso_pos.x(), self_.torso_pos.y(), HeadingOf(self_.torso_rot)};
}

}  // namespace ksobi::behavior
