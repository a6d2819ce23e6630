// A hand-made walker for the feet tests: a 9-joint skeleton in cm whose left leg swings about X
// from the hip, its knee bent 0.3 rad, and stands still on frames [kPlantBegin, kPlantEnd); the
// swing crosses zero at the plant's edges at full speed (about 4.5 m/s at the ankle). 30 fps.
// The plant's edges must be swing frames where the swing crosses zero (multiples of 15).
#pragma once

#include <cmath>

#include "mdn/core/motion.hpp"
#include "mdn/core/rotation.hpp"

namespace mdn::test {

constexpr double kPi = 3.14159265358979323846;
constexpr int kFrames = 120, kPlantBegin = 45, kPlantEnd = 75;  // left foot still on [45, 75)

inline Skeleton walker() {
  const std::vector<Channel> rot = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  std::vector<Channel> root = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
  root.insert(root.end(), rot.begin(), rot.end());
  std::vector<Joint> j = {{"Hips", -1, Vec3(0, 0, 0), root},          {"LeftUpLeg", 0, Vec3(10, 0, 0), rot},
                          {"LeftLeg", 1, Vec3(0, -45, 0), rot},       {"LeftFoot", 2, Vec3(0, -45, 0), rot},
                          {"RightUpLeg", 0, Vec3(-10, 0, 0), rot},    {"RightLeg", 4, Vec3(0, -45, 0), rot},
                          {"RightFoot", 5, Vec3(0, -45, 0), rot},     {"Spine", 0, Vec3(0, 10, 0), rot},
                          {"Head", 7, Vec3(0, 50, 0), rot}};
  return Skeleton(j, {EndSite{3, Vec3(0, -5, 12)}, EndSite{6, Vec3(0, -5, 12)}, EndSite{8, Vec3(0, 10, 0)}}, 10.0);  // cm
}

/// The walk, its left foot still on [plant_begin, plant_end): the swing pauses there and goes on
/// from where it stopped (a short span is a running stance between fast swings).
inline Motion walk(int plant_begin = kPlantBegin, int plant_end = kPlantEnd) {
  Motion m(walker(), 30, kFrames);
  for (int f = 0; f < kFrames; ++f) {
    m.translation(f, 0) = Vec3(0, 95, 0);
    const bool planted = f >= plant_begin && f < plant_end;
    const int swing_frame = f < plant_end ? f : f - (plant_end - plant_begin);
    m.rotation(f, 1) = axis_angle_to_quat(Vec3(planted ? 0 : 0.8 * std::sin(kPi * swing_frame / 15.0), 0, 0));
    m.rotation(f, 2) = axis_angle_to_quat(Vec3(0.3, 0, 0));
  }
  return m;
}

}  // namespace mdn::test
