// Checks every plugin passes, whatever its kind.
#include <gtest/gtest.h>

#include <regex>
#include <vn/params_yaml.hpp>

#include "conform.hpp"

namespace vn::conform {
namespace {

TEST(Plugin, DescriptorIsComplete) {
  const Descriptor& d = *plugin().descriptor;
  EXPECT_EQ(d.abi_version, VN_PLUGIN_ABI_VERSION);
  EXPECT_TRUE(std::regex_match(d.name, std::regex("[a-z][a-z0-9_]*")))
      << "name '" << d.name << "' must be lower_case_with_underscores";
  EXPECT_TRUE(std::regex_match(d.version, std::regex(R"(\d+\.\d+\.\d+([-+][0-9A-Za-z.-]+)?)")))
      << "version '" << d.version << "' is not a semantic version (MAJOR.MINOR.PATCH)";
  const std::string description = d.description;
  EXPECT_FALSE(description.empty()) << "the description is empty";
  EXPECT_EQ(description.find('\n'), std::string::npos) << "the description must be one line";
  EXPECT_EQ(plugin().file.filename().string(), std::string(to_string(d.kind)) + "_" + d.name + ".so")
      << "vnhost finds a plugin by its file name <kind>_<name>.so (vn_add_plugin names it so)";
}

TEST(Plugin, EverySchemaEntryIsDocumentedAndItsDefaultValid) {
  for (const ParamSpec& spec : plugin().schema.specs()) {
    EXPECT_FALSE(spec.doc.empty()) << "parameter '" << spec.name << "' has no doc";
    EXPECT_FALSE(spec.check(spec.default_value).has_value()) << "default of '" << spec.name << "' is invalid";
  }
}

TEST(Plugin, ConstructsFromDefaults) {
  EXPECT_NO_THROW({
    Plugin* made = plugin().descriptor->create(params(), Context{logger(), 7, observation_spec(), action_spec()});
    delete made;
  });
}

// A misspelt parameter must stop a run, naming the key and the parameter it resembles.
TEST(Plugin, MisspeltParameterIsRejectedByNameWithASuggestion) {
  const auto& specs = plugin().schema.specs();
  const std::string known = specs.empty() ? "" : specs.front().name;
  const std::string typo = specs.empty() ? "surely_not_a_parameter" : known + "x";
  YAML::Node map(YAML::NodeType::Map);
  map[typo] = 1;
  try {
    params_from_yaml(map, "params", plugin().schema, [](const std::string& p) { return p; }, "the plugin", "");
    ADD_FAILURE() << "the unknown parameter '" << typo << "' was accepted";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("unknown parameter '" + typo + "'"), std::string::npos) << message;
    const std::string hint = specs.empty() ? "it takes no keys" : "did you mean '" + known + "'?";
    EXPECT_NE(message.find(hint), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace vn::conform
