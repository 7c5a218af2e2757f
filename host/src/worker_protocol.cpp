#include "worker_protocol.hpp"

namespace mechsim::host::worker {

namespace {

template <class T>
void putVector(MessageWriter& w, const std::vector<T>& v) {
  w.put<std::uint64_t>(v.size());
  w.bytes(v.data(), v.size() * sizeof(T));
}

template <class T>
void getVector(MessageReader& r, std::vector<T>& v) {
  v.resize(r.count(sizeof(T)));
  r.bytes(v.data(), v.size() * sizeof(T));
}

void putTexts(MessageWriter& w, const std::vector<std::string>& texts) {
  w.put<std::uint64_t>(texts.size());
  for (const auto& t : texts) w.text(t);
}

void getTexts(MessageReader& r, std::vector<std::string>& texts) {
  texts.resize(r.count(8));
  for (auto& t : texts) r.text(t);
}

void put(MessageWriter& w, const Value& v) {
  w.put<std::uint32_t>(static_cast<std::uint32_t>(v.index()));
  if (const double* x = std::get_if<double>(&v)) w.put(*x);
  else if (const std::int64_t* n = std::get_if<std::int64_t>(&v)) w.put(*n);
  else if (const bool* b = std::get_if<bool>(&v)) w.put<std::uint8_t>(*b ? 1 : 0);
  else w.text(std::get<std::string>(v));
}

Value getValue(MessageReader& r) {
  switch (r.get<std::uint32_t>()) {
    case 0: return r.get<double>();
    case 1: return r.get<std::int64_t>();
    case 2: return r.get<std::uint8_t>() != 0;
    case 3: return r.text();
  }
  throw std::runtime_error("malformed message (value type)");
}

template <class E>
E getEnum(MessageReader& r) {
  return static_cast<E>(r.get<std::uint32_t>());
}

template <class E>
void putEnum(MessageWriter& w, E e) {
  w.put(static_cast<std::uint32_t>(e));
}

}  // namespace

PrefetchedVariables prefetchedVariables(const ComponentInfo& info) {
  PrefetchedVariables p;
  for (const auto& v : info.variables) {
    if (v.causality != Causality::output) continue;
    switch (v.type) {
      case VariableType::float64: p.reals.push_back(v.valueRef); break;
      case VariableType::int64:
      case VariableType::enumeration: p.integers.push_back(v.valueRef); break;
      case VariableType::boolean: p.booleans.push_back(v.valueRef); break;
      case VariableType::string: break;
    }
  }
  return p;
}

const char* callName(Call c) noexcept {
  switch (c) {
    case Call::describe: return "its start (loading and making the component)";
    case Call::setReal: return "setReal";
    case Call::getReal: return "getReal";
    case Call::setInt64: return "setInt64";
    case Call::getInt64: return "getInt64";
    case Call::setBoolean: return "setBoolean";
    case Call::getBoolean: return "getBoolean";
    case Call::setString: return "setString";
    case Call::getString: return "getString";
    case Call::enterInitialization: return "enterInitialization";
    case Call::exitInitialization: return "exitInitialization";
    case Call::doStep: return "doStep";
    case Call::terminate: return "terminate";
    case Call::saveState: return "saveState";
    case Call::restoreState: return "restoreState";
    case Call::quit: return "the component's destruction";
  }
  return "?";
}

void put(MessageWriter& w, const ComponentInfo& info) {
  w.text(info.kind);
  w.text(info.description);
  w.put<std::uint64_t>(info.variables.size());
  for (const auto& v : info.variables) {
    w.put(v.valueRef);
    w.text(v.name);
    putEnum(w, v.causality);
    putEnum(w, v.variability);
    putEnum(w, v.initial);
    w.text(v.unit);
    put(w, v.start);
    w.text(v.description);
    putVector(w, v.dependsOn);
    putEnum(w, v.type);
    w.put<std::uint64_t>(v.items.size());
    for (const auto& item : v.items) {
      w.text(item.name);
      w.put(item.value);
      w.text(item.description);
    }
  }
  w.put<std::uint64_t>(info.ports.size());
  for (const auto& p : info.ports) {
    w.text(p.name);
    putEnum(w, p.causality);
    putVector(w, p.elements);
  }
  w.put<std::uint8_t>(info.canHandleVariableStepSize ? 1 : 0);
  w.put<std::uint8_t>(info.canGetAndSetState ? 1 : 0);
}

ComponentInfo getInfo(MessageReader& r) {
  ComponentInfo info;
  info.kind = r.text();
  info.description = r.text();
  info.variables.resize(r.count(8));
  for (auto& v : info.variables) {
    v.valueRef = r.get<ValueRef>();
    v.name = r.text();
    v.causality = getEnum<Causality>(r);
    v.variability = getEnum<Variability>(r);
    v.initial = getEnum<Initial>(r);
    v.unit = r.text();
    v.start = getValue(r);
    v.description = r.text();
    getVector(r, v.dependsOn);
    v.type = getEnum<VariableType>(r);
    v.items.resize(r.count(8));
    for (auto& item : v.items) {
      item.name = r.text();
      item.value = r.get<std::int64_t>();
      item.description = r.text();
    }
  }
  info.ports.resize(r.count(8));
  for (auto& p : info.ports) {
    p.name = r.text();
    p.causality = getEnum<Causality>(r);
    getVector(r, p.elements);
  }
  info.canHandleVariableStepSize = r.get<std::uint8_t>() != 0;
  info.canGetAndSetState = r.get<std::uint8_t>() != 0;
  return info;
}

void put(MessageWriter& w, const ComponentState& state) {
  putVector(w, state.values);
  putTexts(w, state.texts);
}

void get(MessageReader& r, ComponentState& state) {
  getVector(r, state.values);
  getTexts(r, state.texts);
}

}  // namespace mechsim::host::worker
