// er: experience replay (Lin 1992; Mnih et al. 2015): the last `capacity` transitions in
// the SDK's compact store, sampled uniformly with replacement.
#include <cstring>
#include <istream>
#include <ostream>
#include <vn/plugin.hpp>
#include <vn/transition_store.hpp>

namespace {

constexpr char kMagic[8] = {'V', 'N', 'E', 'R', 'v', '0', '0', '2'};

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

  void sample(int n, vn::Rng& rng, vn::Batch& out) override {
    if (n < 1 || static_cast<std::size_t>(n) > store_.size()) {
      throw vn::Error("er: cannot sample " + std::to_string(n) + " transitions from a buffer of " +
                      std::to_string(store_.size()));
    }
    serials_.resize(static_cast<std::size_t>(n));
    for (std::int64_t& serial : serials_) {
      serial = store_.first_serial() + static_cast<std::int64_t>(rng.below(store_.size()));
    }
    store_.gather(serials_, out);
    out.weights.setOnes(n);
  }

  void save(std::ostream& out) const override {
    out.write(kMagic, sizeof(kMagic));
    vn::CheckpointWriter writer(out);
    store_.save(writer);
    writer.finish();
  }

  void load(std::istream& in) override {
    char magic[sizeof(kMagic)];
    if (!in.read(magic, sizeof(magic)) || std::memcmp(magic, kMagic, 4) != 0) {
      throw vn::Error("er: the checkpoint is not an er buffer checkpoint; resume from one an er buffer wrote");
    }
    if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) {
      throw vn::Error("er: the checkpoint is in format " + std::string(magic + 4, 4) + ", this er reads " +
                      std::string(kMagic + 4, 4) + "; resume it with the version of VizNav that wrote it");
    }
    vn::CheckpointReader reader(in, "er");
    try {
      store_.load(reader);
      reader.finish();
    } catch (...) {
      store_.clear();
      throw;
    }
  }

 private:
  vn::TransitionStore store_;
  std::vector<std::int64_t> serials_;
};

}  // namespace

VN_PLUGIN(ExperienceReplay, "er", "2.0.0", "experience replay: a ring buffer sampled uniformly")
