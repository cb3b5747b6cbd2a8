#include "vision/dataset.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>

#include "lang/base/file.h"
#include "lang/parser.h"
#include "world/relations.h"
#include "world/scene_json.h"
#include "tests/temp_path.h"

namespace els {
namespace {

namespace fs = std::filesystem;

// Every file under `dir`, relative path -> bytes.
std::map<std::string, std::string> Files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = ReadFile(e.path().string()).value();
  return files;
}

DatasetOptions Small() {
  DatasetOptions o;
  o.scenes = 5;
  o.train = 3;
  o.azimuths = 2;
  o.elevations = 2;
  o.width = o.height = 24;
  o.seed = 42;
  return o;
}

TEST(DatasetTest, ShardsWriteExactlyTheFilesOfOneRun) {
  const fs::path root = TempPath("els_dataset_test");
  fs::remove_all(root);
  StatusOr<DatasetSummary> whole = GenerateDataset((root / "whole").string(), Small());
  ASSERT_TRUE(whole.ok()) << whole.status().message();
  EXPECT_EQ(whole->scenes, 5);
  EXPECT_EQ(whole->views, 20);
  for (int k = 0; k < 3; ++k) {
    DatasetOptions o = Small();
    o.shard = k;
    o.shards = 3;
    ASSERT_TRUE(GenerateDataset((root / "sharded").string(), o).ok());
  }
  const auto a = Files(root / "whole"), b = Files(root / "sharded");
  EXPECT_EQ(a.size(), 1 + 5u * (2 + 4 * 4));  // dataset.json; per scene: scene, descriptions, 4 views x 4 files
  EXPECT_TRUE(a.count("dataset.json"));
  EXPECT_TRUE(a == b);
  EXPECT_TRUE(a.count("train/000002/az180_el20_mask.png"));
  EXPECT_TRUE(a.count("test/000003/scene.json"));
}

TEST(DatasetTest, DescriptionsStateRelationsThatHold) {
  const fs::path root = TempPath("els_dataset_test_descriptions");
  fs::remove_all(root);
  DatasetOptions o = Small();
  o.descriptions = 6;
  ASSERT_TRUE(GenerateDataset(root.string(), o).ok());
  int checked = 0;
  for (const char* scene_dir : {"train/000000", "train/000001", "test/000004"}) {
    const Scene scene = LoadScene((root / scene_dir / "scene.json").string()).value();
    const nlohmann::json list = nlohmann::json::parse(ReadFile((root / scene_dir / "descriptions.json").string()).value());
    for (const nlohmann::json& d : list) {
      const int i = d["subject"].get<int>() - 1, j = d["object"].get<int>() - 1;
      EXPECT_TRUE(Holds(d["relation"].get<std::string>(), scene.object(i), scene.object(j))) << d.dump();
      StatusOr<DependencyTree> tree = ParseUtterance(d["text"].get<std::string>());
      ASSERT_TRUE(tree.ok());
      EXPECT_EQ(tree->objects.size(), 2u);  // at most two objects per description
      ASSERT_EQ(tree->relations.size(), 1u);
      EXPECT_EQ(tree->relations[0].name, d["relation"]);
      ++checked;
    }
  }
  EXPECT_GE(checked, 12);
}

TEST(DatasetTest, RejectsShardsThatDoNotExist) {
  DatasetOptions o = Small();
  o.shard = 3;
  o.shards = 3;
  EXPECT_EQ(GenerateDataset("/tmp/unused", o).status().message(), "shard 3 of 3 does not exist");
  EXPECT_EQ(GenerateDataset("/dev/null/x", Small()).status().message(),
            "/dev/null/x: cannot create the directory: Not a directory");
}

}  // namespace
}  // namespace els
