// The seed streams of a run. Every part of a run draws from its own stream,
// vn::derive_seed(run.seed, stream, ...), so that a part added or changed never moves the
// numbers of another. Named once, here; a number, once given, is never reused.
#pragma once

#include <cstdint>

namespace vn::host::seed_stream {

inline constexpr std::uint64_t env = 1;             // the env's Context seed
inline constexpr std::uint64_t agent = 2;           // the agent's
inline constexpr std::uint64_t buffer = 3;          // the replay buffer's
inline constexpr std::uint64_t reward_terms = 4;    // each reward term's, by its index
inline constexpr std::uint64_t train_episodes = 5;  // a training episode's reset seed, by its index
inline constexpr std::uint64_t eval_episodes = 6;   // an evaluation episode's
inline constexpr std::uint64_t explore = 7;         // ε-greedy choices, random actions, noise
inline constexpr std::uint64_t learn = 8;           // the agent's learn() calls
inline constexpr std::uint64_t guide = 9;           // the exploration guide's Context seed
inline constexpr std::uint64_t train_worlds = 10;   // a training episode's world
// The agent's and the guide's begin_episode seed, derived from the episode's reset seed.
inline constexpr std::uint64_t episode_policy = 11;

}  // namespace vn::host::seed_stream
