// per: prioritised experience replay, proportional variant (Schaul et al. 2016), with
// importance sampling; the paper's PER (Section 2.2, Algorithm 2 lines 4-6 and 14-16).
//
// Transition i is drawn with P(i) = p_i^α / Σ_k p_k^α, where p_i = |δ_i| + ε is its last TD
// error and a new transition enters with the largest p seen so far. A batch of n cuts the
// total mass into n equal segments and draws one transition from each (stratified). Its
// importance weights w_i = (N·P(i))^−β / max_j w_j correct the bias this brings, with β
// rising linearly from beta0 to 1 over beta_steps samples.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vn/plugin.hpp>
#include <vn/transition_store.hpp>

#include "importance_weights.hpp"
#include "priority_tree.hpp"

namespace {

// The content version of per's checkpoint section.
constexpr std::uint32_t kCheckpointVersion = 2;

std::string text(float x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

class PrioritizedReplay final : public vn::ReplayBuffer {
 public:
  static vn::Schema schema() {
    return vn::Schema{}
        .integer("capacity", 100000, "transitions kept; the oldest is overwritten", {.min = 1})
        // At most 1 (the paper's range, full prioritisation): p^alpha then stays below
        // max(p, 1), where alpha = 1e300 overflows a float at the first learn().
        .number("alpha", 0.6, "how much priorities count, P(i) = p_i^alpha / sum_k p_k^alpha; 0 samples uniformly",
                {.min = 0, .max = 1})
        .number("beta0", 0.4, "importance-sampling exponent at the first sample; it rises linearly to 1",
                {.min = 0, .max = 1})
        .integer("beta_steps", 100000, "samples (learning steps) over which beta rises from beta0 to 1", {.min = 1})
        .number("epsilon", 1e-6, "added to |TD error| so no priority is 0: p = |delta| + epsilon (> 0)", {.min = 0});
  }

  PrioritizedReplay(const vn::Params& p, const vn::Context& context)
      : store_(context.observation, context.action.size(), static_cast<std::size_t>(p.integer("capacity")), "per"),
        tree_(store_.capacity()),
        alpha_(static_cast<float>(p.number("alpha"))),
        beta0_(p.number("beta0")),
        beta_steps_(p.integer("beta_steps")),
        epsilon_(static_cast<float>(p.number("epsilon"))) {
    if (!(epsilon_ > 0)) {
      throw vn::Error(
          "per: epsilon must be greater than 0, or a transition with a TD error of 0 is never drawn "
          "again; the default is 1e-6");
    }
  }

  void add(const vn::Transition& t) override {
    store_.add(t);
    const std::size_t slot = store_.slot_of(store_.end_serial() - 1);
    const float v = std::pow(max_priority_, alpha_);
    tree_.set(slot, v);
  }

  std::size_t size() const override { return store_.size(); }
  std::size_t capacity() const override { return store_.capacity(); }
  bool prioritized() const override { return true; }

  void draw(int n, const vn::Returns& returns, vn::Rng& rng, vn::Batch& out) override {
    if (n < 1 || static_cast<std::size_t>(n) > store_.size()) {
      throw vn::Error("per: cannot sample " + std::to_string(n) + " transitions from a buffer of " +
                      std::to_string(store_.size()));
    }
    const auto count = static_cast<std::size_t>(n);
    masses_.resize(count);
    slots_.resize(count);
    serials_.resize(count);
    values_.resize(count);
    const double segment = static_cast<double>(tree_.total()) / n;
    for (std::size_t k = 0; k < count; ++k) masses_[k] = static_cast<float>((k + rng.uniform()) * segment);
    tree_.find(masses_, slots_);
    for (std::size_t k = 0; k < count; ++k) {
      serials_[k] = store_.serial_at(slots_[k]);
      values_[k] = tree_.leaf(slots_[k]);
    }
    store_.gather(serials_, returns, out);
    vn::per::importance_weights(values_, tree_.min(), static_cast<float>(beta(samples_)), out.weights);
    ++samples_;
  }

  void update_priorities(std::span<const std::int64_t> indices, std::span<const float> td_errors) override {
    if (indices.size() != td_errors.size()) {
      throw vn::Error("per: update_priorities got " + std::to_string(indices.size()) + " indices and " +
                      std::to_string(td_errors.size()) + " TD errors; send one TD error per sampled transition");
    }
    slots_.clear();
    values_.clear();
    float largest = max_priority_;
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const std::int64_t serial = indices[k];
      if (serial < 0 || serial >= store_.end_serial()) {
        throw vn::Error("per: index " + std::to_string(serial) +
                        " was never handed out by this buffer; send back the Batch::indices of a sample");
      }
      // Overwritten since it was sampled: its slot holds a newer transition, and this
      // priority is not that one's.
      if (serial < store_.first_serial()) continue;
      const float p = std::abs(td_errors[k]) + epsilon_;
      if (!std::isfinite(p)) {
        throw vn::Error("per: the TD error of index " + std::to_string(serial) + " is " + text(td_errors[k]) +
                        "; the critic has diverged (check the rewards' scale and the learning rate)");
      }
      largest = std::max(largest, p);
      slots_.push_back(store_.slot_of(serial));
      values_.push_back(p);
    }
    // p^α one value at a time, as add() computes it: Eigen's vectorised log and exp on this
    // vector's memory computed the first values, up to its first aligned address, in scalar
    // code and the rest in packets, which differ in the last bit. The address changes from
    // run to run, and so did the priorities, the samples and then the whole run.
    for (float& v : values_) {
      v = std::pow(v, alpha_);
      if (!std::isfinite(v)) {
        throw vn::Error("per: a priority raised to alpha overflows a float; lower alpha (the default is 0.6)");
      }
    }
    max_priority_ = largest;
    tree_.set(slots_, values_);
  }

  void save(std::ostream& out) const override {
    vn::CheckpointWriter writer(out, "per", kCheckpointVersion);
    store_.save(writer);
    writer.value(alpha_);
    writer.value(max_priority_);
    writer.value(samples_);
    for (std::int64_t s = store_.first_serial(); s < store_.end_serial(); ++s) {
      writer.value(tree_.leaf(store_.slot_of(s)));
    }
    writer.finish();
  }

  void load(std::istream& in) override {
    vn::CheckpointReader reader(in, "per", kCheckpointVersion);
    try {
      store_.load(reader);
      const auto alpha = reader.value<float>();
      if (alpha != alpha_) {
        throw vn::Error("per: the checkpoint's priorities were raised to alpha " + text(alpha) +
                        ", this run's alpha is " + text(alpha_) + "; resume with the alpha it was saved with");
      }
      max_priority_ = reader.value<float>();
      samples_ = reader.value<std::int64_t>();
      if (!(max_priority_ > 0) || !std::isfinite(max_priority_) || samples_ < 0) {
        reader.corrupted("its largest priority or its count of samples is impossible");
      }
      std::vector<float> priorities(store_.capacity(), 0.0f);
      for (std::int64_t s = store_.first_serial(); s < store_.end_serial(); ++s) {
        const auto v = reader.value<float>();
        if (!(v > 0) || !std::isfinite(v)) reader.corrupted("a priority is not a positive number");
        priorities[store_.slot_of(s)] = v;
      }
      reader.finish();
      tree_.set_all(priorities);
    } catch (...) {
      store_.clear();
      tree_.set_all({});
      max_priority_ = 1;
      samples_ = 0;
      reader.throw_if_damaged();
      throw;
    }
  }

 private:
  // β of the k-th sample (from 0): β0 + (1 − β0)·min(1, k / beta_steps).
  double beta(std::int64_t k) const {
    return beta0_ + (1 - beta0_) * std::min(1.0, static_cast<double>(k) / static_cast<double>(beta_steps_));
  }

  vn::TransitionStore store_;
  vn::per::PriorityTree tree_;  // p^α by slot
  float alpha_;
  double beta0_;
  std::int64_t beta_steps_;
  float epsilon_;
  float max_priority_ = 1;    // largest p so far; new transitions enter with it
  std::int64_t samples_ = 0;  // sample() calls so far, for β
  std::vector<float> masses_, values_;
  std::vector<std::size_t> slots_;
  std::vector<std::int64_t> serials_;
};

}  // namespace

VN_PLUGIN(PrioritizedReplay, "per", "1.0.0",
          "prioritised experience replay (proportional, Schaul et al. 2016) with importance sampling")
