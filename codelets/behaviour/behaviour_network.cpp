// behaviour.network: Maes' behaviour network (P. Maes, "How to do the right thing",
// Connection Science 1(3), 1989; CST's BehaviorNetwork / Behavior / BehaviorsWTA).
//
// Competences (Maes' competence modules) are declared in the architecture, each with a
// precondition list, an add list, a delete list and the action it emits. Propositions are
// boolean facts read from memories: `energy_low: drive < 0` is true while the memory bound
// as `drive` (any of the inputs input .. input8) is below 0. Goals are propositions with a
// strength, a constant or a memory (a drive's deficit: `fed: -drive / 30` is
// max(0, -drive) / 30). Each run is one step of Maes' algorithm, all on the activations of
// the previous step:
//   1. input from the state: every true proposition p gives phi / (#M(p) #c(x)) to every
//      competence x with p among its preconditions (M(p): the competences that need p);
//   2. input from the goals: every goal g gives gamma s(g) / (#A(g) #a(x)) to every x with
//      g in its add list (A(g): the competences that achieve g; s(g) the goal's strength);
//   3. taken away by the protected goals: every protected goal r that is true takes
//      delta / (#U(r) #d(x)) from every x with r in its delete list (U(r): those that undo r);
//   4. spreading: an executable x spreads forwards, for each false p in its add list,
//      a(x) phi / gamma / (#M(p) #c(y)) to every y with p among its preconditions; a
//      non-executable x spreads backwards, for each false p among its preconditions,
//      a(x) / (#A(p) #a(y)) to every y with p in its add list; every x inhibits, for each true
//      p among its preconditions, every other y with p in its delete list by
//      min(a(y), a(x) delta / gamma / (#U(p) #d(y))) (of two competences that conflict with each
//      other only the stronger inhibits);
//   5. decay: the activations (at least 0) are scaled so that their mean is pi;
//   6. selection: of the executable competences (every precondition true) with activation
//      >= the threshold, the highest (ties: the first declared) is selected: its action is
//      written, its activation set to 0 and the threshold reset to theta; when none is, the
//      threshold is lowered by theta_reduction (10 %) and `idle_action` is written.
// Deterministic (no random draw), nothing allocated per run; each episode starts from zero
// activations and the threshold theta.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

namespace {

std::string trim(const std::string& s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

bool is_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.';
  });
}

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  std::size_t used = 0;
  try {
    out = std::stod(s, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size() && std::isfinite(out);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = s.find(sep, start);
    out.push_back(trim(s.substr(start, at == std::string::npos ? std::string::npos : at - start)));
    if (at == std::string::npos) return out;
    start = at + 1;
  }
}

}  // namespace

class BehaviourNetwork final : public Codelet {
 public:
  static constexpr int kMaxInputs = 8;
  enum class Op { Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual };

  static constexpr auto ports() {
    return port_list(
        input(&BehaviourNetwork::inputs_, 0, "input",
              "a memory (double or int) that propositions and goal strengths name", optional),
        input(&BehaviourNetwork::inputs_, 1, "input2", "a second such memory", optional),
        input(&BehaviourNetwork::inputs_, 2, "input3", "a third such memory", optional),
        input(&BehaviourNetwork::inputs_, 3, "input4", "a fourth such memory", optional),
        input(&BehaviourNetwork::inputs_, 4, "input5", "a fifth such memory", optional),
        input(&BehaviourNetwork::inputs_, 5, "input6", "a sixth such memory", optional),
        input(&BehaviourNetwork::inputs_, 6, "input7", "a seventh such memory", optional),
        input(&BehaviourNetwork::inputs_, 7, "input8", "an eighth such memory", optional),
        output(&BehaviourNetwork::action_, "action",
               "the selected competence's action (`idle_action` when none is selected)"),
        output(&BehaviourNetwork::chosen_, "chosen",
               "the selected competence's index (0-based, declaration order), -1 when none",
               optional),
        output(&BehaviourNetwork::activations_, "activations",
               "every competence's activation after the step (declaration order)", optional),
        output(&BehaviourNetwork::threshold_out_, "threshold",
               "the selection threshold used in this step", optional),
        output(&BehaviourNetwork::proposal_, "proposal",
               "the selected action with the competence's activation (before its reset) as "
               "evaluation, for a behaviour.winner_take_all container; not written when none "
               "is selected",
               optional));
  }
  static Manifest manifest() {
    return Manifest("behaviour.network",
                    "Maes' behaviour network (CST's BehaviorNetwork): competences with "
                    "preconditions, add and delete lists; activation spreads from the state "
                    "and the goals; the executable competence with the highest activation over "
                    "the threshold emits its action",
                    "action")
        .ports(ports())
        .param_strings("propositions", std::nullopt,
                       "the propositions, each `NAME: MEMORY OP NUMBER` (OP one of < <= > >= "
                       "== !=): true while the memory's value compares so; MEMORY is bound to "
                       "one of the inputs")
        .param_strings("competences", std::nullopt,
                       "the competences, each `NAME: pre P, ...; add P, ...; del P, ...; "
                       "action N` (pre, add and del may be left out or empty; P are "
                       "propositions)")
        .param_strings("goals", std::vector<std::string>{},
                       "the goals, each `P` (strength 1), `P: NUMBER`, or `P: [-]MEMORY [/ "
                       "NUMBER]` (strength max(0, value) or max(0, -value), over the number: "
                       "a drive's deficit); the strength multiplies gamma")
        .param_strings("protected", std::vector<std::string>{},
                       "protected goals (Maes' R(t)): propositions that, while true, take "
                       "activation (delta) away from the competences that would delete them")
        .param_double("phi", 20.0, "activation a true proposition injects (Maes 1989's value 20)",
                      0.0)
        .param_double("gamma", 70.0,
                      "activation a goal of strength 1 injects (Maes 1989's value 70)", 1e-9)
        .param_double("delta", 50.0,
                      "activation a protected goal takes away (Maes 1989's value 50)", 0.0)
        .param_double("pi", 20.0, "the mean activation after each step (Maes 1989's value 20)",
                      1e-9)
        .param_double("theta", 45.0, "the selection threshold (Maes 1989's value 45)", 1e-9)
        .param_double("theta_reduction", 0.1,
                      "the fraction by which the threshold is lowered when no competence is "
                      "selected (Maes: 10 %)",
                      0.0, 0.999)
        .param_int("idle_action", 0,
                   "the action written when no competence is selected (the grid's 0: Stop)", 0);
  }

  explicit BehaviourNetwork(const CodeletConfig& c)
      : phi_(c.param<double>("phi")),
        gamma_(c.param<double>("gamma")),
        delta_(c.param<double>("delta")),
        pi_(c.param<double>("pi")),
        theta0_(c.param<double>("theta")),
        reduction_(c.param<double>("theta_reduction")),
        idle_action_(c.param<std::int64_t>("idle_action")),
        threshold_(theta0_) {
    bind_ports(*this, c);
    for (int i = 0; i < kMaxInputs; ++i) {
      const Memory* m = inputs_[static_cast<std::size_t>(i)];
      if (m == nullptr) continue;
      const std::string port = i == 0 ? "input" : "input" + std::to_string(i + 1);
      const auto& type = m->type().index;
      if (type != std::type_index(typeid(double)) && type != std::type_index(typeid(std::int64_t)))
        throw std::invalid_argument("port '" + port + "': memory '" + m->name() + "' holds " +
                                    m->type().name + "; a proposition reads a double or an int");
      by_memory_[m->name()] = m;
    }
    read_propositions(c);
    read_competences(c);
    read_goals(c);
    read_protected(c);
    link();
    std::int64_t most = idle_action_;
    for (const auto& k : competences_) most = std::max(most, k.action);
    c.declare_value_count(
        "action", most + 1, CodeletConfig::ValueRole::Chooses,
        "emits actions up to " + std::to_string(most) + " (its competences' and idle_action)");
    const std::size_t n = competences_.size();
    activation_.assign(n, 0.0);
    next_.assign(n, 0.0);
    executable_.assign(n, 0);
    truth_.assign(propositions_.size(), 0);
    if (activations_.bound()) activations_.ref().setZero(static_cast<long>(n));
  }

  void proc() override {
    for (std::size_t p = 0; p < propositions_.size(); ++p) truth_[p] = holds(propositions_[p]);
    const std::size_t n = competences_.size();
    for (std::size_t x = 0; x < n; ++x) {
      bool ok = true;
      for (int p : competences_[x].pre) ok = ok && truth_[static_cast<std::size_t>(p)] != 0;
      executable_[x] = ok ? 1 : 0;
    }
    for (std::size_t x = 0; x < n; ++x) next_[x] = activation_[x];
    // 1. input from the state
    for (std::size_t p = 0; p < propositions_.size(); ++p) {
      if (!truth_[p]) continue;
      const auto& needs = propositions_[p].needed_by;
      for (int x : needs)
        next_[static_cast<std::size_t>(x)] +=
            phi_ / (static_cast<double>(needs.size()) * pre_size(x));
    }
    // 2. input from the goals, 3. taken away by the protected goals
    for (const auto& g : goals_) {
      const double s = strength(g);
      const auto& achievers = propositions_[static_cast<std::size_t>(g.proposition)].achieved_by;
      if (s <= 0.0) continue;
      for (int x : achievers)
        next_[static_cast<std::size_t>(x)] +=
            gamma_ * s / (static_cast<double>(achievers.size()) * add_size(x));
    }
    for (int r : protected_) {
      if (!truth_[static_cast<std::size_t>(r)]) continue;
      const auto& undoers = propositions_[static_cast<std::size_t>(r)].undone_by;
      for (int x : undoers)
        next_[static_cast<std::size_t>(x)] -=
            delta_ / (static_cast<double>(undoers.size()) * del_size(x));
    }
    // 4. spreading, from the previous step's activations
    for (std::size_t x = 0; x < n; ++x) {
      const Competence& k = competences_[x];
      const double a = activation_[x];
      if (a <= 0.0) continue;
      if (executable_[x]) {
        for (int p : k.add) {
          if (truth_[static_cast<std::size_t>(p)]) continue;
          const auto& needs = propositions_[static_cast<std::size_t>(p)].needed_by;
          for (int y : needs)
            next_[static_cast<std::size_t>(y)] +=
                a * phi_ / gamma_ / (static_cast<double>(needs.size()) * pre_size(y));
        }
      } else {
        for (int p : k.pre) {
          if (truth_[static_cast<std::size_t>(p)]) continue;
          const auto& achievers = propositions_[static_cast<std::size_t>(p)].achieved_by;
          for (int y : achievers)
            next_[static_cast<std::size_t>(y)] +=
                a / (static_cast<double>(achievers.size()) * add_size(y));
        }
      }
      for (int p : k.pre) {
        if (!truth_[static_cast<std::size_t>(p)]) continue;
        const auto& undoers = propositions_[static_cast<std::size_t>(p)].undone_by;
        for (int y : undoers) {
          const auto yi = static_cast<std::size_t>(y);
          if (yi == x) continue;
          // Of two competences that conflict with each other, only the stronger inhibits.
          if (conflicts_[x * n + yi] && activation_[yi] > a) continue;
          const double take =
              a * delta_ / gamma_ / (static_cast<double>(undoers.size()) * del_size(y));
          next_[yi] -= std::min(activation_[yi], take);
        }
      }
    }
    // 5. decay to the mean pi
    double total = 0.0;
    for (std::size_t x = 0; x < n; ++x) {
      next_[x] = std::max(0.0, next_[x]);
      total += next_[x];
    }
    if (total > 0.0) {
      const double scale = pi_ * static_cast<double>(n) / total;
      for (std::size_t x = 0; x < n; ++x) next_[x] *= scale;
    }
    // 6. selection
    int selected = -1;
    for (std::size_t x = 0; x < n; ++x)
      if (executable_[x] && next_[x] >= threshold_ &&
          (selected < 0 || next_[x] > next_[static_cast<std::size_t>(selected)]))
        selected = static_cast<int>(x);
    if (threshold_out_.bound()) threshold_out_.set(threshold_);
    if (selected >= 0) {
      const auto s = static_cast<std::size_t>(selected);
      action_.set(competences_[s].action);
      if (proposal_.bound()) proposal_.set(competences_[s].action, next_[s]);
      next_[s] = 0.0;
      threshold_ = theta0_;
    } else {
      action_.set(idle_action_);
      threshold_ *= 1.0 - reduction_;
    }
    if (chosen_.bound()) chosen_.set(static_cast<std::int64_t>(selected));
    activation_.swap(next_);
    if (activations_.bound()) {
      Vector& v = activations_.ref();
      for (std::size_t x = 0; x < n; ++x) v[static_cast<long>(x)] = activation_[x];
      activations_.commit();
    }
  }

  void on_episode_begin() override {
    std::fill(activation_.begin(), activation_.end(), 0.0);
    threshold_ = theta0_;
  }

 private:
  struct Proposition {
    std::string name;
    const Memory* memory = nullptr;
    bool is_int = false;
    Op op = Op::Less;
    double value = 0.0;
    std::vector<int> needed_by, achieved_by, undone_by;  // competences, declaration order
  };
  struct Competence {
    std::string name;
    std::vector<int> pre, add, del;
    std::int64_t action = 0;
  };
  struct Goal {
    int proposition = 0;
    double constant = 1.0;
    const Memory* memory = nullptr;  // null: the constant
    bool is_int = false;
    bool negate = false;
    double divisor = 1.0;
  };

  static double read(const Memory* m, bool is_int) {
    return is_int ? static_cast<double>(m->get<std::int64_t>()) : m->get<double>();
  }
  static bool holds(const Proposition& p) {
    const double v = read(p.memory, p.is_int);
    switch (p.op) {
      case Op::Less:
        return v < p.value;
      case Op::LessEqual:
        return v <= p.value;
      case Op::Greater:
        return v > p.value;
      case Op::GreaterEqual:
        return v >= p.value;
      case Op::Equal:
        return v == p.value;
      case Op::NotEqual:
        return v != p.value;
    }
    return false;
  }
  static double strength(const Goal& g) {
    if (g.memory == nullptr) return g.constant;
    const double v = read(g.memory, g.is_int);
    return std::max(0.0, g.negate ? -v : v) / g.divisor;
  }
  double pre_size(int x) const {
    return static_cast<double>(competences_[static_cast<std::size_t>(x)].pre.size());
  }
  double add_size(int x) const {
    return static_cast<double>(competences_[static_cast<std::size_t>(x)].add.size());
  }
  double del_size(int x) const {
    return static_cast<double>(competences_[static_cast<std::size_t>(x)].del.size());
  }

  const Memory* memory_named(const CodeletConfig& c, const char* param, std::size_t item,
                             const std::string& text, const std::string& name) const {
    if (auto it = by_memory_.find(name); it != by_memory_.end()) return it->second;
    std::string bound;
    for (const auto& [m, ignored] : by_memory_) bound += (bound.empty() ? "" : ", ") + m;
    if (c.mind().find_memory(name) == nullptr) {
      std::vector<std::string> names;
      for (const auto& m : c.mind().memories()) names.push_back(m->name());
      const std::string hint = did_you_mean(name, names);
      c.reject_param(param,
                     "item " + std::to_string(item + 1) + " ('" + text + "'): unknown memory '" +
                         name + "'" + (hint.empty() ? "" : " (" + hint + ")"),
                     "a memory bound to one of the inputs input .. input8" +
                         (bound.empty() ? std::string(" (none is bound)") : " (" + bound + ")"));
    }
    c.reject_param(param,
                   "item " + std::to_string(item + 1) + " ('" + text + "'): memory '" + name +
                       "' is not bound to an input of this codelet",
                   "bind it to one of input .. input8" +
                       (bound.empty() ? std::string() : " (bound: " + bound + ")"));
  }

  int proposition_named(const CodeletConfig& c, const char* param, std::size_t item,
                        const std::string& text, const std::string& name) const {
    for (std::size_t p = 0; p < propositions_.size(); ++p)
      if (propositions_[p].name == name) return static_cast<int>(p);
    std::string known;
    std::vector<std::string> names;
    for (const auto& p : propositions_) {
      known += (known.empty() ? "" : ", ") + p.name;
      names.push_back(p.name);
    }
    const std::string hint = did_you_mean(name, names);
    c.reject_param(param,
                   "item " + std::to_string(item + 1) + " ('" + text + "'): unknown proposition '" +
                       name + "'" + (hint.empty() ? "" : " (" + hint + ")"),
                   "one of the propositions (" + known + ")");
  }

  void read_propositions(const CodeletConfig& c) {
    const auto items = c.param<std::vector<std::string>>("propositions");
    if (items.empty())
      c.reject_param("propositions", "no propositions", "at least one `NAME: MEMORY OP NUMBER`");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string& text = items[i];
      const auto bad = [&](const std::string& why) {
        c.reject_param("propositions",
                       "item " + std::to_string(i + 1) + " ('" + text + "'): " + why,
                       "`NAME: MEMORY OP NUMBER`, OP one of < <= > >= == !=");
      };
      const std::size_t colon = text.find(':');
      if (colon == std::string::npos) bad("no ':' after the name");
      Proposition p;
      p.name = trim(text.substr(0, colon));
      if (!is_name(p.name)) bad("'" + p.name + "' is not a name");
      for (const auto& q : propositions_)
        if (q.name == p.name) bad("a second proposition named '" + p.name + "'");
      const std::string rest = trim(text.substr(colon + 1));
      static const std::array<std::pair<const char*, Op>, 6> ops{{{"<=", Op::LessEqual},
                                                                  {">=", Op::GreaterEqual},
                                                                  {"==", Op::Equal},
                                                                  {"!=", Op::NotEqual},
                                                                  {"<", Op::Less},
                                                                  {">", Op::Greater}}};
      std::size_t at = std::string::npos;
      std::size_t len = 0;
      for (const auto& [sym, op] : ops) {
        const std::size_t f = rest.find(sym);
        if (f != std::string::npos && (at == std::string::npos || f < at)) {
          at = f;
          len = std::string(sym).size();
          p.op = op;
        }
      }
      if (at == std::string::npos) bad("no comparison");
      const std::string memory = trim(rest.substr(0, at));
      const std::string number = trim(rest.substr(at + len));
      if (!is_name(memory)) bad("'" + memory + "' is not a memory name");
      if (!parse_number(number, p.value)) bad("'" + number + "' is not a number");
      p.memory = memory_named(c, "propositions", i, text, memory);
      p.is_int = p.memory->type().index == std::type_index(typeid(std::int64_t));
      propositions_.push_back(std::move(p));
    }
  }

  void read_competences(const CodeletConfig& c) {
    const auto items = c.param<std::vector<std::string>>("competences");
    if (items.empty())
      c.reject_param("competences", "an empty competence list",
                     "at least one `NAME: pre P, ...; add P, ...; del P, ...; action N`");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string& text = items[i];
      const auto bad = [&](const std::string& why) {
        c.reject_param("competences", "item " + std::to_string(i + 1) + " ('" + text + "'): " + why,
                       "`NAME: pre P, ...; add P, ...; del P, ...; action N`");
      };
      const std::size_t colon = text.find(':');
      if (colon == std::string::npos) bad("no ':' after the name");
      Competence k;
      k.name = trim(text.substr(0, colon));
      if (!is_name(k.name)) bad("'" + k.name + "' is not a name");
      for (const auto& other : competences_)
        if (other.name == k.name)
          c.reject_param(
              "competences",
              "item " + std::to_string(i + 1) + ": a second competence named '" + k.name + "'",
              "unique competence names");
      bool has_action = false;
      std::set<std::string> seen;
      for (const std::string& field : split(text.substr(colon + 1), ';')) {
        if (field.empty()) continue;
        const std::size_t space = field.find_first_of(" \t");
        const std::string key = field.substr(0, space);
        const std::string value = space == std::string::npos ? "" : trim(field.substr(space));
        if (!seen.insert(key).second) bad("'" + key + "' given twice");
        if (key == "action") {
          double a = 0;
          if (!parse_number(value, a) || a < 0 || a != std::floor(a) || a > 1e9)
            bad("action '" + value + "' is not an int >= 0");
          k.action = static_cast<std::int64_t>(a);
          has_action = true;
          continue;
        }
        std::vector<int>* list = key == "pre"   ? &k.pre
                                 : key == "add" ? &k.add
                                 : key == "del" ? &k.del
                                                : nullptr;
        if (list == nullptr) bad("unknown field '" + key + "'");
        if (value.empty()) continue;
        for (const std::string& name : split(value, ',')) {
          const int p = proposition_named(c, "competences", i, text, name);
          if (std::find(list->begin(), list->end(), p) == list->end()) list->push_back(p);
        }
      }
      if (!has_action) bad("no action");
      competences_.push_back(std::move(k));
    }
  }

  void read_goals(const CodeletConfig& c) {
    const auto items = c.param<std::vector<std::string>>("goals");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string& text = items[i];
      const auto bad = [&](const std::string& why) {
        c.reject_param("goals", "item " + std::to_string(i + 1) + " ('" + text + "'): " + why,
                       "`P`, `P: NUMBER` or `P: [-]MEMORY [/ NUMBER]`");
      };
      const std::size_t colon = text.find(':');
      Goal g;
      g.proposition = proposition_named(c, "goals", i, text, trim(text.substr(0, colon)));
      if (colon != std::string::npos) {
        std::string rest = trim(text.substr(colon + 1));
        double number = 0;
        if (parse_number(rest, number)) {
          if (number < 0) bad("a negative strength");
          g.constant = number;
        } else {
          if (!rest.empty() && rest[0] == '-') {
            g.negate = true;
            rest = trim(rest.substr(1));
          }
          const std::size_t slash = rest.find('/');
          const std::string memory = trim(rest.substr(0, slash));
          if (slash != std::string::npos) {
            const std::string d = trim(rest.substr(slash + 1));
            if (!parse_number(d, g.divisor) || g.divisor <= 0)
              bad("'" + d + "' is not a number > 0");
          }
          if (!is_name(memory)) bad("'" + memory + "' is neither a number nor a memory name");
          g.memory = memory_named(c, "goals", i, text, memory);
          g.is_int = g.memory->type().index == std::type_index(typeid(std::int64_t));
        }
      }
      for (const auto& other : goals_)
        if (other.proposition == g.proposition) bad("a second goal for the same proposition");
      goals_.push_back(g);
    }
  }

  void read_protected(const CodeletConfig& c) {
    const auto items = c.param<std::vector<std::string>>("protected");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const int p = proposition_named(c, "protected", i, items[i], trim(items[i]));
      if (std::find(protected_.begin(), protected_.end(), p) == protected_.end())
        protected_.push_back(p);
    }
  }

  void link() {
    const std::size_t n = competences_.size();
    for (std::size_t x = 0; x < n; ++x) {
      const int xi = static_cast<int>(x);
      for (int p : competences_[x].pre)
        propositions_[static_cast<std::size_t>(p)].needed_by.push_back(xi);
      for (int p : competences_[x].add)
        propositions_[static_cast<std::size_t>(p)].achieved_by.push_back(xi);
      for (int p : competences_[x].del)
        propositions_[static_cast<std::size_t>(p)].undone_by.push_back(xi);
    }
    // conflicts_[x n + y]: x deletes a precondition of y (y inhibits x).
    conflicts_.assign(n * n, 0);
    for (std::size_t x = 0; x < n; ++x)
      for (std::size_t y = 0; y < n; ++y)
        for (int p : competences_[x].del)
          if (x != y && std::find(competences_[y].pre.begin(), competences_[y].pre.end(), p) !=
                            competences_[y].pre.end())
            conflicts_[x * n + y] = 1;
  }

  std::array<const Memory*, kMaxInputs> inputs_{};
  Output<std::int64_t> action_;
  Output<std::int64_t> chosen_;
  Output<Vector> activations_;
  Output<double> threshold_out_;
  Output<std::int64_t> proposal_;
  double phi_, gamma_, delta_, pi_, theta0_, reduction_;
  std::int64_t idle_action_;
  double threshold_;
  std::map<std::string, const Memory*> by_memory_;
  std::vector<Proposition> propositions_;
  std::vector<Competence> competences_;
  std::vector<Goal> goals_;
  std::vector<int> protected_;
  std::vector<char> conflicts_;
  std::vector<double> activation_, next_;
  std::vector<char> executable_, truth_;
};
void add_behaviour_network(Registry& registry) { registry.add_codelet<BehaviourNetwork>(); }

}  // namespace mindgraph::codelets
