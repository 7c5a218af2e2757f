// The replay page: the template built from host/replay (three.js and the page script, bundled at
// build time) with the run's data in place of its /*MECHSIM_DATA*/null marker.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "mechsim/host/error.hpp"
#include "mechsim/host/replay.hpp"
#include "mechsim/host/result_table.hpp"

#ifdef MECHSIM_REPLAY_PAGE
extern const char* const mechsimReplayTemplate;  // replay_template.cpp, generated
#endif

namespace mechsim::host {

namespace {

constexpr const char* kMarker = "/*MECHSIM_DATA*/null";

// A JSON string; '<' escaped so that no text can close the page's <script> element.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') q += std::string("\\") + static_cast<char>(c);
    else if (c < 0x20 || c == '<') {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      q += buf;
    } else q += static_cast<char>(c);
  }
  return q + "\"";
}

// Poses to 6 significant digits (1 µm on a 1 m robot): what a screen shows, and a third of the text
// of full precision.
void number(std::ostringstream& os, double x, int digits) {
  if (!std::isfinite(x)) {
    os << "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  os << buf;
}

template <class Vector>
void numbers(std::ostringstream& os, const Vector& v, int digits) {
  os << '[';
  for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(v.size()); ++k) {
    if (k) os << ',';
    number(os, v[k], digits);
  }
  os << ']';
}

const char* kindName(ShapeKind k) {
  switch (k) {
    case ShapeKind::box: return "box";
    case ShapeKind::cylinder: return "cylinder";
    case ShapeKind::sphere: return "sphere";
    default: return "capsule";
  }
}

// The rows drawn: the first row at or after each frame time t0 + k / fps.
std::vector<std::size_t> frameRows(const std::vector<double>& time, double fps) {
  std::vector<std::size_t> rows;
  if (time.empty()) return rows;
  for (std::size_t r = 0; r < time.size(); ++r)
    if (rows.empty() || time[r] >= time.front() + static_cast<double>(rows.size()) / fps - 1e-9) rows.push_back(r);
  if (rows.back() != time.size() - 1) rows.push_back(time.size() - 1);  // the run's end
  return rows;
}

void writeMechanism(std::ostringstream& os, const ReplayMechanism& m, const ResultTable& t, std::size_t first,
                    const std::vector<std::size_t>& rows) {
  const VisualDescription& v = m.mechanism->visuals();
  os << "{\"instance\":" << quoted(m.instance) << ",\"name\":" << quoted(m.mechanism->description().name)
     << ",\"traced\":" << v.traced << ",\"bodies\":[";
  for (std::size_t b = 0; b < v.bodies.size(); ++b) {
    os << (b ? "," : "") << "{\"name\":" << quoted(v.bodies[b].name) << ",\"parent\":" << quoted(v.bodies[b].parent)
       << ",\"shapes\":[";
    for (std::size_t k = 0; k < v.bodies[b].shapes.size(); ++k) {
      const Shape& s = v.bodies[b].shapes[k];
      os << (k ? "," : "") << "{\"kind\":\"" << kindName(s.kind) << "\",\"size\":";
      numbers(os, s.size, 6);
      os << ",\"p\":";
      numbers(os, s.placement.position, 6);
      os << ",\"q\":";
      numbers(os, s.placement.orientation, 6);
      os << ",\"colour\":" << s.colour << (s.sole ? ",\"sole\":true" : "") << "}";
    }
    os << "]}";
  }
  os << "],\"poses\":[";
  JointState joints;
  joints.q.resize(static_cast<Eigen::Index>(m.coordinates.size()));
  std::vector<BodyPose> poses;
  for (std::size_t f = 0; f < rows.size(); ++f) {
    for (std::size_t k = 0; k < m.coordinates.size(); ++k) joints.q[static_cast<Eigen::Index>(k)] = t.columns[first + k][rows[f]];
    if (const Outcome o = m.mechanism->bodyPoses(joints, poses); !o) {
      std::ostringstream why;
      why.precision(17);
      why << "replay of '" << m.instance << "' at t = " << t.time[rows[f]] << " s: " << o.message;
      throw HostError(why.str());
    }
    for (const BodyPose& p : poses) {
      os << (f || &p != &poses.front() ? "," : "");
      Eigen::Matrix<double, 7, 1> x;
      x << p.position, p.orientation;
      for (int k = 0; k < 7; ++k) {
        if (k) os << ',';
        number(os, x[k], 6);
      }
    }
  }
  os << "]";
}

}  // namespace

bool replayPageAvailable() noexcept {
#ifdef MECHSIM_REPLAY_PAGE
  return true;
#else
  return false;
#endif
}

std::string replayPage(const ReplaySetup& setup, const std::filesystem::path& csv, const ReplayOptions& options) {
  if (!replayPageAvailable())
    throw HostError("this mechsim was built without the replay page: npm was not found when it was configured "
                    "(scripts/setup-debian.sh installs it)");
  if (!(options.fps > 0) || !std::isfinite(options.fps)) throw HostError("--fps must be a positive number");
  std::vector<std::string> names = replayColumns(setup);
  for (const auto& m : setup.mechanisms)
    if (!m.zmpDefined.empty()) names.push_back(m.zmpDefined);
  const std::size_t shownFirst = names.size();
  std::vector<std::string> shown = options.shown;
  if (shown.empty())
    for (const std::string& c : resultColumnNames(csv))
      if (shown.size() < 6 && std::find(names.begin(), names.end(), c) == names.end()) shown.push_back(c);
  names.insert(names.end(), shown.begin(), shown.end());
  const ResultTable t = readResultTable(csv, names);
  if (t.time.empty()) throw HostError(csv.string() + ": no rows to animate");
  const std::vector<std::size_t> rows = frameRows(t.time, options.fps);
  std::ostringstream os;
  os << "{\"title\":" << quoted(csv.filename().string()) << ",\"times\":[";
  for (std::size_t f = 0; f < rows.size(); ++f) {
    if (f) os << ',';
    number(os, t.time[rows[f]], 10);
  }
  os << "],\"mechanisms\":[";
  std::size_t column = 0;
  const auto series = [&](std::size_t first, std::size_t width) {
    os << '[';
    for (std::size_t f = 0; f < rows.size(); ++f)
      for (std::size_t k = 0; k < width; ++k) {
        if (f || k) os << ',';
        number(os, t.columns[first + k][rows[f]], 6);
      }
    os << ']';
  };
  std::size_t defined = replayColumns(setup).size();
  for (std::size_t i = 0; i < setup.mechanisms.size(); ++i) {
    const ReplayMechanism& m = setup.mechanisms[i];
    os << (i ? "," : "");
    writeMechanism(os, m, t, column, rows);
    column += m.coordinates.size();
    if (!m.zmp.empty()) {
      os << ",\"zmp\":";
      series(column, 3);
      column += 3;
      if (!m.zmpDefined.empty()) {
        os << ",\"zmpDefined\":";
        series(defined++, 1);
      }
    }
    os << "}";
  }
  os << "],\"paths\":[";
  for (std::size_t p = 0; p < setup.desiredPaths.size(); ++p) {
    os << (p ? "," : "") << "{\"label\":" << quoted(setup.desiredPaths[p].label) << ",\"points\":";
    series(column, 3);
    column += 3;
    os << "}";
  }
  os << "],\"shown\":[";
  for (std::size_t k = 0; k < shown.size(); ++k) {
    os << (k ? "," : "") << "{\"name\":" << quoted(shown[k]) << ",\"unit\":" << quoted(t.units[shownFirst + k])
       << ",\"values\":";
    series(shownFirst + k, 1);
    os << "}";
  }
  os << "]}";
#ifdef MECHSIM_REPLAY_PAGE
  std::string page = mechsimReplayTemplate;
  const std::size_t at = page.find(kMarker);
  if (at == std::string::npos) throw HostError("the built-in replay page has no data marker");
  return page.replace(at, std::string(kMarker).size(), os.str());
#else
  return {};
#endif
}

void writeReplayPage(const ReplaySetup& setup, const std::filesystem::path& csv, const std::filesystem::path& html,
                     const ReplayOptions& options) {
  const std::string page = replayPage(setup, csv, options);
  std::ofstream out(html, std::ios::binary);
  out << page;
  if (!out.flush()) throw HostError("replay page '" + html.string() + "' cannot be written");
}

}  // namespace mechsim::host
