// scenarios/rus6_tracking.yaml run by the `mechsim` program: the computed-torque loop
// tracks the thesis trajectory within 1e-4 m and 1e-3 rad over 10 s (the scenario's
// tracking.pose_error outputs, checked against the recorded poses) and keeps the constraints; the
// results are bit-identical on one and on two threads (rus6.md §10 test 23).
// scenarios/rus6_thesis_torques.yaml gives the torques of the model's own inverse dynamics along the
// thesis trajectory, and an end position out of reach fails the run naming the leg.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "mechsim/core/rotations.hpp"
#include "mechsim/test/horizon.hpp"
#include "rus6_test_helpers.hpp"

namespace {

using namespace mechsim::rus6;

struct Csv {
  std::map<std::string, std::size_t> column;  // name without the unit
  std::vector<std::vector<double>> rows;
  std::string text;
  std::vector<double> operator()(const std::string& name) const {
    const auto it = column.find(name);
    EXPECT_NE(it, column.end()) << "no column " << name;
    std::vector<double> values;
    if (it == column.end()) return values;
    for (const auto& r : rows) values.push_back(r[it->second]);
    return values;
  }
};

Csv readCsv(const std::filesystem::path& file) {
  Csv csv;
  std::ifstream in(file);
  std::stringstream all;
  all << in.rdbuf();
  csv.text = all.str();
  std::istringstream lines(csv.text);
  std::string line, cell;
  std::getline(lines, line);
  std::istringstream header(line);
  for (std::size_t k = 0; std::getline(header, cell, ','); ++k) csv.column[cell.substr(0, cell.find(" ["))] = k;
  while (std::getline(lines, line)) {
    std::istringstream row(line);
    std::vector<double> values;
    while (std::getline(row, cell, ',')) values.push_back(std::stod(cell));
    csv.rows.push_back(values);
  }
  return csv;
}

// Runs the scenario (with its stop time replaced when `stop` is given) and reads the results.
Csv runScenario(int threads, const std::string& stop = "") {
  const auto folder = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(threads) + "_" + std::to_string(::getpid()) + stop;
  std::filesystem::path scenario = std::string(RUS6_SCENARIO_DIR) + "/rus6_tracking.yaml";
  if (!stop.empty()) {  // a shortened copy: same components, fewer steps
    std::ifstream in(scenario);
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    const auto at = yaml.find("stop: 10");
    EXPECT_NE(at, std::string::npos);
    yaml.replace(at, 8, "stop: " + stop);
    scenario = folder / ("rus6_tracking_" + tag + ".yaml");
    std::ofstream(scenario) << yaml;
  }
  const auto out = folder / ("rus6_tracking_" + tag + ".csv");
  const std::string command =
      std::string(MECHSIM_CLI) + " run " + scenario.string() + " -o " + out.string() + " --threads " + std::to_string(threads);
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  Csv csv = readCsv(out);
  std::filesystem::remove(out);
  if (!stop.empty()) std::filesystem::remove(scenario);
  return csv;
}

// The run's exit code and its output, stderr included.
std::pair<int, std::string> runCli(const std::string& arguments) {
  const auto log = std::filesystem::temp_directory_path() / ("rus6_cli_" + std::to_string(::getpid()) + ".log");
  const std::string command = std::string(MECHSIM_CLI) + " " + arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

TEST(Rus6Scenario, ThesisTorquesAreThoseOfTheInverseDynamicsAlongTheTrajectory) {
  const auto out = std::filesystem::temp_directory_path() / ("rus6_thesis_torques_" + std::to_string(::getpid()) + ".csv");
  const std::string scenario = std::string(RUS6_SCENARIO_DIR) + "/rus6_thesis_torques.yaml";
  const auto [code, output] = runCli("run " + scenario + " -o " + out.string());
  ASSERT_EQ(code, 0) << output;
  const Csv csv = readCsv(out);
  std::filesystem::remove(out);
  ASSERT_EQ(csv.rows.size(), 10001u);
  // Against rus6::inverseDynamics on rus6::thesisTrajectory, in assembly mode A (the component's
  // default): the block's quintic and the model's are separate implementations of the same
  // polynomial, and the CSV holds 17 digits, so they agree to rounding (1e-9 N.m on ~10 N.m).
  const Model model = test::makeModel();
  for (double t : {0.5, 2.5, 5.0, 7.5, 10.0}) {
    const auto row = static_cast<std::size_t>(std::lround(t * 1000));
    const Vector6d expected = test::trajectoryTorques(model, t, AssemblyMode::A);
    for (int i = 0; i < kLegs; ++i)
      EXPECT_NEAR(csv("id.leg" + std::to_string(i + 1) + ".tau")[row], expected[i], 1e-9) << "t = " << t << ", leg " << i + 1;
  }
  // 0.3 m off the axis the trajectory leaves the workspace: the run fails naming the leg and time.
  const auto [outside, message] = runCli("run " + scenario + " --set traj.end.y=0.3 -o " + out.string());
  EXPECT_EQ(outside, 1);
  EXPECT_NE(message.find("at t = 6.116 s returned error: rus6.inverse_dynamics: evaluateOutputs: rus6 inverse kinematics: "
                         "leg 1: S_1 out of reach of crank+rod"), std::string::npos) << message;
  EXPECT_EQ(readCsv(out).rows.size(), 6116u);  // every row before the failing one
  std::filesystem::remove(out);
}

TEST(Rus6Scenario, TrackingStaysWithinTheSpecBounds) {
  // The whole 10 s, or 1 s under the sanitizers (test/horizon.hpp).
  const Csv two = mechsim::test::kSanitizedBuild ? runScenario(2, "1") : runScenario(2);
  ASSERT_EQ(two.rows.size(), mechsim::test::kSanitizedBuild ? 1001u : 10001u);  // at 1 ms
  // The scenario's tracking.pose_error outputs (the errors `mechsim plot` draws) ...
  double position = 0, orientation = 0;
  for (double e : two("error.position_error.norm")) position = std::max(position, e);
  for (double e : two("error.orientation_error.angle")) orientation = std::max(orientation, e);
  // ... are those of the recorded desired and plant poses, recomputed here. Tolerance 1e-12: both
  // sides are the same few products of rotation matrices of values printed to 17 digits.
  const char* axes[6] = {"x", "y", "z", "alpha", "beta", "gamma"};
  const char* plantAxes[6] = {"x", "y", "z", "psi", "theta", "phi"};
  std::vector<std::vector<double>> desired, actual, positionError, rotationError;
  for (int c = 0; c < 6; ++c) {
    desired.push_back(two(std::string("traj.position.") + axes[c]));
    actual.push_back(two(std::string("plant.platform.") + plantAxes[c]));
  }
  for (const char* c : {"x", "y", "z"}) {
    positionError.push_back(two(std::string("error.position_error.") + c));
    rotationError.push_back(two(std::string("error.orientation_error.") + c));
  }
  double gapPosition = 0, gapRotation = 0;
  for (std::size_t k = 0; k < two.rows.size(); ++k) {
    const Eigen::Vector3d rd(desired[0][k], desired[1][k], desired[2][k]), r(actual[0][k], actual[1][k], actual[2][k]);
    const Eigen::Matrix3d Qd = mechsim::core::zyzToMatrix({desired[3][k], desired[4][k], desired[5][k]});
    const Eigen::Matrix3d Q = mechsim::core::zyzToMatrix({actual[3][k], actual[4][k], actual[5][k]});
    const Eigen::AngleAxisd rotation(Qd * Q.transpose());
    const Eigen::Vector3d e(positionError[0][k], positionError[1][k], positionError[2][k]);
    const Eigen::Vector3d phi(rotationError[0][k], rotationError[1][k], rotationError[2][k]);
    gapPosition = std::max(gapPosition, (e - (rd - r)).norm());
    gapRotation = std::max(gapRotation, (phi - rotation.angle() * rotation.axis()).norm());
  }
  EXPECT_LT(gapPosition, 1e-12);
  EXPECT_LT(gapRotation, 1e-12);
  // The bounds for the README demo, and those of rus6.md §10 test 22 (measured 1.8e-6 m and
  // 5.3e-6 rad with this Z-Y-Z PD; closed_loop_test.cpp runs its rotation-vector PD).
  EXPECT_LT(position, 1e-4);
  EXPECT_LT(orientation, 1e-3);
  EXPECT_LT(position, 1e-5);
  EXPECT_LT(orientation, 1e-4);
  // The branch never changes (mode A: +, −, +, −, +, −) and λ follows the inverse-dynamics F9: the
  // plant's λ at t_k belongs to the torque held over the step before, so they differ by the change of
  // the torque over 1 ms. Row 0 is skipped: the plant is initialized before it receives a torque.
  for (int i = 1; i <= 6; ++i)
    for (double s : two("plant.leg" + std::to_string(i) + ".branch")) ASSERT_EQ(s, i % 2 ? 1.0 : -1.0) << "leg " << i;
  double force = 0, gap = 0;
  for (const char* c : {"x", "y", "z"}) {
    const auto plantF9 = two(std::string("plant.leg1.F9_w.") + c), idF9 = two(std::string("id.leg1.F9_w.") + c);
    for (std::size_t k = 1; k < plantF9.size(); ++k) {
      force = std::max(force, std::abs(idF9[k]));
      gap = std::max(gap, std::abs(plantF9[k] - idF9[k]));
    }
  }
  EXPECT_LT(gap, 1e-3 * force);
  std::cout << "rus6_tracking: max position error " << position << " m, max orientation error " << orientation
            << " rad\n";
  double residual = 0;
  for (double x : two("plant.constraint_residual")) residual = std::max(residual, x);
  EXPECT_LT(residual, 1e-8);  // constraint drift over 10 000 steps at rtol 1e-8 (rus6.md §10 test 21 scale)
}

TEST(Rus6Scenario, ResultsAreBitIdenticalOnOneAndTwoThreads) {
  // Only doStep runs in parallel and every component's state determines its steps (1 s of the run).
  const Csv one = runScenario(1, "1"), two = runScenario(2, "1");
  ASSERT_EQ(one.rows.size(), 1001u);
  EXPECT_EQ(one.text, two.text);
}

}  // namespace
