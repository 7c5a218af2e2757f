#include "mechsim/core/argument_checks.hpp"

#include <string>

namespace mechsim::core {

void throwSizeError(const char* function, const char* argument, Eigen::Index given, Eigen::Index expected) {
  throw InvalidInputError(std::string(function) + ": " + argument + " has size " + std::to_string(given) +
                          ", expected " + std::to_string(expected));
}

void checkTreeData(const char* function, const KinematicTree& model, const TreeData& data) {
  checkSize(function, "data (bodies)", static_cast<Eigen::Index>(data.R.size()), model.bodyCount());
  checkSize(function, "data (velocity coordinates)", data.tau.size(), model.nv());
}

void checkTreeArguments(const char* function, const KinematicTree& model, const TreeData& data,
                        const Eigen::VectorXd& q,
                        std::initializer_list<std::pair<const char*, const Eigen::VectorXd*>> velocityVectors,
                        const std::vector<Vector6d>* fext) {
  checkTreeData(function, model, data);
  checkSize(function, "q", q.size(), model.nq());
  for (const auto& [name, vector] : velocityVectors) checkSize(function, name, vector->size(), model.nv());
  if (fext) checkSize(function, "fext (one per body)", static_cast<Eigen::Index>(fext->size()), model.bodyCount());
}

void checkBodyIndex(const char* function, const KinematicTree& model, int body) {
  if (body < 0 || body >= model.bodyCount())
    throw InvalidInputError(std::string(function) + ": body index " + std::to_string(body) + " out of range [0, " +
                            std::to_string(model.bodyCount()) + ")");
}

}  // namespace mechsim::core
