#include "ksobi/sim/self_collision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ksobi::sim {

double BoxOverlap(const Box& a, const Box& b) {
  const Vec3 d = b.center - a.center;
  double least = std::numeric_limits<double>::infinity();
  auto test = [&](Vec3 axis) {
    const double n = axis.norm();
    if (n < 1e-9) return;  // parallel edges: the face axes cover it
    axis /= n;
    double ra = 0, rb = 0;
    for (int i = 0; i < 3; ++i) {
      ra += a.half[i] * std::abs(axis.dot(a.axes.col(i)));
      rb += b.half[i] * std::abs(axis.dot(b.axes.col(i)));
    }
    least = std::min(least, ra + rb - std::abs(axis.dot(d)));
  };
  for (int i = 0; i < 3; ++i) test(a.axes.col(i));
  for (int i = 0; i < 3; ++i) test(b.axes.col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) test(a.axes.col(i).cross(b.axes.col(j)));
  return least;
}

SelfColliders MakeSelfColliders(const robot::NaoDescription& nao) {
  SelfColliders c;
  using robot::JointId;
  const bool toes = nao.type == 4;
  for (int i = 0; i < static_cast<int>(nao.bodies.size()); ++i) {
    const robot::BodySpec& b = nao.bodies[i];
    if (!b.collider || b.shape != robot::Shape::kBox) continue;
    std::vector<int> joints;
    const bool left = b.name[0] == 'l';
    const std::string part = b.name.substr(1);
    if (part == "upperarm" || part == "lowerarm") {
      const int first = left ? robot::kLae1 : robot::kRae1;
      for (int j = 0; j < 4; ++j) joints.push_back(first + j);
    } else if (part == "thigh" || part == "shank" || part == "foot" || part == "toe") {
      const int first = left ? robot::kLle1 : robot::kRle1;
      for (int j = 0; j < 6; ++j) joints.push_back(first + j);
      if (toes) joints.push_back(left ? robot::kLle7 : robot::kRle7);
    }
    c.bodies.push_back(i);
    c.freeze.push_back(joints);
  }
  // the pairs the rsg files exclude: each leg box with the one above it
  auto excluded = [&](const std::string& x, const std::string& y) {
    const std::string a = x.size() > 1 ? x.substr(1) : x, b = y.size() > 1 ? y.substr(1) : y;
    const bool same_side = x[0] == y[0];
    auto is = [&](const char* p, const char* q) {
      return (a == p && b == q) || (a == q && b == p);
    };
    if (x == "torso" || y == "torso") return (x == "torso" ? b : a) == "thigh";
    return same_side && (is("shank", "thigh") || is("foot", "shank") || is("toe", "foot"));
  };
  for (size_t i = 0; i < c.bodies.size(); ++i)
    for (size_t j = i + 1; j < c.bodies.size(); ++j)
      if (!excluded(nao.bodies[c.bodies[i]].name, nao.bodies[c.bodies[j]].name))
        c.pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
  return c;
}

bool SelfCollisionState::Update(const SelfColliders& c, const std::vector<Box>& boxes, long cycle,
                                double tolerance) {
  bool foul = false;
  for (const auto& [i, j] : c.pairs) {
    if (BoxOverlap(boxes[i], boxes[j]) <= tolerance) continue;
    for (const int box : {i, j})
      for (const int joint : c.freeze[box]) {
        if (cycle < immune_until_[joint]) continue;
        frozen_until_[joint] = cycle + kSelfCollisionFrozenCycles;
        immune_until_[joint] = frozen_until_[joint] + kSelfCollisionThawCycles;
        foul = true;
      }
  }
  return foul;
}

}  // namespace ksobi::sim
