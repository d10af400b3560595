// The exercise kinds, one factory per file of this folder.
#pragma once

#include <memory>
#include <vector>

#include "rot/exercise/exercise.hpp"

namespace rot::exercise {

// Lesson 1: frames and rotation matrices
std::unique_ptr<Kind> makeFrameMatrix();
std::unique_ptr<Kind> makeChangeOfFrame();
std::unique_ptr<Kind> makeInverseRotation();
std::unique_ptr<Kind> makeIdentifyElementary();
std::unique_ptr<Kind> makeIsRotation();
std::unique_ptr<Kind> makeCosineEntry();
// Lesson 2: Euler angles
std::unique_ptr<Kind> makeEulerToMatrix();
std::unique_ptr<Kind> makeMatrixToEuler();
std::unique_ptr<Kind> makeGimbalLock();
std::unique_ptr<Kind> makeWhichSequence();
std::unique_ptr<Kind> makeIntrinsicToExtrinsic();
std::unique_ptr<Kind> makeAxisAfterSequence();
std::unique_ptr<Kind> makeEulerProductOrder();
// Rodrigues (for the later lessons)
std::unique_ptr<Kind> makeAxisAngleFromMatrix();
// Quaternions (for the later lessons)
std::unique_ptr<Kind> makeQuatFromAxisAngle();
std::unique_ptr<Kind> makeComposeQuaternions();

inline std::vector<std::unique_ptr<Kind>> makeAllKinds() {
  std::vector<std::unique_ptr<Kind>> k;
  k.push_back(makeFrameMatrix());
  k.push_back(makeChangeOfFrame());
  k.push_back(makeInverseRotation());
  k.push_back(makeIdentifyElementary());
  k.push_back(makeIsRotation());
  k.push_back(makeCosineEntry());
  k.push_back(makeEulerToMatrix());
  k.push_back(makeMatrixToEuler());
  k.push_back(makeGimbalLock());
  k.push_back(makeWhichSequence());
  k.push_back(makeIntrinsicToExtrinsic());
  k.push_back(makeAxisAfterSequence());
  k.push_back(makeEulerProductOrder());
  k.push_back(makeAxisAngleFromMatrix());
  k.push_back(makeQuatFromAxisAngle());
  k.push_back(makeComposeQuaternions());
  return k;
}

}  // namespace rot::exercise
