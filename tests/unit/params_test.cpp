#include <gtest/gtest.h>

#include <vn/error.hpp>
#include <vn/params.hpp>

namespace {

vn::Schema example() {
  return vn::Schema{}
      .number("gamma", 0.99, "discount", {.min = 0, .max = 1})
      .integer("batch_size", 256, "batch", {.min = 1})
      .boolean("depth", true, "use depth")
      .string("schedule", "linear", "shape", {"linear", "exponential"})
      .integer_list("hidden", {256, 256}, "sizes", {.min = 1})
      .integer_table("conv", {{32, 8, 4}, {64, 4, 2}}, "layers", {.min = 1});
}

TEST(Params, DefaultsCarryEveryDeclaredValue) {
  const vn::Params p = example().defaults();
  EXPECT_DOUBLE_EQ(p.number("gamma"), 0.99);
  EXPECT_EQ(p.integer("batch_size"), 256);
  EXPECT_TRUE(p.boolean("depth"));
  EXPECT_EQ(p.string("schedule"), "linear");
  EXPECT_EQ(p.integer_list("hidden"), (vn::IntList{256, 256}));
  EXPECT_EQ(p.integer_table("conv")[1], (vn::IntList{64, 4, 2}));
}

TEST(Params, CheckNamesRangeTypeAndChoiceProblems) {
  const vn::Schema s = example();
  EXPECT_EQ(s.find("gamma")->check(1.5).value(), "must be <= 1");
  EXPECT_EQ(s.find("batch_size")->check(std::int64_t{0}).value(), "must be >= 1");
  EXPECT_EQ(s.find("batch_size")->check(2.0).value(), "must be of type int, not number");
  EXPECT_EQ(s.find("schedule")->check(std::string("cosine")).value(), "must be one of: linear, exponential");
  EXPECT_EQ(s.find("hidden")->check(vn::IntList{64, 0}).value(), "entries must be >= 1");
  EXPECT_FALSE(s.find("gamma")->check(0.5).has_value());
  EXPECT_FALSE(s.find("conv")->check(vn::IntTable{{1, 2, 3}}).has_value());
}

TEST(Params, ReadingWithTheWrongTypeOrAnUndeclaredNameThrows) {
  const vn::Params p = example().defaults();
  EXPECT_THROW(p.integer("gamma"), vn::Error);
  EXPECT_THROW(p.number("gama"), vn::Error);
}

TEST(Params, SchemaRejectsDuplicatesAndInvalidDefaults) {
  EXPECT_THROW(vn::Schema{}.number("a", 1, "").number("a", 2, ""), vn::Error);
  EXPECT_THROW(vn::Schema{}.number("a", 2, "", {.max = 1}), vn::Error);
}

TEST(Params, ValuesPrintAsYaml) {
  EXPECT_EQ(vn::to_string(vn::ParamValue(1.0)), "1.0");
  EXPECT_EQ(vn::to_string(vn::ParamValue(0.001)), "0.001");
  EXPECT_EQ(vn::to_string(vn::ParamValue(std::int64_t{3})), "3");
  EXPECT_EQ(vn::to_string(vn::ParamValue(vn::IntTable{{1, 2}, {3}})), "[[1, 2], [3]]");
  EXPECT_EQ(vn::to_string(vn::ParamValue(std::string("er"))), "\"er\"");
}

TEST(Params, ClosestMatchFindsTyposOnly) {
  const std::vector<std::string> names{"gamma", "batch_size", "tau", "policy_noise"};
  EXPECT_EQ(vn::closest_match("gama", names), "gamma");
  EXPECT_EQ(vn::closest_match("batchsize", names), "batch_size");
  EXPECT_EQ(vn::closest_match("policy_nosie", names), "policy_noise");
  EXPECT_EQ(vn::closest_match("learning_rate", names), "");
}

}  // namespace
