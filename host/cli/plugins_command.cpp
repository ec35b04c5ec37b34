// vnhost plugins: the table of plugins found; vnhost plugins show NAME: one plugin's whole
// contract (params, and what it declares once built), as text or JSON.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/plugin_contract.hpp"

namespace vn::host {
namespace fs = std::filesystem;
namespace {

using Json = nlohmann::ordered_json;

// Column widths that fit the longest entry: paths and names have no length a fixed width
// could promise.
std::size_t widest(std::size_t header, const std::vector<std::string>& entries) {
  std::size_t w = header;
  for (const auto& e : entries) w = std::max(w, e.size());
  return w;
}

std::string limits_text(const ParamSpec& s) {
  if (!s.range.min && !s.range.max) return "";
  return fmt::format(" [{}, {}]", s.range.min ? fmt::format("{}", *s.range.min) : "-inf",
                     s.range.max ? fmt::format("{}", *s.range.max) : "inf");
}

std::string image_text(const ImageSpec& image, const std::string& what) {
  if (!image.present()) return "none";
  return fmt::format("{}×{} (width × height), {} channel{}, {}", image.width, image.height, image.channels,
                     image.channels == 1 ? "" : "s", what);
}

std::string joined(const std::vector<std::string>& words) {
  return words.empty() ? "none" : fmt::format("{}", fmt::join(words, ", "));
}

// "its defaults", or the values the --set changed: "width=32, depth=false".
std::string built_with(const std::vector<std::string>& sets) {
  return sets.empty() ? "its defaults" : fmt::format("{}", fmt::join(sets, ", "));
}

void print_params(const LoadedPlugin& p) {
  const auto& specs = p.schema.specs();
  if (specs.empty()) {
    fmt::print("parameters: none\n");
    return;
  }
  std::vector<std::string> names, types;
  for (const ParamSpec& s : specs) {
    names.push_back(s.name);
    types.emplace_back(to_string(s.type));
  }
  const std::size_t name_w = widest(0, names), type_w = widest(0, types);
  fmt::print("parameters:\n");
  for (const ParamSpec& s : specs) {
    fmt::print("  {:<{}}  {:<{}}  default {}{}\n      {}\n", s.name, name_w, to_string(s.type), type_w,
               to_string(s.default_value), limits_text(s), s.doc);
  }
}

void print_contract(const LoadedPlugin& p, const PluginContract& c, const std::vector<std::string>& sets) {
  switch (p.descriptor->kind) {
    case Kind::env: {
      const ObservationSpec& o = c.observation;
      fmt::print("\nbuilt with {}, it declares:\n", built_with(sets));
      fmt::print("  rgb image    {}\n", image_text(o.rgb, "bytes 0-255"));
      fmt::print("  depth image  {}\n", image_text(o.depth, fmt::format("metres in [0, {}]", o.depth_max)));
      fmt::print("  features     {}\n", o.feature_names.size());
      for (std::size_t i = 0; i < o.feature_names.size(); ++i) fmt::print("    {:>3}  {}\n", i, o.feature_names[i]);
      fmt::print("  actions      {}, each within [low, high]\n", c.action.names.size());
      const std::size_t w = widest(0, c.action.names);
      for (int i = 0; i < c.action.size(); ++i) {
        fmt::print("    {:>3}  {:<{}}  [{}, {}]\n", i, c.action.names[i], w, c.action.low[i], c.action.high[i]);
      }
      fmt::print("  signals      {}\n", joined(c.signals));
      break;
    }
    case Kind::reward:
      fmt::print("\nbuilt with {}, it reads the signals: {}\n", built_with(sets), joined(c.signals));
      break;
    case Kind::agent:
    case Kind::buffer:
      fmt::print("\nbuilt with {} for env '{}'s specs (--env NAME for another's), ", built_with(sets), c.specs_env);
      if (!c.build_error.empty()) {
        fmt::print("it refused them: {}\n", c.build_error);
      } else if (p.descriptor->kind == Kind::buffer) {
        fmt::print("it samples {}\n", c.prioritized ? "by priority (prioritised replay)" : "uniformly");
      } else if (c.learn_stats.empty()) {
        fmt::print("it learns nothing (learn() reports no statistics; a run writes no learn.csv)\n");
      } else {
        fmt::print("it learns; learn() reports {} (learn.csv)\n", joined(c.learn_stats));
      }
      break;
  }
}

Json param_value_json(const ParamValue& value) {
  return std::visit([](const auto& v) { return Json(v); }, value);
}

Json image_json(const ImageSpec& image) {
  if (!image.present()) return nullptr;
  return {{"width", image.width}, {"height", image.height}, {"channels", image.channels}};
}

Json plugin_json(const LoadedPlugin& p, const PluginContract& c) {
  const Descriptor& d = *p.descriptor;
  Json j = {{"kind", to_string(d.kind)},
            {"name", d.name},
            {"version", d.version},
            {"description", d.description},
            {"file", p.file.string()}};
  Json params = Json::array();
  for (const ParamSpec& s : p.schema.specs()) {
    Json param = {
        {"name", s.name}, {"type", to_string(s.type)}, {"default", param_value_json(s.default_value)}, {"doc", s.doc}};
    // Limits are kept as doubles; an integer parameter's are integers.
    const bool integral =
        s.type == ParamType::integer || s.type == ParamType::integer_list || s.type == ParamType::integer_table;
    auto limit = [&](double x) { return integral ? Json(static_cast<std::int64_t>(x)) : Json(x); };
    if (s.range.min) param["min"] = limit(*s.range.min);
    if (s.range.max) param["max"] = limit(*s.range.max);
    if (!s.choices.empty()) param["choices"] = s.choices;
    params.push_back(param);
  }
  j["params"] = params;
  Json built = Json::object();
  for (const auto& [name, value] : c.params.values()) built[name] = param_value_json(value);
  j["built_with"] = built;
  switch (d.kind) {
    case Kind::env: {
      const ObservationSpec& o = c.observation;
      j["observation"] = {{"rgb", image_json(o.rgb)},
                          {"depth", image_json(o.depth)},
                          {"depth_max", o.depth_max},
                          {"features", o.feature_names}};
      Json actions = Json::array();
      for (int i = 0; i < c.action.size(); ++i) {
        actions.push_back({{"name", c.action.names[i]}, {"low", c.action.low[i]}, {"high", c.action.high[i]}});
      }
      j["actions"] = actions;
      j["signals"] = c.signals;
      break;
    }
    case Kind::reward:
      j["required_signals"] = c.signals;
      break;
    case Kind::agent:
    case Kind::buffer:
      j["specs_env"] = c.specs_env;
      if (!c.build_error.empty()) {
        j["build_error"] = c.build_error;
      } else if (d.kind == Kind::agent) {
        j["learns"] = !c.learn_stats.empty();
        j["learn_stats"] = c.learn_stats;
      } else {
        j["prioritized"] = c.prioritized;
      }
      break;
  }
  return j;
}

// The plugins called `name` (one per kind at most), or the plugin at that path.
std::vector<const LoadedPlugin*> plugins_named(const std::string& name, const PluginFinder& finder) {
  if (is_plugin_path(name)) return {&load_plugin(name)};
  std::vector<const LoadedPlugin*> matches;
  std::vector<std::string> names;
  for (const LoadedPlugin* p : finder.discover()) {
    if (p->descriptor->name == name) matches.push_back(p);
    names.push_back(p->descriptor->name);
  }
  if (matches.empty()) {
    const std::string close = closest_match(name, names);
    throw Error("no plugin named '" + name + "'" + (close.empty() ? "" : "; did you mean '" + close + "'?") +
                " (vnhost plugins lists the plugins found and where it looked)");
  }
  return matches;
}

}  // namespace

void plugins_command(const std::vector<fs::path>& plugin_path) {
  const PluginFinder finder = PluginFinder::standard(plugin_path);
  std::vector<std::string> problems;
  auto plugins = finder.discover(&problems);
  std::sort(plugins.begin(), plugins.end(), [](const LoadedPlugin* a, const LoadedPlugin* b) {
    return std::pair(a->descriptor->kind, std::string(a->descriptor->name)) <
           std::pair(b->descriptor->kind, std::string(b->descriptor->name));
  });
  std::vector<std::string> kinds, names, versions, files;
  for (const LoadedPlugin* p : plugins) {
    kinds.emplace_back(to_string(p->descriptor->kind));
    names.emplace_back(p->descriptor->name);
    versions.emplace_back(p->descriptor->version);
    files.push_back(p->file.string());
  }
  const std::size_t kind_w = widest(4, kinds), name_w = widest(4, names), version_w = widest(7, versions),
                    file_w = widest(4, files);
  auto row = [&](std::string_view kind, std::string_view name, std::string_view version, std::string_view file,
                 std::string_view description) {
    fmt::print("{:<{}}  {:<{}}  {:<{}}  {:<{}}  {}\n", kind, kind_w, name, name_w, version, version_w, file, file_w,
               description);
  };
  row("KIND", "NAME", "VERSION", "FILE", "DESCRIPTION");
  for (std::size_t i = 0; i < plugins.size(); ++i) {
    row(kinds[i], names[i], versions[i], files[i], plugins[i]->descriptor->description);
  }
  fmt::print("\nsearched: ");
  for (std::size_t i = 0; i < finder.search_path().size(); ++i) {
    fmt::print("{}{}", i ? ":" : "", finder.search_path()[i].string());
  }
  fmt::print("\n");
  for (const auto& problem : problems) fmt::print("skipped: {}\n", problem);
}

void plugins_show_command(const PluginsShowOptions& options) {
  const PluginFinder finder = PluginFinder::standard(options.plugin_path);
  const std::vector<const LoadedPlugin*> matches = plugins_named(options.name, finder);
  // Everything is built before anything is printed, so a bad --set prints only its error.
  std::vector<PluginContract> contracts;
  for (const LoadedPlugin* p : matches) {
    contracts.push_back(read_contract(*p, params_from_sets(*p, options.sets), finder, options.env));
  }
  if (options.json) {
    Json all = Json::array();
    for (std::size_t i = 0; i < matches.size(); ++i) all.push_back(plugin_json(*matches[i], contracts[i]));
    // One object for one plugin; a list only when a name is shared by plugins of two kinds.
    std::cout << (all.size() == 1 ? all[0] : all).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return;
  }
  for (std::size_t i = 0; i < matches.size(); ++i) {
    const LoadedPlugin& p = *matches[i];
    const Descriptor& d = *p.descriptor;
    fmt::print("{} {} {} — {}\n{}\n\n", to_string(d.kind), d.name, d.version, d.description, p.file.string());
    print_params(p);
    print_contract(p, contracts[i], options.sets);
    fmt::print("\n");
  }
}

}  // namespace vn::host
