// Tests of io/json_input.h: malformed JSON and a missing field are bad input
// naming the file and the field's path; a present field is returned.

#include "vic/io/json_input.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "vic/io/input_error.h"

namespace vic::io {
namespace {

TEST(JsonInput, MalformedTextNamesTheFile) {
  try {
    JsonInput("{\"a\": ", "c.json");
    ADD_FAILURE() << "malformed JSON accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "c.json");
    EXPECT_EQ(e.field(), "");
    EXPECT_NE(std::string(e.what()).find("malformed JSON"), std::string::npos) << e.what();
  }
}

TEST(JsonInput, GetReturnsAFieldOrNamesItsPath) {
  const JsonInput in(R"({"checks": {"eps": 0.5}, "list": [1]})", "c.json");
  EXPECT_EQ(in.file(), "c.json");
  const nlohmann::json& checks = in.Get(in.root(), "checks", "");
  EXPECT_EQ(in.Get(checks, "eps", "checks.").get<double>(), 0.5);
  struct Case {
    const nlohmann::json* node;
    const char* key;
    std::string path, field;
  };
  const Case cases[] = {{&checks, "condition_set", "checks.", "checks.condition_set"},
                        {&in.root(), "format", "", "format"},
                        // Not an object: the key cannot be there.
                        {&in.root()["list"], "id", "list[].", "list[].id"}};
  for (const Case& c : cases) {
    try {
      in.Get(*c.node, c.key, c.path);
      ADD_FAILURE() << c.field << " found";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "c.json");
      EXPECT_EQ(e.field(), c.field);
      EXPECT_NE(std::string(e.what()).find("missing field"), std::string::npos) << e.what();
    }
  }
}

// The typed getters return a field of their type and refuse any other,
// naming the field, what was expected and what was found; null is a number
// that is not finite only where NumberOrNull allows it.
TEST(JsonInput, TypedGettersReturnTheirTypeOrNameTheFieldAndWhatWasFound) {
  const JsonInput in(
      R"({"x": 0.25, "n": 3, "b": true, "s": "ok", "z": null, "f": 1.5, "t": "0.25"})", "c.json");
  const nlohmann::json& r = in.root();
  EXPECT_EQ(in.Number(r, "x", "run."), 0.25);
  EXPECT_EQ(in.Number(r, "n", "run."), 3.0);
  EXPECT_EQ(in.Integer(r, "n", "run."), 3);
  EXPECT_TRUE(in.Bool(r, "b", "run."));
  EXPECT_EQ(in.String(r, "s", "run."), "ok");
  EXPECT_TRUE(std::isnan(in.NumberOrNull(r, "z", "run.")));
  EXPECT_EQ(in.NumberOrNull(r, "x", "run."), 0.25);
  auto refused = [&](auto read, const std::string& field, const std::string& message) {
    try {
      read();
      ADD_FAILURE() << field << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "c.json");
      EXPECT_EQ(e.field(), field);
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  refused([&] { in.Number(r, "t", "run."); }, "run.t", "expected a number, found string");
  refused([&] { in.Number(r, "z", "run."); }, "run.z", "expected a number, found null");
  refused([&] { in.NumberOrNull(r, "s", "run."); }, "run.s", "expected a number or null");
  refused([&] { in.Integer(r, "f", "run."); }, "run.f", "expected a whole number, found a number");
  refused([&] { in.Bool(r, "n", "run."); }, "run.n", "expected true or false, found a number");
  refused([&] { in.String(r, "b", "run."); }, "run.b", "expected a string, found boolean");
  refused([&] { in.Number(r, "missing", "run."); }, "run.missing", "missing field");
}

}  // namespace
}  // namespace vic::io
