// er: experience replay (Lin 1992; Mnih et al. 2015): the last `capacity` transitions in
// the SDK's compact store, sampled uniformly with replacement.
#include <vn/plugin.hpp>
#include <vn/transition_store.hpp>

namespace {

// The content version of er's checkpoint section.
constexpr std::uint32_t kCheckpointVersion = 3;

class ExperienceReplay final : public vn::ReplayBuffer {
 public:
  static vn::Schema schema() {
    return vn::Schema{}.integer("capacity", 100000, "transitions kept; the oldest is overwritten", {.min = 1});
  }

  ExperienceReplay(const vn::Params& p, const vn::Context& context)
      : store_(context.observation, context.action.size(), static_cast<std::size_t>(p.integer("capacity")), "er") {}

  void add(const vn::Transition& t) override { store_.add(t); }
  std::size_t size() const override { return store_.size(); }
  std::size_t capacity() const override { return store_.capacity(); }

  void draw(int n, const vn::Returns& returns, vn::Rng& rng, vn::Batch& out) override {
    if (n < 1 || static_cast<std::size_t>(n) > store_.size()) {
      throw vn::Error("er: cannot sample " + std::to_string(n) + " transitions from a buffer of " +
                      std::to_string(store_.size()));
    }
    serials_.resize(static_cast<std::size_t>(n));
    for (std::int64_t& serial : serials_) {
      serial = store_.first_serial() + static_cast<std::int64_t>(rng.below(store_.size()));
    }
    store_.gather(serials_, returns, out);
    out.weights.setOnes(n);
  }

  void save(std::ostream& out) const override {
    vn::CheckpointWriter writer(out, "er", kCheckpointVersion);
    store_.save(writer);
    writer.finish();
  }

  void load(std::istream& in) override {
    vn::CheckpointReader reader(in, "er", kCheckpointVersion);
    try {
      store_.load(reader);
      reader.finish();
    } catch (...) {
      store_.clear();
      reader.throw_if_damaged();
      throw;
    }
  }

 private:
  vn::TransitionStore store_;
  std::vector<std::int64_t> serials_;
};

}  // namespace

VN_PLUGIN(ExperienceReplay, "er", "2.0.0", "experience replay: a ring buffer sampled uniformly")
