// The replay page in a real browser: for each shipped scenario with a mechanism (shortened run),
// `mechsim run --animate` writes the page; headless Chromium opens it from file:// and
//   - the page reports no error (uncaught errors and console.error land in #mechsim-errors) and
//     shows no failure message;
//   - screenshots at ?t=T1 and ?t=T2 are not blank and differ from each other;
//   - the traced body (platform, pelvis, slider) the page draws at T1 (#mechsim-drawn, which the page
//     fills from window.mechsim.poseAt, read with --dump-dom) is where the plant's own recorded pose
//     output says, at the row of T1.
// One browser run per time does both the DOM dump and the screenshot.
// Before that, the run's results hold no column twice (--animate adds only what is not recorded).
// Skips the browser part, saying so, if Chromium is not installed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "headless_chromium.hpp"
#include "mechsim/host/result_table.hpp"
#include "mechsim/test/scratch_dir.hpp"
#include "mechsim/test/shell_command.hpp"
#include "png_image.hpp"

namespace mechsim::replay_test {
namespace {

namespace fs = std::filesystem;

struct Case {
  const char* scenario;  // relative to the source tree
  const char* stop;      // shortened run (s)
  double t1, t2;         // frame times (multiples of 1 / 20 s, the test's --fps)
  const char* instance;  // the drawn component checked
  const char* body;      // its traced body
  // Its recorded x, y, z (an empty name: 0); none if the scenario does not record the position.
  std::vector<const char*> position;
  const char* plugins;   // extra --plugin-path, or ""
};

std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.scenario; }

// The page stores poses to 6 significant digits (≤ 5e-7 m on these ≤ 1 m robots); the plant's pose
// output and the pose from its joint coordinates differ by its constraint residual (< 1e-8 m).
constexpr double kPositionTolerance = 2e-6;
constexpr std::chrono::seconds kBrowserTimeout{90};

std::string fileUrl(const fs::path& page, double t) {
  std::ostringstream os;
  os << "file://" << fs::absolute(page).string() << "?t=" << t;
  return os.str();
}

// The text of the element <tag id="id"> in a dumped DOM ("" if it is absent or empty); the tag keeps
// the id's mention in the page's script from matching.
std::string elementText(const std::string& dom, const std::string& tag, const std::string& id) {
  const auto at = dom.find("<" + tag + " id=\"" + id + "\"");
  if (at == std::string::npos) return {};
  const auto open = dom.find('>', at), close = dom.find('<', open);
  return dom.substr(open + 1, close - open - 1);
}

double pixelShare(const Image& a, const Image& b, bool differ) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.pixels.size(); ++k) n += differ ? a.pixels[k] != b.pixels[k] : 0;
  return static_cast<double>(n) / static_cast<double>(a.pixels.size());
}

// Share of the pixels that differ from the top-right corner's (the background).
double nonBackground(const Image& image) {
  const std::uint32_t background = image.pixels[static_cast<std::size_t>(image.width - 1)];
  std::size_t n = 0;
  for (std::uint32_t p : image.pixels) n += p != background;
  return static_cast<double>(n) / static_cast<double>(image.pixels.size());
}

class ReplayInBrowser : public ::testing::TestWithParam<Case> {};

TEST_P(ReplayInBrowser, DrawsTheRecordedMotion) {
  const Case& c = GetParam();
  const fs::path dir = mechsim::test::scratchDir("mechsim_replay_browser");
  const fs::path csv = dir / "run.csv", page = dir / "run.html";
  const std::string run = "'" + std::string(MECHSIM_BINARY) + "' run '" + MECHSIM_SOURCE_DIR + "/" + c.scenario +
                          "' --quiet --stop " + c.stop + " -o '" + csv.string() + "' --animate '" + page.string() +
                          "' --fps 20" + c.plugins;
  const auto r = mechsim::test::runCommand(run);
  ASSERT_EQ(r.exitCode, 0) << run << "\n" << r.output;
  // --animate adds only the columns the scenario's record list does not hold (also through a port).
  std::vector<std::string> columns = host::resultColumnNames(csv);
  std::sort(columns.begin(), columns.end());
  EXPECT_EQ(std::adjacent_find(columns.begin(), columns.end()), columns.end()) << "a column recorded twice";
  const fs::path chromium = findChromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/setup-debian.sh installs it): browser test skipped";

  std::vector<Image> shots;
  std::string drawnAtT1;
  for (double t : {c.t1, c.t2}) {
    const fs::path png = dir / ("t" + std::to_string(shots.size()) + ".png");
    const BrowserRun b = runChromium(chromium, {"--dump-dom", "--screenshot=" + png.string(), "--virtual-time-budget=3000"},
                                     fileUrl(page, t), dir / "profile", kBrowserTimeout);
    ASSERT_FALSE(b.timedOut) << "chromium did not finish in " << kBrowserTimeout.count() << " s";
    ASSERT_EQ(b.exitCode, 0) << b.output;
    EXPECT_EQ(elementText(b.output, "pre", "mechsim-errors"), "") << "t = " << t;
    EXPECT_EQ(elementText(b.output, "div", "message"), "") << "t = " << t;
    if (shots.empty()) drawnAtT1 = elementText(b.output, "pre", "mechsim-drawn");
    shots.push_back(readPng(png));
    // The ground grid alone covers a few percent; the mechanism and the panel more.
    EXPECT_GT(nonBackground(shots.back()), 0.05) << "screenshot at t = " << t << " is (nearly) blank: " << png;
  }
  std::istringstream drawn(drawnAtT1);
  bool found = false;
  for (std::string line; std::getline(drawn, line);) {
    std::istringstream fields(line);
    std::string instance, body;
    double t = 0, x[3] = {0, 0, 0};
    fields >> instance >> body >> t >> x[0] >> x[1] >> x[2];
    if (instance != c.instance || body != c.body) continue;
    found = true;
    EXPECT_DOUBLE_EQ(t, c.t1);
    if (c.position.empty()) continue;
    std::vector<std::string> names;
    for (const char* p : c.position)
      if (*p) names.push_back(p);
    const host::ResultTable table = host::readResultTable(csv, names);
    std::size_t row = 0;
    while (row < table.time.size() && std::abs(table.time[row] - c.t1) > 1e-9) ++row;
    ASSERT_LT(row, table.time.size()) << "no row at t = " << c.t1;
    std::size_t k = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double expected = *c.position[static_cast<std::size_t>(axis)] ? table.columns[k++][row] : 0.0;
      EXPECT_NEAR(x[axis], expected, kPositionTolerance) << c.body << " axis " << axis;
    }
  }
  EXPECT_TRUE(found) << "the page drew no body '" << c.body << "' of '" << c.instance << "':\n" << drawnAtT1;
  ASSERT_EQ(shots[0].pixels.size(), shots[1].pixels.size());
  EXPECT_GT(pixelShare(shots[0], shots[1], true), 0.001) << "the screenshots at " << c.t1 << " s and " << c.t2 << " s are the same";
}

const std::string kSliderCrankPlugins = " --plugin-path '" + std::string(MECHSIM_SLIDER_CRANK_PLUGIN) + "'";

INSTANTIATE_TEST_SUITE_P(
    ShippedScenarios, ReplayInBrowser,
    ::testing::Values(
        Case{"scenarios/rus6_tracking.yaml", "1", 0.25, 1.0, "plant", "platform",
             {"plant.platform.x", "plant.platform.y", "plant.platform.z"}, ""},
        Case{"scenarios/two_rus6_tracking.yaml", "0.5", 0.25, 0.5, "b_plant", "platform", {}, ""},
        Case{"scenarios/rrrur3_trocar.yaml", "1", 0.25, 1.0, "plant", "platform",
             {"plant.platform.x", "plant.platform.y", "plant.platform.z"}, ""},
        Case{"scenarios/rrrur3_static_hold.yaml", "0.5", 0.0, 0.5, "plant", "platform", {}, ""},
        Case{"scenarios/two_mechanisms.yaml", "0.5", 0.25, 0.5, "rrrur3_plant", "platform", {}, ""},
        Case{"scenarios/humanoid_walk.yaml", "1", 0.5, 1.0, "plant", "pelvis",
             {"plant.pelvis.x", "plant.pelvis.y", "plant.pelvis.z"}, ""},
        Case{"examples/slider_crank/scenario.yaml", "1", 0.25, 0.5, "plant", "slider", {"plant.slider.s", "", ""},
             kSliderCrankPlugins.c_str()}));

}  // namespace
}  // namespace mechsim::replay_test
