#include "world/scene_json.h"

#include <gtest/gtest.h>

#include "world/generator.h"

namespace els {
namespace {

TEST(SceneJsonTest, RoundTripIsExact) {
  GeneratorOptions options;
  options.num_objects = 8;
  StatusOr<Scene> scene = GenerateScene(options, 3);
  ASSERT_TRUE(scene.ok());
  Scene odd = *scene;
  odd.Add(Object{Shape::kBowl, Color::kCyan, SizeClass::kLarge, Material::kMetal,
                 Box{{0.1 + 0.2, 1.0 / 3.0, 1e-17}, {0.7, 0.7, 0.35}, -2.0000000000000004}});
  StatusOr<Scene> back = SceneFromJson(SceneToJson(odd), "mem");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(*back, odd);
  EXPECT_EQ(SceneToJson(*back), SceneToJson(odd));
}

struct BadCase {
  const char* text;
  const char* message;
};

class SceneJsonErrorTest : public testing::TestWithParam<BadCase> {};

TEST_P(SceneJsonErrorTest, NamesWhereAndWhat) {
  StatusOr<Scene> s = SceneFromJson(GetParam().text, "s.json");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), StatusCode::kCorrupt);
  EXPECT_EQ(s.status().message(), GetParam().message);
}

const char* kObject =
    R"({"shape":"cube","color":"red","size":"large","material":"metal","center":[0,0,0.5],"half_extents":[0.5,0.5,0.5],"yaw_rad":0})";

std::string WithObject(const std::string& replace_from, const std::string& replace_to) {
  std::string o = kObject;
  o.replace(o.find(replace_from), replace_from.size(), replace_to);
  return R"({"format":"els-scene","version":1,"objects":[)" + o + "]}";
}

const std::string kMissing = WithObject(R"("center":[0,0,0.5],)", "");
const std::string kWrongType = WithObject(R"("yaw_rad":0)", R"("yaw_rad":"north")");
const std::string kShortVector = WithObject("[0,0,0.5]", "[0,0]");
const std::string kBadColour = WithObject(R"("red")", R"("rde")");
const std::string kNegative = WithObject("[0.5,0.5,0.5]", "[0.5,-0.5,0.5]");
const std::string kOverflow = WithObject("[0,0,0.5]", "[1e400,0,0.5]");
const std::string kFar = WithObject("[0,0,0.5]", "[0,2e3,0.5]");
const std::string kHuge = WithObject("[0.5,0.5,0.5]", "[0.5,500,0.5]");

std::string ManyObjects(size_t n) {
  std::string text = R"({"format":"els-scene","version":1,"objects":[)";
  for (size_t i = 0; i < n; ++i) text += (i ? "," : "") + std::string(kObject);
  return text + "]}";
}
const std::string kTooMany = ManyObjects(kMaxSceneObjects + 1);

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneJsonErrorTest,
    testing::Values(
        BadCase{"{\n  \"format\": \"els-scene\",\n  \"objects\": [}\n", "s.json:3:15: JSON syntax error: unexpected '}'; expected '[', '{', or a literal"},
        BadCase{R"({"objects":[]})", "s.json: missing field \"format\""},
        BadCase{R"({"format":"els-scene","objects":{}})", "s.json: objects: expected an array, got an object"},
        BadCase{kMissing.c_str(), "s.json: objects[0]: missing field \"center\""},
        BadCase{kWrongType.c_str(), "s.json: objects[0].yaw_rad: expected a number, got a string"},
        BadCase{kShortVector.c_str(), "s.json: objects[0].center: expected an array of 3 numbers, got an array of 2"},
        BadCase{kBadColour.c_str(),
                "s.json: objects[0].color: expected \"gray\", \"red\", \"blue\", \"green\", \"brown\", \"purple\", "
                "\"cyan\" or \"yellow\", got \"rde\" (did you mean \"red\"?)"},
        BadCase{kNegative.c_str(), "s.json: objects[0]: half-extent -0.5 m is not positive"},
        BadCase{kOverflow.c_str(), "s.json:1:120: number 1e400 is out of range (beyond +-1.8e308)"},
        BadCase{kFar.c_str(), "s.json: objects[0]: centre is 2000 m from the origin (at most 1000)"},
        BadCase{kHuge.c_str(), "s.json: objects[0]: half-extent 500 m is too large (at most 100)"},
        BadCase{kTooMany.c_str(), "s.json: objects: 201 objects; a scene holds at most 200"}));

TEST(SceneJsonTest, SaveRefusesWhatLoadWouldRefuse) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kMetal, 1e308, 0, 0));
  Box box = scene.object(0).box;
  box.center.x() *= 10;  // inf, as a simulation of such a scene makes it
  scene.SetBox(0, box);
  const Status saved = SaveScene(scene, "/nonexistent/s.json");
  EXPECT_EQ(saved.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(saved.message(), "/nonexistent/s.json: not written: object 1: a number is not finite");
}

}  // namespace
}  // namespace els
