// What every plugin object is, and what it is given when it is made.
#pragma once

#include <cstdint>
#include <string>
#include <vn/logger.hpp>
#include <vn/spaces.hpp>

namespace vn {

enum class Kind { env, agent, buffer, reward };

inline const char* to_string(Kind kind) {
  switch (kind) {
    case Kind::env: return "env";
    case Kind::agent: return "agent";
    case Kind::buffer: return "buffer";
    case Kind::reward: return "reward";
  }
  return "unknown";
}

class Plugin {
 public:
  virtual ~Plugin() = default;
};

// What the host hands a plugin's factory besides its parameters. Agents and buffers get
// the specs of the env they work with; an env or a reward term gets them empty.
// `log` outlives the plugin: a plugin may keep it.
struct Context {
  Logger& log;
  std::uint64_t seed;  // derived from run.seed, different for every component
  ObservationSpec observation;
  ActionSpec action;
};

}  // namespace vn
