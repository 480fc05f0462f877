// Tests of io/json_input.h: malformed JSON and a missing field are bad input
// naming the file and the field's path; a present field is returned.

#include "vic/io/json_input.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace vic::io
