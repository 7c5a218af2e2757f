// Components in worker processes of their own (`isolation: process`, IsolationOptions): the same
// results as in the host's process, bit for bit, through every kind of call; and a component that
// segfaults, aborts, exits or hangs fails the run with a message naming the component, the call,
// t, h and the signal or time-out, keeps the rows before the failure, and leaves no process behind.
// Tests named CrashOrHang crash a worker on purpose (the ThreadSanitizer stage of scripts/test.sh
// leaves them out).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "host_test_support.hpp"
#include "mechsim/host/csv_writer.hpp"
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/scenario.hpp"
#include "mechsim/host/variable_lookup.hpp"
#include "mechsim/value.hpp"

namespace mechsim::host::test {
namespace {

using ::testing::HasSubstr;

const fs::path kMisbehavingDir = MECHSIM_HOST_MISBEHAVING_DIR;

const PluginRegistry& plugins() {
  static const PluginRegistry registry({kFixtureDir, kMisbehavingDir});
  return registry;
}

// Every value type crosses a connection: Float64 (src -> g -> x loop), Int64, Boolean, Enumeration
// and String (a -> b), and String inputs given as parameters.
const char* kTyped =
    "experiment: {stop: 1, step: 0.125}\n"
    "components:\n"
    "  - {name: src, kind: fixture.source, parameters: {slope: 0.3, phase: 0.2}}\n"
    "  - {name: g, kind: fixture.gain, parameters: {k: -0.7}}\n"
    "  - {name: x, kind: fixture.integrator, parameters: {x0: 0.1}}\n"
    "  - {name: a, kind: fixture.typed, parameters: {count: 5, n: 7, label: 'a, \"quoted\"', mode: fast, note: hello}}\n"
    "  - {name: b, kind: fixture.typed, parameters: {enabled: false, count: -2}}\n"
    "connections: [src.y0 -> g.u0, x.x -> g.u1, g.y1 -> x.u, a.total -> b.n, a.differs -> b.flag,\n"
    "              a.mode_out -> b.mode_in, a.label_out -> b.label_in, a.last_note -> b.note]\n";

// This process's children that run mechsim-worker.
std::vector<pid_t> workerPids() {
  std::vector<pid_t> pids;
  for (const auto& task : fs::directory_iterator("/proc/self/task")) {
    std::ifstream children(task.path() / "children");
    for (pid_t child; children >> child;)
      if (readFile(fs::path("/proc") / std::to_string(child) / "comm") == "mechsim-worker\n") pids.push_back(child);
  }
  return pids;
}
std::size_t workers() { return workerPids().size(); }

// The scenario's CSV, run with `isolation` on `threads` threads in every step; `isolated` workers
// run while the diagram lives, none after.
std::string csvOf(const std::string& yaml, const IsolationOptions& isolation, unsigned threads, const fs::path& csv,
                  std::size_t isolated) {
  {
    Diagram d = Diagram::build(parseScenario(yaml, "s.yaml"), plugins(), {}, isolation);
    EXPECT_EQ(workers(), isolated);
    CsvWriter writer(csv);
    runDiagram(d, writer, onThreads(threads));
  }
  EXPECT_EQ(workers(), 0u);
  return readFile(csv);
}

IsolationOptions isolateAll(double callTimeout = 0.0) {
  IsolationOptions o;
  o.everyComponent = true;
  o.callTimeout = callTimeout;
  return o;
}

TEST(Isolation, ResultsAreBitIdenticalToInProcess) {
  const fs::path dir = scratchDir();
  const std::string inProcess = csvOf(kTyped, {}, 1, dir / "in.csv", 0);
  ASSERT_THAT(inProcess, HasSubstr("\"a, \"\"quoted\"\"\""));  // the String column went through
  EXPECT_EQ(csvOf(kTyped, isolateAll(), 1, dir / "isolated1.csv", 5), inProcess);
  EXPECT_EQ(csvOf(kTyped, isolateAll(), 2, dir / "isolated2.csv", 5), inProcess);
  // Some isolated, some not, by the scenario's own key.
  std::string mixed = kTyped;
  mixed.replace(mixed.find("kind: fixture.gain"), 18, "kind: fixture.gain, isolation: process");
  mixed.replace(mixed.find("kind: fixture.typed, parameters: {enabled"), 20, "kind: fixture.typed, isolation: process,");
  ASSERT_NE(mixed, kTyped);
  EXPECT_EQ(csvOf(mixed, {}, 2, dir / "mixed.csv", 2), inProcess);
}

// The worker answers info, every get/set pair, the lifecycle and save/restore as the component
// itself does in the host's process.
TEST(Isolation, EveryCallAnswersAsTheComponentItself) {
  const std::string yaml = "experiment: {stop: 1, step: 0.5}\ncomponents:\n  - {name: t, kind: fixture.typed}\n";
  Diagram local = Diagram::build(parseScenario(yaml, "s.yaml"), plugins());
  // A descriptor of the host's that is not close-on-exec (as an open CSV) does not reach the worker.
  const fs::path marker = scratchDir() / "host-only";
  const int hostOnly = ::open(writeFile(marker, "x").c_str(), O_RDONLY);
  ASSERT_GE(hostOnly, 0);
  Diagram isolated = Diagram::build(parseScenario(yaml, "s.yaml"), plugins(), {}, isolateAll());
  ::close(hostOnly);
  ASSERT_EQ(workers(), 1u);
  for (const auto& fd : fs::directory_iterator(fs::path("/proc") / std::to_string(workerPids()[0]) / "fd"))
    EXPECT_NE(fs::read_symlink(fd.path()), marker) << fd.path();
  Component& c = *local.instances()[0].component;
  Component& w = *isolated.instances()[0].component;
  ASSERT_EQ(c.info().variables.size(), w.info().variables.size());
  EXPECT_EQ(c.info().kind, w.info().kind);
  for (std::size_t k = 0; k < c.info().variables.size(); ++k) {
    const VariableInfo &a = c.info().variables[k], &b = w.info().variables[k];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.valueRef, b.valueRef);
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.causality, b.causality);
    EXPECT_EQ(a.start, b.start) << a.name;
    EXPECT_EQ(a.dependsOn, b.dependsOn) << a.name;
    EXPECT_EQ(a.items.size(), b.items.size()) << a.name;
  }
  const auto ref = [&](const char* name) { return findVariable(c.info(), name)->valueRef; };
  // The same sequence of calls on both; every answer compared.
  const auto drive = [&](Component& x) {
    std::vector<std::string> seen;
    const auto say = [&](Status s) { seen.push_back(std::string(toString(s)) + " " + x.lastMessage()); };
    const std::int64_t count = 9, n = 4;
    const bool flag = true;
    const char* label = "isolated, but the same";
    const ValueRef countRef = ref("count"), nRef = ref("n"), flagRef = ref("flag"), labelRef = ref("label_in");
    say(x.setInt64(&countRef, 1, &count));
    say(x.enterInitialization(1e-6, 0.0, 1.0));
    say(x.setInt64(&nRef, 1, &n));
    say(x.setBoolean(&flagRef, 1, &flag));
    say(x.setString(&labelRef, 1, &label));
    const double bad = std::nan("");
    say(x.setReal(&countRef, 1, &bad));  // refused: count is an Int64, with a message
    say(x.exitInitialization());
    say(x.doStep(0.0, 0.5));
    ComponentState saved;
    say(x.saveState(saved));
    say(x.doStep(0.5, 0.5));
    const ValueRef outs[] = {ref("total"), ref("steps")};
    std::int64_t values[2] = {0, 0};
    say(x.getInt64(outs, 2, values));
    seen.push_back(std::to_string(values[0]) + " " + std::to_string(values[1]));
    say(x.restoreState(saved));
    say(x.getInt64(outs, 2, values));
    seen.push_back(std::to_string(values[0]) + " " + std::to_string(values[1]));
    bool differs = false;
    const ValueRef differsRef = ref("differs");
    say(x.getBoolean(&differsRef, 1, &differs));
    const char* text = nullptr;
    const ValueRef labelOut = ref("label_out");
    say(x.getString(&labelOut, 1, &text));
    seen.push_back(std::to_string(differs) + " " + (text != nullptr ? text : "(null)"));
    say(x.terminate());
    say(x.doStep(1.0, 0.5));  // refused after terminate
    return seen;
  };
  const std::vector<std::string> expected = drive(c);
  ASSERT_EQ(expected.size(), 20u);
  EXPECT_THAT(expected[5], HasSubstr("error"));  // a Float64 for an Int64, with the component's message
  EXPECT_EQ(expected[7], "ok ");                 // doStep
  EXPECT_EQ(expected[11], "13 2");               // total = 9 + 4, two steps
  EXPECT_EQ(expected[14], "13 1");               // restored to one step
  EXPECT_EQ(expected[17], "0 isolated, but the same");  // enabled == flag
  EXPECT_THAT(expected[19], HasSubstr("error"));  // doStep after terminate
  EXPECT_EQ(drive(w), expected);
}

// While stepping, a set travels with the next call and doStep's answer brings the outputs: a get after
// a set still sees the set (total = count + n follows n at once), and a set the component refuses
// fails the call it travelled with, naming the set and carrying the component's own message.
TEST(Isolation, SetsWhileSteppingTravelWithTheNextCall) {
  const std::string yaml = "experiment: {stop: 1, step: 0.5}\ncomponents:\n  - {name: t, kind: fixture.typed, parameters: {count: 9}}\n";
  Diagram local = Diagram::build(parseScenario(yaml, "s.yaml"), plugins());
  Diagram isolated = Diagram::build(parseScenario(yaml, "s.yaml"), plugins(), {}, isolateAll());
  Component& c = *local.instances()[0].component;
  Component& w = *isolated.instances()[0].component;
  const auto ref = [&](const char* name) { return findVariable(c.info(), name)->valueRef; };
  const ValueRef n = ref("n"), total = ref("total"), steps = ref("steps"), count = ref("count");
  const auto totalAfterSetting = [&](Component& x, std::int64_t value) {
    EXPECT_EQ(x.setInt64(&n, 1, &value), Status::ok);
    std::int64_t out = -1;
    EXPECT_EQ(x.getInt64(&total, 1, &out), Status::ok);
    return out;
  };
  for (Component* x : {&c, &w}) {
    ASSERT_EQ(x->enterInitialization(1e-6, 0.0, 1.0), Status::ok);
    ASSERT_EQ(x->exitInitialization(), Status::ok);
  }
  EXPECT_EQ(totalAfterSetting(w, 4), 13);
  EXPECT_EQ(w.doStep(0.0, 0.5), Status::ok);
  std::int64_t outs[2] = {0, 0};
  const ValueRef both[] = {total, steps};
  EXPECT_EQ(w.getInt64(both, 2, outs), Status::ok);  // from doStep's answer
  EXPECT_EQ(outs[0], 13);
  EXPECT_EQ(outs[1], 1);
  EXPECT_EQ(totalAfterSetting(w, -3), 6);             // not the value doStep brought
  EXPECT_EQ(totalAfterSetting(c, -3), 6);

  const double nan = std::nan("");
  const Status refused = c.setReal(&count, 1, &nan);  // a Float64 for an Int64
  ASSERT_EQ(refused, Status::error);
  const std::string message = c.lastMessage();
  EXPECT_EQ(w.setReal(&count, 1, &nan), Status::ok);  // deferred
  EXPECT_EQ(w.doStep(0.5, 0.5), Status::error);
  EXPECT_EQ(w.lastMessage(), "setReal, made before this call: " + message);
  EXPECT_EQ(w.getInt64(&steps, 1, outs), Status::ok);  // the step was not taken
  EXPECT_EQ(outs[0], 1);
}

TEST(Isolation, ScenarioKeyIsCheckedLikeTheOthers) {
  try {
    parseScenario("experiment: {stop: 1, step: 0.5}\ncomponents:\n  - name: t\n    kind: fixture.typed\n"
                  "    isolation: thread\n",
                  "s.yaml");
    FAIL() << "accepted";
  } catch (const HostError& e) {
    EXPECT_THAT(e.what(), HasSubstr("s.yaml:5: component 't': isolation must be 'in-process' (the default) or "
                                    "'process'"));
    EXPECT_THAT(e.what(), HasSubstr("got 'thread'"));
  }
  const Scenario s = parseScenario(
      "experiment: {stop: 1, step: 0.5}\ncomponents:\n  - {name: t, kind: fixture.typed, isolation: process}\n"
      "  - {name: u, kind: fixture.typed, isolation: in-process}\n  - {name: v, kind: fixture.typed}\n",
      "s.yaml");
  EXPECT_EQ(s.components[0].isolation, Isolation::process);
  EXPECT_EQ(s.components[1].isolation, Isolation::inProcess);
  EXPECT_EQ(s.components[2].isolation, Isolation::inProcess);
}

// A component that misbehaves in `call` at t = 0.5 (steps of 0.125 s), isolated by the scenario.
std::string misbehaving(const std::string& how, const std::string& call = "doStep") {
  return "experiment: {stop: 1, step: 0.125}\n"
         "components:\n"
         "  - {name: src, kind: fixture.source}\n"
         "  - {name: bad, kind: fixture.misbehave, isolation: process, parameters: {how: " + how + ", call: " + call +
         ", at_time: 0.5}}\n";
}

// The worker's pid, as the message names it ("worker process (pid N)"); 0 if it names none. Read
// without std::regex, whose inlined code GCC 12 flags as maybe-uninitialized under the sanitizers.
pid_t workerPid(const std::string& message) {
  const std::string before = "worker process (pid ";
  const auto at = message.find(before);
  if (at == std::string::npos) return 0;
  const char* digits = message.c_str() + at + before.size();
  char* end = nullptr;
  const long pid = std::strtol(digits, &end, 10);
  return end != digits && *end == ')' ? static_cast<pid_t>(pid) : 0;
}

bool processExists(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

struct Failure {
  std::string message;
  std::vector<std::string> lines;  // of the CSV, read as the run ended
  double seconds = 0.0;
};

Failure runToFailure(const std::string& yaml, const IsolationOptions& isolation = {}) {
  const fs::path csv = scratchDir() / "r.csv";
  Failure f;
  Diagram d = Diagram::build(parseScenario(yaml, "s.yaml"), plugins(), {}, isolation);
  CsvWriter writer(csv);
  const auto start = std::chrono::steady_clock::now();
  try {
    runDiagram(d, writer, onThreads(2));
    ADD_FAILURE() << "the run did not fail";
  } catch (const HostError& e) {
    f.message = e.what();
  }
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  f.lines = readLines(csv);
  const pid_t pid = workerPid(f.message);
  EXPECT_GT(pid, 0) << f.message;
  EXPECT_FALSE(processExists(pid)) << "worker " << pid << " is still there";
  return f;
}

// Rows at t = 0, 0.125, ..., 0.5: every communication point before the failing step.
void expectRowsUpToTheFailure(const Failure& f) {
  ASSERT_EQ(f.lines.size(), 6u) << f.message;
  EXPECT_EQ(f.lines[0], "time [s],src.y0 [m],src.y1 [m],bad.count [1]");
  EXPECT_EQ(f.lines[5].substr(0, 4), "0.5,");
  EXPECT_EQ(f.lines[5].substr(f.lines[5].rfind(',')), ",4");  // four steps done
}

TEST(IsolatedCrashOrHang, SegfaultInDoStepFailsTheRunNamingComponentCallTimeStepAndSignal) {
  const Failure f = runToFailure(misbehaving("segfault"));
  EXPECT_THAT(f.message, HasSubstr("component 'bad' (kind fixture.misbehave): doStep at t = 0.5 s (h = 0.125 s) "
                                   "returned fatal: its worker process (pid "));
  EXPECT_THAT(f.message, HasSubstr(") died of SIGSEGV (Segmentation fault) during doStep"));
  expectRowsUpToTheFailure(f);
}

TEST(IsolatedCrashOrHang, AbortInExitInitializationNamesTheCall) {
  const Failure f = runToFailure(misbehaving("abort", "exitInitialization"));
  EXPECT_THAT(f.message, HasSubstr("component 'bad' (kind fixture.misbehave): exitInitialization at t = 0 s returned "
                                   "fatal: its worker process (pid "));
  EXPECT_THAT(f.message, HasSubstr("died of SIGABRT (Aborted) during exitInitialization"));
  ASSERT_EQ(f.lines.size(), 1u);  // the header: the failure came before the first row
}

TEST(IsolatedCrashOrHang, ExitInDoStepNamesTheStatus) {
  const Failure f = runToFailure(misbehaving("exit"));
  EXPECT_THAT(f.message, HasSubstr("doStep at t = 0.5 s (h = 0.125 s) returned fatal: its worker process (pid "));
  EXPECT_THAT(f.message, HasSubstr("exited with status 3 during doStep"));
  expectRowsUpToTheFailure(f);
}

TEST(IsolatedCrashOrHang, HangInDoStepEndsAtTheCallTimeout) {
  IsolationOptions o;
  o.callTimeout = 0.25;
  const Failure f = runToFailure(misbehaving("hang"), o);
  EXPECT_THAT(f.message, HasSubstr("doStep at t = 0.5 s (h = 0.125 s) returned fatal: its worker process (pid "));
  EXPECT_THAT(f.message, HasSubstr("gave no answer after 0.25 s (the call time-out) and was killed during doStep"));
  expectRowsUpToTheFailure(f);
  EXPECT_GE(f.seconds, 0.25);
  EXPECT_LT(f.seconds, 30.0);  // the run ends; how soon after the time-out depends on the machine's load
}

// Through `mechsim run`: exit status 1 (not a signal), the message, the rows, --isolate and
// --call-timeout.
TEST(IsolatedCrashOrHang, CliFailsCleanlyAndKeepsTheRows) {
  const fs::path dir = scratchDir();
  const std::string plugins = " --plugin-path '" + kFixtureDir.string() + "' --plugin-path '" + kMisbehavingDir.string() + "'";
  const fs::path segfault = writeFile(dir / "segfault.yaml", misbehaving("segfault"));
  const CommandResult r = runMechsim("run '" + segfault.string() + "' -o '" + (dir / "s.csv").string() + "'" + plugins);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("component 'bad' (kind fixture.misbehave): doStep at t = 0.5 s (h = 0.125 s)"));
  EXPECT_THAT(r.output, HasSubstr("died of SIGSEGV"));
  EXPECT_EQ(readLines(dir / "s.csv").size(), 6u);

  std::string hang = misbehaving("hang");
  hang.replace(hang.find(", isolation: process"), 20, "");  // isolated by --isolate instead
  const fs::path hanging = writeFile(dir / "hang.yaml", hang);
  const CommandResult h = runMechsim("run '" + hanging.string() + "' --isolate --call-timeout 0.2 -o '" +
                                     (dir / "h.csv").string() + "'" + plugins);
  EXPECT_EQ(h.exitCode, 1) << h.output;
  EXPECT_THAT(h.output, HasSubstr("gave no answer after 0.2 s (the call time-out) and was killed during doStep"));
  EXPECT_EQ(readLines(dir / "h.csv").size(), 6u);

  EXPECT_EQ(runMechsim("run '" + hanging.string() + "' --call-timeout 0" + plugins).exitCode, 2);
  EXPECT_EQ(runMechsim("run '" + hanging.string() + "' --call-timeout soon" + plugins).exitCode, 2);
}

// An FMU in a worker process: the same CSV as imported into the host.
TEST(Isolation, FmuResultsAreBitIdenticalToInProcess) {
  const fs::path dir = scratchDir();
  const std::string plugin = " --plugin-path '" + kFixtureDir.string() + "'";
  ASSERT_EQ(runMechsim("export-fmu fixture.typed -o '" + (dir / "typed.fmu").string() + "'" + plugin).exitCode, 0);
  const fs::path scenario = writeFile(
      dir / "fmu.yaml",
      "experiment: {stop: 1, step: 0.25}\n"
      "components:\n"
      "  - {name: a, kind: fixture.typed, parameters: {count: 5, n: 7, label: from a, note: hello}}\n"
      "  - {name: f, kind: fmu, file: typed.fmu, parameters: {count: 2}}\n"
      "connections: [a.total -> f.n, a.label_out -> f.label_in, a.last_note -> f.note]\n");
  const CommandResult local = runMechsim("run '" + scenario.string() + "' -o '" + (dir / "in.csv").string() + "'" + plugin);
  ASSERT_EQ(local.exitCode, 0) << local.output;
  const CommandResult isolated =
      runMechsim("run '" + scenario.string() + "' --isolate -o '" + (dir / "isolated.csv").string() + "'" + plugin);
  ASSERT_EQ(isolated.exitCode, 0) << isolated.output;
  EXPECT_THAT(readFile(dir / "in.csv"), HasSubstr("from a"));
  EXPECT_EQ(readFile(dir / "isolated.csv"), readFile(dir / "in.csv"));
}

}  // namespace
}  // namespace mechsim::host::test
