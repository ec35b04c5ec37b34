#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include <vn/loader.hpp>

namespace vn::host {
namespace fs = std::filesystem;

void plugins_command(const std::vector<fs::path>& plugin_path) {
  const PluginFinder finder = PluginFinder::standard(plugin_path);
  std::vector<std::string> problems;
  auto plugins = finder.discover(&problems);
  std::sort(plugins.begin(), plugins.end(), [](const LoadedPlugin* a, const LoadedPlugin* b) {
    return std::pair(a->descriptor->kind, std::string(a->descriptor->name)) <
           std::pair(b->descriptor->kind, std::string(b->descriptor->name));
  });
  fmt::print("{:<7} {:<14} {:<8} {:<48} {}\n", "KIND", "NAME", "VERSION", "FILE", "DESCRIPTION");
  for (const LoadedPlugin* p : plugins) {
    const Descriptor& d = *p->descriptor;
    fmt::print("{:<7} {:<14} {:<8} {:<48} {}\n", to_string(d.kind), d.name, d.version, p->file.string(),
               d.description);
  }
  fmt::print("\nsearched: ");
  for (std::size_t i = 0; i < finder.search_path().size(); ++i) {
    fmt::print("{}{}", i ? ":" : "", finder.search_path()[i].string());
  }
  fmt::print("\n");
  for (const auto& problem : problems) fmt::print("skipped: {}\n", problem);
}

void plugins_show_command(const std::string& name, const std::vector<fs::path>& plugin_path) {
  const PluginFinder finder = PluginFinder::standard(plugin_path);
  std::vector<const LoadedPlugin*> matches;
  if (is_plugin_path(name)) {
    matches.push_back(&load_plugin(name));
  } else {
    for (const LoadedPlugin* p : finder.discover()) {
      if (p->descriptor->name == name) matches.push_back(p);
    }
  }
  if (matches.empty()) {
    throw Error("no plugin named '" + name + "' (vnhost plugins lists the plugins found and where it looked)");
  }
  for (const LoadedPlugin* p : matches) {
    const Descriptor& d = *p->descriptor;
    fmt::print("{} {} {} — {}\n{}\n\n", to_string(d.kind), d.name, d.version, d.description, p->file.string());
    if (p->schema.specs().empty()) fmt::print("  (no parameters)\n");
    for (const ParamSpec& s : p->schema.specs()) {
      std::string limits;
      if (s.range.min || s.range.max) {
        limits = fmt::format(" [{}, {}]", s.range.min ? fmt::format("{}", *s.range.min) : "-inf",
                             s.range.max ? fmt::format("{}", *s.range.max) : "inf");
      }
      fmt::print("  {:<20} {:<18} default {}{}\n      {}\n", s.name, to_string(s.type), to_string(s.default_value),
                 limits, s.doc);
    }
    fmt::print("\n");
  }
}

}  // namespace vn::host
