#include "mechsim/host/exchange_plan.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "mechsim/host/error.hpp"
#include "mechsim/host/variable_lookup.hpp"

namespace mechsim::host {

namespace {

// A variable in the dependency graph: a connected output (read into `slot`) or a connected input
// (set from the slot of output node `source`).
struct Node {
  std::size_t instance;
  ValueRef ref;
  bool output;
  std::size_t slot = 0;
  std::size_t source = 0;
  std::string where;  // inputs: the connection
  std::vector<std::size_t> next, prev;
};

class Graph {
 public:
  Graph(const std::vector<std::string>& names, const std::vector<const ComponentInfo*>& infos,
        const std::vector<Link>& links)
      : names_(names), infos_(infos) {
    for (const auto& l : links) {
      const std::size_t out = outputNode(l.fromInstance, l.fromRef);
      const std::size_t in = nodes_.size();
      nodes_.push_back({l.toInstance, l.toRef, false, 0, out, l.where, {}, {}});
      inputs_[{l.toInstance, l.toRef}] = in;
      edge(out, in);
    }
    // Direct feedthrough inside a component: a connected input before each output depending on it.
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      if (!nodes_[n].output) continue;
      const VariableInfo* v = findVariable(*infos_[nodes_[n].instance], nodes_[n].ref);
      for (ValueRef d : v->dependsOn)
        if (auto it = inputs_.find({nodes_[n].instance, d}); it != inputs_.end()) edge(it->second, n);
    }
  }

  std::size_t slotCount() const { return slots_; }
  const std::vector<Node>& nodes() const { return nodes_; }

  // Kahn's algorithm in rounds of mutually independent nodes (each round in node order, so the plan
  // is reproducible); throws on a cycle.
  std::vector<std::vector<std::size_t>> rounds() const {
    std::vector<std::size_t> pending(nodes_.size());
    std::vector<std::size_t> ready;
    for (std::size_t n = 0; n < nodes_.size(); ++n)
      if ((pending[n] = nodes_[n].prev.size()) == 0) ready.push_back(n);
    std::vector<std::vector<std::size_t>> result;
    std::size_t done = 0;
    while (!ready.empty()) {
      std::vector<std::size_t> following;
      for (std::size_t n : ready)
        for (std::size_t m : nodes_[n].next)
          if (--pending[m] == 0) following.push_back(m);
      std::sort(following.begin(), following.end());
      done += ready.size();
      result.push_back(std::move(ready));
      ready = std::move(following);
    }
    if (done != nodes_.size()) throwCycle(pending);
    return result;
  }

 private:
  std::size_t outputNode(std::size_t instance, ValueRef ref) {
    if (auto it = outputs_.find({instance, ref}); it != outputs_.end()) return it->second;
    nodes_.push_back({instance, ref, true, slots_++, 0, "", {}, {}});
    return outputs_[{instance, ref}] = nodes_.size() - 1;
  }
  void edge(std::size_t from, std::size_t to) {
    nodes_[from].next.push_back(to);
    nodes_[to].prev.push_back(from);
  }
  std::string label(std::size_t n) const {
    return names_[nodes_[n].instance] + "." + findVariable(*infos_[nodes_[n].instance], nodes_[n].ref)->name;
  }

  // Every node left with pending > 0 has a predecessor also left: walk back until a node repeats.
  [[noreturn]] void throwCycle(const std::vector<std::size_t>& pending) const {
    std::size_t n = 0;
    while (pending[n] == 0) ++n;
    std::vector<std::size_t> walk;
    std::vector<int> position(nodes_.size(), -1);
    while (position[n] < 0) {
      position[n] = static_cast<int>(walk.size());
      walk.push_back(n);
      n = *std::find_if(nodes_[n].prev.begin(), nodes_[n].prev.end(), [&](std::size_t p) { return pending[p] > 0; });
    }
    std::vector<std::size_t> cycle(walk.begin() + position[n], walk.end());
    std::reverse(cycle.begin(), cycle.end());  // walked backwards; report in signal direction
    std::string path, where;
    for (std::size_t c : cycle) {
      path += label(c) + " -> ";
      if (!nodes_[c].output) where += (where.empty() ? "" : ", ") + nodes_[c].where;
    }
    throw HostError("algebraic loop: direct-feedthrough cycle " + path + label(cycle.front()) + " (connections at " +
                    where + "); break it with a component whose outputs depend on its state only");
  }

  const std::vector<std::string>& names_;
  const std::vector<const ComponentInfo*>& infos_;
  std::vector<Node> nodes_;
  std::map<std::pair<std::size_t, ValueRef>, std::size_t> outputs_, inputs_;
  std::size_t slots_ = 0;
};

// Appends the actions of one round: reads, then writes, each batched per instance (in instance order)
// and variable type.
void appendRound(const Graph& g, const std::vector<const ComponentInfo*>& infos, const std::vector<std::size_t>& round,
                 std::vector<ExchangeAction>& actions) {
  for (const auto type : {ExchangeAction::Type::getOutputs, ExchangeAction::Type::setInputs}) {
    const bool output = type == ExchangeAction::Type::getOutputs;
    std::map<std::pair<std::size_t, VariableType>, ExchangeAction> byInstance;
    for (std::size_t n : round) {
      const Node& node = g.nodes()[n];
      if (node.output != output) continue;
      const VariableType valueType = findVariable(*infos[node.instance], node.ref)->type;
      ExchangeAction& a =
          byInstance.try_emplace({node.instance, valueType}, ExchangeAction{type, node.instance, {}, {}, valueType})
              .first->second;
      a.refs.push_back(node.ref);
      a.slots.push_back(output ? node.slot : g.nodes()[node.source].slot);
    }
    for (auto& entry : byInstance) actions.push_back(std::move(entry.second));
  }
}

}  // namespace

ExchangePlan planExchange(const std::vector<std::string>& names, const std::vector<const ComponentInfo*>& infos,
                          const std::vector<Link>& links) {
  const Graph graph(names, infos, links);
  ExchangePlan plan;
  plan.slotCount = graph.slotCount();
  for (const auto& round : graph.rounds()) appendRound(graph, infos, round, plan.step);

  std::vector<bool> exited(names.size(), false);
  for (const auto& a : plan.step) {
    if (a.type == ExchangeAction::Type::getOutputs && !exited[a.instance]) {
      plan.initialization.push_back({ExchangeAction::Type::exitInitialization, a.instance, {}, {}, VariableType::float64});
      exited[a.instance] = true;
    }
    plan.initialization.push_back(a);
  }
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!exited[i]) plan.initialization.push_back({ExchangeAction::Type::exitInitialization, i, {}, {}, VariableType::float64});
  return plan;
}

}  // namespace mechsim::host
