// SPDX-License-Identifier: MIT
// --set parsing and dotted-path assignment (scenario/json_path.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "scenario/json_path.h"

namespace armbench::test_json_path {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

// PATH=VALUE parses the value as JSON, takes a bare word that is not JSON as a string, and
// splits at the first '=' only.
TEST(ParseAssignment, JsonValuesAndBareWords) {
  auto [p1, v1] = ParseAssignment("duration=2", "--set");
  EXPECT_EQ(p1, "duration");
  EXPECT_EQ(v1, json(2));
  auto [p2, v2] = ParseAssignment("controller.kp=[10,6,6]", "--set");
  EXPECT_EQ(p2, "controller.kp");
  EXPECT_EQ(v2, json::parse("[10,6,6]"));
  auto [p3, v3] = ParseAssignment("controller.kind=sofpd_s", "--set");
  EXPECT_EQ(v3, json("sofpd_s"));  // not JSON: taken as a string
  auto [p4, v4] = ParseAssignment("a=\"x=y\"", "--set");
  EXPECT_EQ(p4, "a");
  EXPECT_EQ(v4, json("x=y"));  // only the first '=' splits
}

// An assignment without '=', without a path or without a value is refused as bad input
// ("expected PATH=JSON").
TEST(ParseAssignment, RejectsMissingParts) {
  try {
    ParseAssignment("duration", "--set duration");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("expected PATH=JSON"));
  }
  EXPECT_THROW(ParseAssignment("=3", "--set"), InputError);
  EXPECT_THROW(ParseAssignment("duration=", "--set"), InputError);
}

// A dotted path creates missing objects and an [i] index sets one array element, leaving its
// siblings untouched.
TEST(SetJsonPath, CreatesObjectsAndIndexesArrays) {
  json doc = json::parse(
      R"({"controller": {"kp": [1, 2, 3]}, "observers": [{"kind": "a"}, {"kind": "b"}]})");
  SetJsonPath(doc, "controller.kp[2]", 9, "t");
  EXPECT_EQ(doc["controller"]["kp"], json::parse("[1,2,9]"));
  SetJsonPath(doc, "sensors.position.noise_std", 1e-4, "t");
  EXPECT_DOUBLE_EQ(doc["sensors"]["position"]["noise_std"].get<double>(), 1e-4);
  SetJsonPath(doc, "observers[1].k1", 3, "t");
  EXPECT_EQ(doc["observers"][1]["k1"], json(3));
  EXPECT_FALSE(doc["observers"][0].contains("k1"));
}

// `.*` and `[*]` set the field in every element of an array.
TEST(SetJsonPath, WildcardSetsEveryElement) {
  json doc = json::parse(R"({"observers": [{"kind": "a"}, {"kind": "b"}, {"kind": "c"}]})");
  SetJsonPath(doc, "observers.*.nominal.mass_scale", 1.2, "t");
  for (const auto& o : doc["observers"]) EXPECT_EQ(o["nominal"]["mass_scale"], json(1.2));
  SetJsonPath(doc, "observers[*].id", "x", "t");
  for (const auto& o : doc["observers"]) EXPECT_EQ(o["id"], json("x"));
}

// A bad path (index out of range, into or indexing a number, empty segment, bad or unclosed
// index) is refused; out of range names the override, the segment and the array's size.
TEST(SetJsonPath, BadPathsNameTheProblem) {
  json doc = json::parse(R"({"observers": [{"kind": "a"}], "duration": 3})");
  try {
    SetJsonPath(doc, "observers[4].k1", 1, "--set observers[4].k1=1");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(
        e.what(),
        HasSubstr("--set observers[4].k1=1: observers[4]: index out of range (1 elements)"));
  }
  EXPECT_THROW(SetJsonPath(doc, "duration.x", 1, "t"), InputError);    // into a number
  EXPECT_THROW(SetJsonPath(doc, "duration[0]", 1, "t"), InputError);   // index a number
  EXPECT_THROW(SetJsonPath(doc, "a..b", 1, "t"), InputError);          // empty segment
  EXPECT_THROW(SetJsonPath(doc, "observers[x]", 1, "t"), InputError);  // bad index
  EXPECT_THROW(SetJsonPath(doc, "observers[0", 1, "t"), InputError);   // unclosed
}

}  // namespace
}  // namespace armbench::test_json_path
