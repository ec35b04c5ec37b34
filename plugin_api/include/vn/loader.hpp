// Finding and loading plugin .so files (Boost.DLL), and making objects from them: what
// vnhost and vn-conform do with a plugin, for any program that hosts plugins.
//
// Search order for a plugin named in a config: the config's plugin_path, then the folders
// of VN_PLUGIN_PATH (colon-separated), then the plugin folder next to vnhost
// (<bin>/../lib/viznav/plugins). A plugin of kind K named N lives in K_N.so; a config may
// also name the .so by path.
#pragma once

#include <boost/dll/shared_library.hpp>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>
#include <vn/error.hpp>
#include <vn/plugin.hpp>

namespace vn {

struct LoadedPlugin {
  std::filesystem::path file;
  boost::dll::shared_library library;
  std::shared_ptr<const Descriptor> descriptor;  // keeps `library` loaded
  Schema schema;
};

// Loads one .so and checks, in this order, that it is whole (not cut short), that it is a
// shared library, that it is a VizNav plugin, its ABI version, and its Eigen alignment. Throws vn::Error saying which
// and what to do. Loaded libraries stay loaded until the process ends.
const LoadedPlugin& load_plugin(const std::filesystem::path& file);

// A plugin named with a '/' or ending in .so is a path to its file, not a name.
bool is_plugin_path(const std::string& name);

class PluginFinder {
 public:
  explicit PluginFinder(std::vector<std::filesystem::path> search_path);

  // The folders searched: `extra` first, then VN_PLUGIN_PATH, then the shipped folder.
  static PluginFinder standard(const std::vector<std::filesystem::path>& extra = {});

  // The plugin of `kind` called `name_or_path`; a name containing '/' or ending in .so is
  // a path, relative to `base_dir`.
  const LoadedPlugin& find(Kind kind, const std::string& name_or_path,
                           const std::filesystem::path& base_dir = {}) const;

  // Every plugin in the search path, the first of each kind and name; files that do not
  // load are reported through `problems`.
  std::vector<const LoadedPlugin*> discover(std::vector<std::string>* problems = nullptr) const;

  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

 private:
  std::vector<std::filesystem::path> search_path_;
};

// Makes the plugin's object. Its deleter holds the library, so the library is never
// unloaded while the object lives.
// "threw something that is not a std::exception from <call>...": what a host says of a
// plugin that throws an int or a string literal, which it cannot read.
inline std::string non_standard_exception(const std::string& call) {
  return "threw something that is not a std::exception from " + call +
         " (an int, a string literal?); a plugin throws vn::Error with a message";
}

// Runs `call` into a plugin: what it throws that is not a std::exception becomes a vn::Error
// naming `who` ("agent 'td3'") and the call ("learn()"), instead of ending the host in std::terminate.
template <class F>
decltype(auto) plugin_call(const std::string& who, const char* call, F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const std::exception&) {
    throw;
  } catch (...) {
    throw Error(who + " " + non_standard_exception(call));
  }
}

template <class Interface>
std::shared_ptr<Interface> create(const LoadedPlugin& plugin, const Params& params, const Context& context) {
  static_assert(std::is_base_of_v<Plugin, Interface>);
  Plugin* object = plugin_call(plugin.file.string() + ": plugin '" + plugin.descriptor->name + "'", "its constructor",
                               [&] { return plugin.descriptor->create(params, context); });
  // The descriptor's kind was checked against Interface by find(); VN_PLUGIN makes an
  // object of the class the kind was deduced from.
  return std::shared_ptr<Interface>(static_cast<Interface*>(object),
                                    [library = plugin.library](Interface* p) { delete p; });
}

template <class Interface>
constexpr Kind kind_of_interface() {
  if constexpr (std::is_same_v<Interface, Environment>)
    return Kind::env;
  else if constexpr (std::is_same_v<Interface, Agent>)
    return Kind::agent;
  else if constexpr (std::is_same_v<Interface, ReplayBuffer>)
    return Kind::buffer;
  else
    return Kind::reward;
}

}  // namespace vn
