// The replay buffer agent checks learn from: transitions kept as they are, uniform
// sampling, and a record of what the agent sent back as priorities.
#pragma once

#include <vector>
#include <vn/plugin.hpp>

namespace vn::conform {

class MemoryBuffer final : public ReplayBuffer {
 public:
  MemoryBuffer(const ObservationSpec& spec, bool prioritized) : spec_(spec), prioritized_(prioritized) {}

  void add(const Transition& t) override {
    stored_.push_back({t.obs, t.action, t.reward, t.next_obs, t.terminated, t.terminated || t.truncated});
  }
  std::size_t size() const override { return stored_.size(); }
  std::size_t capacity() const override { return stored_.size() + 1000000; }


  bool prioritized() const override { return prioritized_; }
  void update_priorities(std::span<const std::int64_t> indices, std::span<const float> td_errors) override {
    sent_indices.assign(indices.begin(), indices.end());
    sent_errors.assign(td_errors.begin(), td_errors.end());
    ++updates;
  }

  void save(std::ostream&) const override {}
  void load(std::istream&) override {}

  std::vector<std::int64_t> sampled_indices;  // of the last sample
  std::vector<std::int64_t> sent_indices;     // of the last update_priorities
  std::vector<float> sent_errors;
  int updates = 0;

 protected:
  void draw(int n, const Returns& returns, Rng& rng, Batch& out) override;

 private:
  struct Stored {
    Observation obs;
    Eigen::VectorXf action;
    float reward;
    Observation next_obs;
    bool terminated;
    bool ends;  // the last of its episode: terminated or truncated
  };
  ObservationSpec spec_;
  bool prioritized_;
  std::vector<Stored> stored_;
};

}  // namespace vn::conform
