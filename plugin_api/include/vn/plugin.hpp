// The one header a plugin includes: the four interfaces, the descriptor every plugin
// exports, and VN_PLUGIN, the macro that exports it.
//
//   class MyEnv final : public vn::Environment {
//    public:
//     static vn::Schema schema();
//     MyEnv(const vn::Params& params, const vn::Context& context);
//     ...
//   };
//   VN_PLUGIN(MyEnv, "my_env", "1.0.0", "One line on what it is")
#pragma once

#include <boost/dll/alias.hpp>
#include <type_traits>
#include <vn/agent.hpp>
#include <vn/environment.hpp>
#include <vn/error.hpp>
#include <vn/params.hpp>
#include <vn/plugin_base.hpp>
#include <vn/replay_buffer.hpp>
#include <vn/reward_term.hpp>

// Bumped whenever a type a plugin shares with the host changes layout or meaning.
// 2: Environment::top_down_map (a new virtual, so every env's vtable changed).
// 3: Environment::select_world (a new virtual: a world per episode).
// 4: Agent::begin_episode (a new virtual: a policy's per-episode state).
// 5: ReplayBuffer::draw in place of a virtual sample, with n-step Returns and
//    Batch::discounts (a new field); Environment::set_difficulty (a new virtual).
#define VN_PLUGIN_ABI_VERSION 5

namespace vn {

struct Descriptor {
  int abi_version;
  // Eigen's allocation alignment: a plugin and the host must agree on it, or an Eigen
  // object allocated on one side and freed on the other corrupts the heap.
  int eigen_max_align_bytes;
  Kind kind;
  const char* name;
  const char* version;      // semantic version of the plugin
  const char* description;  // one line
  Schema (*schema)();
  // Makes an object of `kind`'s interface; the host owns it.
  Plugin* (*create)(const Params& params, const Context& context);
};

template <class T>
constexpr Kind kind_of() {
  static_assert(std::is_base_of_v<Environment, T> || std::is_base_of_v<Agent, T> ||
                    std::is_base_of_v<ReplayBuffer, T> || std::is_base_of_v<RewardTerm, T>,
                "a plugin class derives from vn::Environment, vn::Agent, vn::ReplayBuffer or vn::RewardTerm");
  if constexpr (std::is_base_of_v<Environment, T>) return Kind::env;
  else if constexpr (std::is_base_of_v<Agent, T>) return Kind::agent;
  else if constexpr (std::is_base_of_v<ReplayBuffer, T>) return Kind::buffer;
  else return Kind::reward;
}

}  // namespace vn

// Exports two symbols: the ABI version on its own, which the host reads before anything
// else, and the descriptor.
#define VN_PLUGIN(Class, Name, Version, Description)                                      \
  namespace vn_plugin_export {                                                            \
  extern const int abi_version;                                                           \
  const int abi_version = VN_PLUGIN_ABI_VERSION;                                          \
  extern const ::vn::Descriptor descriptor;                                               \
  const ::vn::Descriptor descriptor{                                                      \
      VN_PLUGIN_ABI_VERSION,                                                              \
      EIGEN_MAX_ALIGN_BYTES,                                                              \
      ::vn::kind_of<Class>(),                                                             \
      Name,                                                                               \
      Version,                                                                            \
      Description,                                                                        \
      &Class::schema,                                                                     \
      [](const ::vn::Params& params, const ::vn::Context& context) -> ::vn::Plugin* {     \
        return new Class(params, context);                                                \
      }};                                                                                 \
  }                                                                                       \
  BOOST_DLL_ALIAS(vn_plugin_export::abi_version, vn_plugin_abi_version)                   \
  BOOST_DLL_ALIAS(vn_plugin_export::descriptor, vn_plugin_descriptor)
