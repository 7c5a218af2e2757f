#pragma once
// Size checks at the entry points of models/core, as Pinocchio's PINOCCHIO_CHECK_ARGUMENT_SIZE: a
// wrong-size argument is an InvalidInputError naming the function, the argument, the size given and
// the size expected, instead of an Eigen assertion (or memory read out of bounds in a Release build).
#include <initializer_list>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mechsim/core/error.hpp"
#include "mechsim/core/kinematic_tree.hpp"

namespace mechsim::core {

[[noreturn]] void throwSizeError(const char* function, const char* argument, Eigen::Index given, Eigen::Index expected);

inline void checkSize(const char* function, const char* argument, Eigen::Index given, Eigen::Index expected) {
  if (given != expected) throwSizeError(function, argument, given, expected);
}

// `data` was made for a tree with the bodies and coordinates of `model` (TreeData(model)).
void checkTreeData(const char* function, const KinematicTree& model, const TreeData& data);
// The arguments of a tree algorithm: data made for `model`, q of nq entries, each named vector of nv
// entries (v, a, τ) and, when given, one external force per body.
void checkTreeArguments(const char* function, const KinematicTree& model, const TreeData& data,
                        const Eigen::VectorXd& q,
                        std::initializer_list<std::pair<const char*, const Eigen::VectorXd*>> velocityVectors,
                        const std::vector<Vector6d>* fext = nullptr);
// 0 ≤ body < model.bodyCount().
void checkBodyIndex(const char* function, const KinematicTree& model, int body);

}  // namespace mechsim::core
