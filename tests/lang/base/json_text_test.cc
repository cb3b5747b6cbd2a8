#include "lang/base/json_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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

TEST(JsonTextTest, BytesThatAreNotUtf8BecomeReplacementCharacters) {
  const nlohmann::json doc = {{"path", "a\xff\xfe.json"}};
  EXPECT_EQ(DumpJson(doc), "{\"path\":\"a\xef\xbf\xbd\xef\xbf\xbd.json\"}");
  EXPECT_EQ(JsonText(doc), "{\n  \"path\": \"a\xef\xbf\xbd\xef\xbf\xbd.json\"\n}\n");
}

TEST(JsonTextTest, NonFinitePathNamesTheFirstNumberDumpWouldWriteAsNull) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(NonFinitePath({{"a", {1.0, 2.0}}, {"b", {{"c", 0.5}}}}), "");
  EXPECT_EQ(NonFinitePath({{"a", {1.0, 2.0}}, {"b", {{"c", {0.5, inf}}}}}), "b.c[1]");
  EXPECT_EQ(NonFinitePath({{"w", {{1.0}, {std::nan("")}}}}), "w[1][0]");
  EXPECT_EQ(NonFinitePath(inf), "(the document)");
}

}  // namespace
}  // namespace els
