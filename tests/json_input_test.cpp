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
    EXPECT_EQ(e.field(), "line 1, column 7 (the end)");
    EXPECT_NE(std::string(e.what()).find("malformed JSON"), std::string::npos) << e.what();
  }
}

// Where the text stops being JSON, as line, column and byte, with what was
// found there and what was expected: the reader's words, not the library's.
TEST(JsonInput, MalformedTextNamesTheLineColumnAndWhatWasExpected) {
  struct Case {
    std::string text, field, message;
  };
  const Case cases[] = {
      {"{\"a\": }", "line 1, column 7 (byte 7)", "unexpected '}', expected JSON"},
      {"{\n  \"a\": 1,\n  b: 2\n}", "line 3, column 3 (byte 15)", "unexpected 'b'"},
      {"{\"a\": tru}", "line 1, column 7 (byte 7)", "unexpected 'tru'"},
      {"{\"a\": true]", "line 1, column 11 (byte 11)", "unexpected ']'"},
      {"{\"a\" \"b\"}", "line 1, column 6 (byte 6)", "unexpected string \"b\""},
      {"{\"a\": [1, 2", "line 1, column 12 (the end)", "ends inside a value"},
      {"{\"a\": \"\x01\"}", "line 1, column 8 (byte 8)", "unexpected byte 0x01"},
      {" \n", "", "empty, expected a JSON object"},
      {"{\"a\": 1e999}", "", "a number beyond the range of a double"},
  };
  for (const Case& c : cases) {
    try {
      JsonInput(c.text, "c.json");
      ADD_FAILURE() << c.text << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "c.json");
      EXPECT_EQ(e.field(), c.field) << c.text << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
    }
  }
}

// Not an object, or not an array where one is asked for: the node's path
// and what was found.
TEST(JsonInput, ANodeOfTheWrongShapeIsNamedWithWhatWasFound) {
  const JsonInput in(R"({"list": [1], "x": 2})", "c.json");
  try {
    in.Get(in.root()["list"], "id", "list[].");
    ADD_FAILURE() << "a field of a number";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "list[]");
    EXPECT_NE(std::string(e.what()).find("expected an object with a field id, found array"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(in.Array(in.root(), "list", "").size(), 1u);
  try {
    in.Array(in.root(), "x", "");
    ADD_FAILURE() << "a number as an array";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "x");
    EXPECT_NE(std::string(e.what()).find("expected an array, found a number"), std::string::npos)
        << e.what();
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
                        {&checks, "leg", "checks.", "checks.leg"}};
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
