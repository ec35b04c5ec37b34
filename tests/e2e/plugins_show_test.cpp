// vnhost plugins show: a plugin's whole contract as a user reads it, built with its
// defaults or with --set, as text and as JSON; and the plugin table's columns.
//
// The expected numbers are the env's documented defaults (vnhost plugins show lists them):
// a 64 × 64 camera, depth_max 100 m, command limits max_pitch = max_roll = max_yaw =
// 0.785398 rad with the throttle's change within ±0.5, and the 18 features of Eq. (5).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <set>

#include "plugin_test_support.hpp"
#include "run_vnhost.hpp"

namespace {
namespace fs = std::filesystem;
using vn::test::lines_of;
using vn::test::run_vnhost;

const std::vector<std::string> kEq5Features = {
    "angular_velocity_n", "angular_velocity_e", "angular_velocity_d", "linear_acceleration_n", "linear_acceleration_e",
    "linear_acceleration_d", "orientation_w", "orientation_x", "orientation_y", "orientation_z", "position_n",
    "position_e", "position_d", "destination_n", "destination_e", "destination_d", "remaining_distance",
    "angle_to_destination"};

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(PluginsShow, EnvShowsItsImagesFeaturesActionsAndSignalsFromItsDefaults) {
  const auto shown = run_vnhost("plugins show neighborhood");
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  const std::string& out = shown.out;
  EXPECT_TRUE(has(out, "built with its defaults, it declares:")) << out;
  EXPECT_TRUE(has(out, "  rgb image    64×64 (width × height), 3 channels, bytes 0-255\n")) << out;
  EXPECT_TRUE(has(out, "  depth image  64×64 (width × height), 1 channel, metres in [0, 100]\n")) << out;
  EXPECT_TRUE(has(out, "  features     18\n")) << out;
  for (std::size_t i = 0; i < kEq5Features.size(); ++i) {
    EXPECT_TRUE(has(out, fmt::format("    {:>3}  {}\n", i, kEq5Features[i]))) << kEq5Features[i] << "\n" << out;
  }
  EXPECT_TRUE(has(out, "  actions      4, each within [low, high]\n")) << out;
  EXPECT_TRUE(has(out, "      0  delta_pitch     [-0.785398, 0.785398]\n")) << out;
  EXPECT_TRUE(has(out, "      2  delta_yaw       [-0.785398, 0.785398]\n")) << out;
  EXPECT_TRUE(has(out, "      3  delta_throttle  [-0.5, 0.5]\n")) << out;
  EXPECT_TRUE(has(out, "  signals      collided, min_depth, remaining_distance, prev_remaining_distance, angle_to_goal, "
                       "step, reached, out_of_bounds, altitude\n"))
      << out;
  // The params come first, as before.
  EXPECT_LT(out.find("parameters:"), out.find("built with"));
  EXPECT_TRUE(has(out, "default 64 [1, 1024]")) << out;
}

TEST(PluginsShow, SetChangesWhatTheEnvDeclares) {
  const auto shown = run_vnhost("plugins show neighborhood --set width=32 --set depth=false --set action_mode=absolute");
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  const std::string& out = shown.out;
  EXPECT_TRUE(has(out, "built with width=32, depth=false, action_mode=absolute, it declares:")) << out;
  EXPECT_TRUE(has(out, "  rgb image    32×64 (width × height), 3 channels")) << out;
  EXPECT_TRUE(has(out, "  depth image  none\n")) << out;
  // Absolute commands: the throttle itself, in [0, 1].
  EXPECT_TRUE(has(out, "      3  throttle  [0, 1]\n")) << out;
}

TEST(PluginsShow, RewardTermShowsTheSignalsItReads) {
  const auto collision = run_vnhost("plugins show collision");
  ASSERT_EQ(collision.exit_code, 0) << collision.err;
  EXPECT_TRUE(has(collision.out, "it reads the signals: collided, min_depth")) << collision.out;

  const auto env_reward = run_vnhost("plugins show env_reward");
  ASSERT_EQ(env_reward.exit_code, 0) << env_reward.err;
  EXPECT_TRUE(has(env_reward.out, "it reads the signals: reward\n")) << env_reward.out;
  const auto renamed = run_vnhost("plugins show env_reward --set signal=cost");
  ASSERT_EQ(renamed.exit_code, 0) << renamed.err;
  EXPECT_TRUE(has(renamed.out, "built with signal=cost, it reads the signals: cost\n")) << renamed.out;
}

TEST(PluginsShow, AgentSaysWhetherItLearnsAndBufferWhetherItIsPrioritised) {
  const auto td3 = run_vnhost("plugins show td3");
  ASSERT_EQ(td3.exit_code, 0) << td3.err;
  EXPECT_TRUE(has(td3.out, "for env 'pendulum's specs")) << td3.out;
  EXPECT_TRUE(has(td3.out, "it learns; learn() reports critic_loss, actor_loss, q1_mean, target_mean, "
                           "actor_saturation (learn.csv)"))
      << td3.out;

  const auto random = run_vnhost("plugins show random");
  ASSERT_EQ(random.exit_code, 0) << random.err;
  EXPECT_TRUE(has(random.out, "it learns nothing")) << random.out;

  // The pilot flies drone worlds only: it refuses the pendulum's specs, and says why.
  const auto pilot = run_vnhost("plugins show pilot");
  ASSERT_EQ(pilot.exit_code, 0) << pilot.err;
  EXPECT_TRUE(has(pilot.out, "it refused them: pilot: the env has no feature 'position_n'")) << pilot.out;

  const auto per = run_vnhost("plugins show per");
  ASSERT_EQ(per.exit_code, 0) << per.err;
  EXPECT_TRUE(has(per.out, "it samples by priority")) << per.out;
  const auto er = run_vnhost("plugins show er");
  ASSERT_EQ(er.exit_code, 0) << er.err;
  EXPECT_TRUE(has(er.out, "it samples uniformly")) << er.out;
}

TEST(PluginsShow, JsonHoldsTheSameContractForTools) {
  const auto shown = run_vnhost("plugins show neighborhood --json --set width=32");
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  const auto j = nlohmann::json::parse(shown.out);
  EXPECT_EQ(j["kind"], "env");
  EXPECT_EQ(j["name"], "neighborhood");
  EXPECT_EQ(j["built_with"]["width"], 32);
  EXPECT_EQ(j["built_with"]["height"], 64);
  EXPECT_EQ(j["observation"]["rgb"], (nlohmann::json{{"width", 32}, {"height", 64}, {"channels", 3}}));
  EXPECT_EQ(j["observation"]["depth"]["channels"], 1);
  EXPECT_EQ(j["observation"]["depth_max"], 100);
  EXPECT_EQ(j["observation"]["features"].get<std::vector<std::string>>(), kEq5Features);
  ASSERT_EQ(j["actions"].size(), 4u);
  EXPECT_EQ(j["actions"][3]["name"], "delta_throttle");
  EXPECT_EQ(j["actions"][3]["low"], -0.5);
  EXPECT_EQ(j["actions"][3]["high"], 0.5);
  EXPECT_NEAR(j["actions"][0]["high"].get<double>(), 0.785398, 1e-6);
  EXPECT_EQ(j["signals"][0], "collided");
  // The schema as well: each param with its type, default and limits.
  bool width_found = false;
  for (const auto& p : j["params"]) {
    if (p["name"] != "width") continue;
    width_found = true;
    EXPECT_EQ(p["type"], "int");
    EXPECT_EQ(p["default"], 64);
    EXPECT_EQ(p["min"], 1);
    EXPECT_EQ(p["max"], 1024);
  }
  EXPECT_TRUE(width_found) << shown.out;

  const auto td3 = nlohmann::json::parse(run_vnhost("plugins show td3 --json").out);
  EXPECT_EQ(td3["learns"], true);
  EXPECT_EQ(td3["learn_stats"][0], "critic_loss");
  const auto random = nlohmann::json::parse(run_vnhost("plugins show random --json").out);
  EXPECT_EQ(random["learns"], false);
  const auto collision = nlohmann::json::parse(run_vnhost("plugins show collision --json").out);
  EXPECT_EQ(collision["required_signals"][0], "collided");
}

TEST(PluginsShow, MisspeltNameOrParamIsOneLineWithASuggestion) {
  const auto name = run_vnhost("plugins show neighbourhood");
  EXPECT_EQ(name.exit_code, 1);
  ASSERT_EQ(lines_of(name.err).size(), 1u) << name.err;
  EXPECT_TRUE(has(name.err, "no plugin named 'neighbourhood'; did you mean 'neighborhood'?")) << name.err;
  EXPECT_TRUE(name.out.empty()) << name.out;

  const auto key = run_vnhost("plugins show neighborhood --set widht=32");
  EXPECT_EQ(key.exit_code, 1);
  ASSERT_EQ(lines_of(key.err).size(), 1u) << key.err;
  EXPECT_TRUE(has(key.err, "widht")) << key.err;
  EXPECT_TRUE(has(key.err, "did you mean 'width'")) << key.err;
  EXPECT_TRUE(key.out.empty()) << key.out;

  const auto range = run_vnhost("plugins show neighborhood --set width=0");
  EXPECT_EQ(range.exit_code, 1);
  ASSERT_EQ(lines_of(range.err).size(), 1u) << range.err;
  EXPECT_TRUE(has(range.err, "width")) << range.err;

  const auto no_value = run_vnhost("plugins show td3 --set gamma");
  EXPECT_EQ(no_value.exit_code, 1);
  ASSERT_EQ(lines_of(no_value.err).size(), 1u) << no_value.err;
  EXPECT_TRUE(has(no_value.err, "expected key=value")) << no_value.err;
}

// td3 has long param names (preactivation_penalty) and long type names (list of int lists): the
// word "default" must start in the same column on every param line.
TEST(PluginsShow, ParamColumnsStayAlignedWithLongNames) {
  const auto shown = run_vnhost("plugins show td3");
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  std::set<std::size_t> columns;
  std::size_t longest = 0, rows = 0;
  for (const auto& line : lines_of(shown.out)) {
    if (line.size() < 3 || line.rfind("  ", 0) != 0 || line[2] == ' ') continue;
    const auto at = line.find("  default ");
    if (at == std::string::npos) continue;
    ++rows;
    columns.insert(at);
    longest = std::max(longest, line.find(' ', 2) - 2);
  }
  EXPECT_GT(rows, 10u) << shown.out;
  EXPECT_EQ(columns.size(), 1u) << shown.out;
  EXPECT_GT(*columns.begin(), 2 + longest) << shown.out;
}

// A plugin in a folder with a long path: every row's description still starts under the
// DESCRIPTION header.
TEST(PluginsShow, PluginTableStaysAlignedWithLongPaths) {
  const fs::path deep = vn::test::test_dir() / "a_folder_whose_name_is_long_enough_to_pass_any_fixed_column" /
                        "and_one_more_level_of_it";
  fs::create_directories(deep);
  fs::copy_file(fs::path(VN_FIXTURE_DIR) / "env_counter.so", deep / "env_counter.so");
  const auto listed = run_vnhost("plugins --plugin-path " + deep.string());
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  const auto lines = lines_of(listed.out);
  ASSERT_FALSE(lines.empty());
  const std::size_t description = lines[0].find("DESCRIPTION");
  ASSERT_NE(description, std::string::npos) << listed.out;
  const std::string counter_row = "test env: the step count as feature and reward";
  const std::string pendulum_row = "Gymnasium Pendulum-v1";
  bool counter_seen = false, pendulum_seen = false;
  for (const auto& line : lines) {
    if (has(line, counter_row)) {
      counter_seen = true;
      EXPECT_TRUE(has(line, (deep / "env_counter.so").string())) << line;
      EXPECT_EQ(line.find(counter_row), description) << listed.out;
    }
    if (has(line, pendulum_row)) {
      pendulum_seen = true;
      EXPECT_EQ(line.find(pendulum_row), description) << listed.out;
    }
  }
  EXPECT_TRUE(counter_seen && pendulum_seen) << listed.out;
}

}  // namespace
