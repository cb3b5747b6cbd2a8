#include "lang/base/json_text.h"

#include <gtest/gtest.h>

namespace els {
namespace {

TEST(JsonTextTest, OneMemberALineAndATensorsRowOnOne) {
  const nlohmann::json doc = {{"format", "els-x"}, {"w", {{1, 2}, {3, 4.5}}}, {"b", {0.25, -1}}, {"empty", nlohmann::json::object()}};
  EXPECT_EQ(JsonText(doc),
            "{\n"
            "  \"b\": [0.25,-1],\n"
            "  \"empty\": {},\n"
            "  \"format\": \"els-x\",\n"
            "  \"w\": [\n"
            "    [1,2],\n"
            "    [3,4.5]\n"
            "  ]\n"
            "}\n");
}

TEST(JsonTextTest, ParsesBackToTheSameDocumentWithExactDoubles) {
  const nlohmann::json doc = {{"x", {0.1, 1.0 / 3, 1e-300, -2.5e300}}, {"nested", {{"deep", {{"y", {1, 2, 3}}}}}}};
  const nlohmann::json back = nlohmann::json::parse(JsonText(doc));
  EXPECT_EQ(back, doc);
  EXPECT_EQ(back["x"][1].get<double>(), 1.0 / 3);
}

}  // namespace
}  // namespace els
