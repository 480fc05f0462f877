#pragma once
// The general-chain legs the benchmarks compare with the paper's: the
// paper's leg with its thigh joint 0.02 m ahead of the roll axis and its
// foot 0.03 m forward of the calf's axis, the reference posture at the
// paper gait's start pose (numerical inverse kinematics). Its axes are
// still x, y, y with unrotated joint origins, as in the quadruped URDFs of
// data/robots/; the tilted variant turns the thigh joint's frame and the
// knee's axis a little, so that every turn is a full matrix.

#include "vic/leg_model.h"

namespace vic::bench {

inline LegModel GeneralChainPaperLeg() {
  LegModel leg = PaperLeg();
  leg.joint[1].origin_xyz_m.x() = 0.02;
  leg.foot_m.x() = 0.03;
  leg.reference_posture_rad = Vector3d(0.0, -0.68, 1.67);
  UpdateChainShape(&leg);
  return leg;
}

inline LegModel TiltedChainPaperLeg() {
  LegModel leg = GeneralChainPaperLeg();
  leg.joint[1].origin_rpy_rad = Vector3d(0.02, 0.0, 0.05);
  leg.joint[2].axis = Vector3d(0.0, 1.0, 0.05).normalized();
  UpdateChainShape(&leg);
  return leg;
}

}  // namespace vic::bench
