// er: experience replay (Lin 1992; Mnih et al. 2015): a ring buffer of the last
// `capacity` transitions, sampled uniformly with replacement.
#include <cstring>
#include <istream>
#include <ostream>
#include <vn/plugin.hpp>

namespace {

constexpr char kMagic[8] = {'V', 'N', 'E', 'R', 'v', '0', '0', '1'};

class ExperienceReplay final : public vn::ReplayBuffer {
 public:
  static vn::Schema schema() {
    return vn::Schema{}.integer("capacity", 100000, "transitions kept; the oldest is overwritten", {.min = 1});
  }

  ExperienceReplay(const vn::Params& p, const vn::Context& context)
      : capacity_(static_cast<std::size_t>(p.integer("capacity"))), spec_(context.observation) {
    const auto n = static_cast<Eigen::Index>(capacity_);
    features_.resize(spec_.features(), n);
    next_features_.resize(spec_.features(), n);
    rgb_.resize(static_cast<Eigen::Index>(spec_.rgb.size()), n);
    next_rgb_.resize(rgb_.rows(), n);
    depth_.resize(static_cast<Eigen::Index>(spec_.depth.size()), n);
    next_depth_.resize(depth_.rows(), n);
    actions_.resize(context.action.size(), n);
    rewards_.resize(n);
    terminated_.resize(n);
  }

  void add(const vn::Transition& t) override {
    const auto i = static_cast<Eigen::Index>(next_);
    features_.col(i) = t.obs.features;
    next_features_.col(i) = t.next_obs.features;
    if (rgb_.rows()) {
      std::memcpy(rgb_.col(i).data(), t.obs.rgb.data.data(), rgb_.rows());
      std::memcpy(next_rgb_.col(i).data(), t.next_obs.rgb.data.data(), rgb_.rows());
    }
    if (depth_.rows()) {
      depth_.col(i) = Eigen::Map<const Eigen::VectorXf>(t.obs.depth.data.data(), depth_.rows());
      next_depth_.col(i) = Eigen::Map<const Eigen::VectorXf>(t.next_obs.depth.data.data(), depth_.rows());
    }
    actions_.col(i) = t.action;
    rewards_[i] = t.reward;
    terminated_[i] = t.terminated ? 1.0f : 0.0f;
    next_ = (next_ + 1) % capacity_;
    size_ = std::min(size_ + 1, capacity_);
  }

  std::size_t size() const override { return size_; }
  std::size_t capacity() const override { return capacity_; }

  void sample(int n, vn::Rng& rng, vn::Batch& out) override {
    if (n < 1 || static_cast<std::size_t>(n) > size_) {
      throw vn::Error("er: cannot sample " + std::to_string(n) + " transitions from a buffer of " +
                      std::to_string(size_));
    }
    out.features.resize(features_.rows(), n);
    out.next_features.resize(features_.rows(), n);
    out.rgb.resize(rgb_.rows(), n);
    out.next_rgb.resize(rgb_.rows(), n);
    out.depth.resize(depth_.rows(), n);
    out.next_depth.resize(depth_.rows(), n);
    out.actions.resize(actions_.rows(), n);
    out.rewards.resize(n);
    out.terminated.resize(n);
    out.weights.setOnes(n);
    out.indices.resize(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      const auto i = static_cast<Eigen::Index>(rng.below(size_));
      out.indices[static_cast<std::size_t>(k)] = i;
      out.features.col(k) = features_.col(i);
      out.next_features.col(k) = next_features_.col(i);
      if (rgb_.rows()) {
        out.rgb.col(k) = rgb_.col(i).cast<float>() * (1.0f / 255);
        out.next_rgb.col(k) = next_rgb_.col(i).cast<float>() * (1.0f / 255);
      }
      if (depth_.rows()) {
        out.depth.col(k) = depth_.col(i);
        out.next_depth.col(k) = next_depth_.col(i);
      }
      out.actions.col(k) = actions_.col(i);
      out.rewards[k] = rewards_[i];
      out.terminated[k] = terminated_[i];
    }
  }

  void save(std::ostream& out) const override {
    out.write(kMagic, sizeof(kMagic));
    const std::uint64_t header[3] = {capacity_, size_, next_};
    out.write(reinterpret_cast<const char*>(header), sizeof(header));
    auto write = [&](const auto& m) {
      out.write(reinterpret_cast<const char*>(m.data()), static_cast<std::streamsize>(m.size() * sizeof(*m.data())));
    };
    write(features_), write(next_features_), write(rgb_), write(next_rgb_), write(depth_), write(next_depth_);
    write(actions_), write(rewards_), write(terminated_);
  }

  void load(std::istream& in) override {
    char magic[sizeof(kMagic)];
    std::uint64_t header[3];
    if (!in.read(magic, sizeof(magic)) || std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) {
      throw vn::Error("er: not an er buffer checkpoint");
    }
    if (!in.read(reinterpret_cast<char*>(header), sizeof(header)) || header[0] != capacity_) {
      throw vn::Error("er: checkpoint is truncated or holds a buffer of another capacity");
    }
    auto read = [&](auto& m) {
      if (!in.read(reinterpret_cast<char*>(m.data()), static_cast<std::streamsize>(m.size() * sizeof(*m.data())))) {
        throw vn::Error("er: checkpoint is truncated");
      }
    };
    read(features_), read(next_features_), read(rgb_), read(next_rgb_), read(depth_), read(next_depth_);
    read(actions_), read(rewards_), read(terminated_);
    size_ = header[1];
    next_ = header[2];
  }

 private:
  using Bytes = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic>;
  std::size_t capacity_;
  vn::ObservationSpec spec_;
  std::size_t size_ = 0, next_ = 0;
  Eigen::MatrixXf features_, next_features_, depth_, next_depth_, actions_;
  Bytes rgb_, next_rgb_;
  Eigen::VectorXf rewards_, terminated_;
};

}  // namespace

VN_PLUGIN(ExperienceReplay, "er", "1.0.0", "experience replay: a ring buffer sampled uniformly")
