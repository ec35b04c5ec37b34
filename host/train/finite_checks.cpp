#include "train/finite_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vn/error.hpp>

namespace vn::host {
namespace {

// In warn mode, the first this many non-finite values are logged; then one line says the
// rest are not.
constexpr int kWarnings = 10;

}  // namespace

FiniteChecks::FiniteChecks(const Experiment& ex)
    : ex_(ex),
      features_(ex.env->observation_spec().feature_names),
      signals_(ex.env->signal_names()),
      stat_names_(ex.agent->stat_names()),
      env_("env '" + ex.spec.env.resolved_plugin() + "'"),
      agent_("agent '" + ex.spec.agent.resolved_plugin() + "'"),
      guide_("exploration guide '" + (ex.spec.guide ? ex.spec.guide->resolved_plugin() : "") + "'"),
      buffer_("buffer '" + ex.spec.buffer.resolved_plugin() + "'") {
  for (std::size_t i = 0; i < ex.rewards.size(); ++i) {
    reward_plugins_.push_back(ex.spec.rewards[i].term.resolved_plugin());
    reward_labels_.push_back("reward term '" + ex.rewards[i].name + "' (plugin '" + reward_plugins_[i] + "')");
  }
}

void FiniteChecks::found(const std::string& what, double value) {
  const std::string where =
      fmt::format("{} episode {}, step {}", evaluating_ ? "evaluation" : "training", episode_, step_);
  if (ex_.spec.run.stop_on_non_finite) {
    throw Error(
        fmt::format("{}: {} = {}: the run stops here (run.on_non_finite: error); the episodes before it and "
                    "the last checkpoint are kept",
                    where, what, value));
  }
  if (!ex_.log || warned_ > kWarnings) return;
  if (++warned_ <= kWarnings) {
    ex_.log->log(Logger::Level::warn,
                 fmt::format("{}: {} = {} (run.on_non_finite: warn, going on)", where, what, value));
  } else {
    ex_.log->log(Logger::Level::warn, "more non-finite values follow; they are not reported");
  }
}

void FiniteChecks::env_wrote(const EnvStep& out, const char* call) {
  for (Eigen::Index i = 0; i < out.obs.features.size(); ++i) {
    if (!std::isfinite(out.obs.features[i])) {
      found(fmt::format("{} wrote feature {} in {}()", env_, features_[static_cast<std::size_t>(i)], call),
            out.obs.features[i]);
    }
  }
  for (std::size_t i = 0; i < out.signals.size(); ++i) {
    if (!std::isfinite(out.signals[i]))
      found(fmt::format("{} wrote signal {} in {}()", env_, signals_[i], call), out.signals[i]);
  }
  const auto& depth = out.obs.depth.data;
  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (!std::isfinite(depth[i])) {
      found(fmt::format("{} wrote depth pixel {} in {}()", env_, i, call), depth[i]);
      break;  // one line for an image, not one per pixel
    }
  }
}

void FiniteChecks::action(const Eigen::VectorXf& action, const std::string& who) {
  for (Eigen::Index i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i]))
      found(fmt::format("{} chose action {}", who, ex_.env->action_spec().names[static_cast<std::size_t>(i)]),
            action[i]);
  }
}

void FiniteChecks::reward_term(std::size_t term, double value) {
  if (!std::isfinite(value)) {
    found(fmt::format("reward term '{}' (plugin '{}') returned", ex_.rewards[term].name, reward_plugins_[term]), value);
  }
}

void FiniteChecks::reward(double weighted_sum) {
  if (!std::isfinite(weighted_sum))
    found("the weighted reward (Eq. 12: Σ weight × term; check rewards.*.weight)", weighted_sum);
}

void FiniteChecks::learn_stats(const std::vector<double>& stats) {
  for (std::size_t i = 0; i < stats.size(); ++i) {
    if (!std::isfinite(stats[i])) found(fmt::format("{}'s learn() reported {}", agent_, stat_names_[i]), stats[i]);
  }
}

}  // namespace vn::host
