#pragma once
// A mechanism's body poses at each of its own samples that its IK accepts (Mechanism::samples; the
// last rejectedSamples() of them are meant to be refused), with the joint state IK gave. A sample
// whose IK or bodyPoses fails, or that gives one pose per body too few or too many, fails the test.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "mechsim/mechanism.hpp"

namespace mechsim::test {

struct PosedSample {
  TaskState task;
  JointState joints;
  std::vector<BodyPose> poses;  // visuals().bodies order
};

inline std::vector<PosedSample> posesAtSamples(Mechanism& m) {
  const std::vector<TaskState> samples = m.samples();
  std::vector<PosedSample> posed;
  for (std::size_t s = 0; s + static_cast<std::size_t>(m.rejectedSamples()) < samples.size(); ++s) {
    PosedSample p{samples[s], {}, {}};
    if (!m.inverseKinematics(p.task, {}, p.joints)) {
      ADD_FAILURE() << "IK refused sample " << s;
      continue;
    }
    if (!m.bodyPoses(p.joints, p.poses) || p.poses.size() != m.visuals().bodies.size()) {
      ADD_FAILURE() << "bodyPoses failed or gave " << p.poses.size() << " poses at sample " << s;
      continue;
    }
    posed.push_back(std::move(p));
  }
  return posed;
}

}  // namespace mechsim::test
