// workspace.spotlight: a global workspace in the sense of CST's SpotlightBroadcastController.
// Candidate contents compete by activation for the spotlight; the winner's content is
// broadcast, through one output memory, to every codelet that reads it (a codelet with
// `run_mode: on_change` runs when it changes), and the winner's index is written to a
// memory of its own, so runs record who won (--record, the live page's inspector).
//
// The candidates are double memories bound to candidate, candidate2, ... candidate8 (any
// of them may be left out; at least one must be bound). A candidate's activation is its
// memory's evaluation (CST's MemoryObject evaluation), which an attention codelet
// (attention.bottom_up, attention.top_down) sets with the content from its salience.
//
// Policies (CST's SpotlightBroadcastController.Policy):
//   max                  the highest activation; ties: the first candidate (port order)
//   min                  the lowest activation; ties: the first
//   random_flat          a uniform draw (one random number)
//   random_proportional  a roulette draw by activation (negative counts as 0; all 0: flat;
//                        one random number either way)
//   iterate              the next candidate, in port order, cyclically
//   all_max              every candidate with activation > coalition_threshold (a coalition)
//   all_min              every candidate with activation < coalition_threshold
// For all_max / all_min the content is the mean of the coalition's contents and `winner` is
// its first member; an empty coalition writes winner -1 and leaves the content as it was.
// Random draws come from the codelet's stream (the run's seeded stream in the synchronous
// mode, the codelet thread's own stream in the threaded mode), so a seed fixes the picks.
//
// `broadcast: on_change` writes the outputs only when the winner or its content changed,
// so on-change subscribers wake only then; `every_cycle` (default) writes them each run.
// Nothing is allocated per run.
#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

namespace mindgraph::codelets {

class Spotlight final : public Codelet {
 public:
  static constexpr int kMaxCandidates = 8;
  enum class Policy { Max, Min, RandomFlat, RandomProportional, Iterate, AllMax, AllMin };

  static constexpr auto ports() {
    return port_list(
        input(&Spotlight::candidates_, 0, "candidate",
              "a candidate content; its activation is the memory's evaluation", optional),
        input(&Spotlight::candidates_, 1, "candidate2", "a second candidate", optional),
        input(&Spotlight::candidates_, 2, "candidate3", "a third candidate", optional),
        input(&Spotlight::candidates_, 3, "candidate4", "a fourth candidate", optional),
        input(&Spotlight::candidates_, 4, "candidate5", "a fifth candidate", optional),
        input(&Spotlight::candidates_, 5, "candidate6", "a sixth candidate", optional),
        input(&Spotlight::candidates_, 6, "candidate7", "a seventh candidate", optional),
        input(&Spotlight::candidates_, 7, "candidate8", "an eighth candidate", optional),
        output(&Spotlight::content_, "content",
               "the broadcast: the winner's content (all_max/all_min: the coalition's mean), "
               "its evaluation the winner's activation"),
        output(&Spotlight::winner_, "winner",
               "the winner's index (0-based, port order: candidate is 0, candidate2 is 1, ...); "
               "all_max/all_min: the coalition's first, -1 when it is empty"),
        output(&Spotlight::activation_out_, "activation", "the winner's activation", optional),
        output(&Spotlight::coalition_, "coalition",
               "1 for each candidate in the spotlight, 0 for the others (port order of the "
               "bound candidates)",
               optional));
  }
  static Manifest manifest() {
    return Manifest("workspace.spotlight",
                    "Global workspace (CST's SpotlightBroadcastController): candidates compete "
                    "by activation (their memories' evaluation) with CST's policies; the "
                    "winner's content is broadcast and its index recorded",
                    "workspace")
        .ports(ports())
        .param_choice(
            "policy", "max",
            {"max", "min", "random_flat", "random_proportional", "iterate", "all_max", "all_min"},
            "how the winner is chosen (CST's policies; random ones draw from the "
            "run's seeded stream)")
        .param_double("coalition_threshold", 0.9,
                      "all_max: candidates with activation above it win together; all_min: "
                      "below it (CST's thresholdActivation)")
        .param_choice("broadcast", "every_cycle", {"every_cycle", "on_change"},
                      "write the outputs every run, or only when the winner or its content "
                      "changed (on-change subscribers then wake only on a new broadcast)");
  }

  explicit Spotlight(const CodeletConfig& c)
      : policy_(parse(c.param<std::string>("policy"))),
        threshold_(c.param<double>("coalition_threshold")),
        on_change_(c.param<std::string>("broadcast") == "on_change") {
    bind_ports(*this, c);
    for (int i = 0; i < kMaxCandidates; ++i)
      if (candidates_[static_cast<std::size_t>(i)].bound()) port_of_[count_++] = i;
    count_ = compact_bound(candidates_);
    if (count_ == 0)
      throw std::invalid_argument(
          "a workspace with no candidates: bind at least one of candidate, candidate2, ... "
          "candidate8 to a double memory (an attention codelet's output)");
    if (coalition_.bound()) coalition_.ref().setZero(count_);  // once: no per-run allocation
  }

  void proc() override {
    std::array<double, kMaxCandidates> a{};
    for (int i = 0; i < count_; ++i)
      a[static_cast<std::size_t>(i)] =
          candidates_[static_cast<std::size_t>(i)].memory().evaluation();
    std::array<bool, kMaxCandidates> in{};
    int first = -1;
    switch (policy_) {
      case Policy::Max:
      case Policy::Min: {
        first = 0;
        for (int i = 1; i < count_; ++i) {
          const double e = a[static_cast<std::size_t>(i)];
          const double b = a[static_cast<std::size_t>(first)];
          if (policy_ == Policy::Max ? e > b : e < b) first = i;
        }
        break;
      }
      case Policy::RandomFlat:
        first = static_cast<int>(rng().uniform_int(0, count_ - 1));
        break;
      case Policy::RandomProportional:
        first = proportional(a);
        break;
      case Policy::Iterate:
        first = next_;
        next_ = (next_ + 1) % count_;
        break;
      case Policy::AllMax:
      case Policy::AllMin:
        for (int i = 0; i < count_; ++i) {
          const double e = a[static_cast<std::size_t>(i)];
          in[static_cast<std::size_t>(i)] =
              policy_ == Policy::AllMax ? e > threshold_ : e < threshold_;
          if (in[static_cast<std::size_t>(i)] && first < 0) first = i;
        }
        break;
    }
    if (policy_ != Policy::AllMax && policy_ != Policy::AllMin)
      in[static_cast<std::size_t>(first)] = true;

    double content = 0.0;
    double activation = 0.0;
    int members = 0;
    for (int i = 0; i < count_; ++i) {
      if (!in[static_cast<std::size_t>(i)]) continue;
      content += *candidates_[static_cast<std::size_t>(i)];
      activation += a[static_cast<std::size_t>(i)];
      ++members;
    }
    const std::int64_t winner = first < 0 ? -1 : port_of_[first];
    if (members > 0) {
      content /= members;
      activation /= members;
    }
    const bool changed =
        !written_ || winner != last_winner_ ||
        (members > 0 && (content != last_content_ || activation != last_activation_));
    if (on_change_ && !changed) return;
    written_ = true;
    last_winner_ = winner;
    if (members > 0) {
      last_content_ = content;
      last_activation_ = activation;
      content_.set(content, activation);
      if (activation_out_.bound()) activation_out_.set(activation);
    }
    winner_.set(winner);
    if (coalition_.bound()) {
      Vector& v = coalition_.ref();
      for (int i = 0; i < count_; ++i) v[i] = in[static_cast<std::size_t>(i)] ? 1.0 : 0.0;
      coalition_.commit();
    }
  }

  void on_episode_begin() override {
    next_ = 0;
    written_ = false;
  }

 private:
  static Policy parse(const std::string& name) {
    if (name == "max") return Policy::Max;
    if (name == "min") return Policy::Min;
    if (name == "random_flat") return Policy::RandomFlat;
    if (name == "random_proportional") return Policy::RandomProportional;
    if (name == "iterate") return Policy::Iterate;
    if (name == "all_max") return Policy::AllMax;
    if (name == "all_min") return Policy::AllMin;
    throw std::invalid_argument("unknown policy '" + name + "'");  // the manifest's choice list
  }

  int proportional(const std::array<double, kMaxCandidates>& a) {
    double total = 0.0;
    for (int i = 0; i < count_; ++i) total += std::max(0.0, a[static_cast<std::size_t>(i)]);
    const double r = rng().uniform();
    if (total <= 0.0) return std::min(count_ - 1, static_cast<int>(r * count_));
    const double target = r * total;
    double cumulative = 0.0;
    int last_positive = 0;
    for (int i = 0; i < count_; ++i) {
      const double w = std::max(0.0, a[static_cast<std::size_t>(i)]);
      if (w > 0.0) last_positive = i;
      cumulative += w;
      if (target < cumulative) return i;
    }
    return last_positive;  // rounding left the target at the very top
  }

  std::array<Input<double>, kMaxCandidates> candidates_{};
  std::array<int, kMaxCandidates> port_of_{};  // bound candidate -> its port's index
  int count_ = 0;
  Output<double> content_;
  Output<std::int64_t> winner_;
  Output<double> activation_out_;
  Output<Vector> coalition_;
  Policy policy_;
  double threshold_;
  bool on_change_;
  int next_ = 0;
  bool written_ = false;
  std::int64_t last_winner_ = -2;
  double last_content_ = 0.0;
  double last_activation_ = 0.0;
};
void add_spotlight(Registry& registry) { registry.add_codelet<Spotlight>(); }

}  // namespace mindgraph::codelets
