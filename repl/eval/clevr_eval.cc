#include "repl/eval/clevr_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "lang/base/file.h"
#include "lang/base/lines.h"
#include "lang/base/number.h"
#include "lang/parser.h"
#include "vision/camera.h"
#include "vision/grounding.h"
#include "vision/image_io.h"
#include "vision/proposals.h"

namespace els {

std::vector<std::string> TabFields(const std::string& line) {
  std::vector<std::string> fields;
  size_t from = 0;
  for (size_t tab; (tab = line.find('\t', from)) != std::string::npos; from = tab + 1)
    fields.push_back(line.substr(from, tab - from));
  fields.push_back(line.substr(from));
  return fields;
}

StatusOr<Camera> LoadClevrImage(const std::string& dir, long long image, Sensing sensing, FeatureMap& map,
                                const EvalHooks& hooks) {
  char stem[32];
  std::snprintf(stem, sizeof stem, "/%06lld", image);
  const std::string base = dir + stem;
  ELS_ASSIGN_OR_RETURN(camera_text, ReadFile(base + "_camera.json"));
  ELS_ASSIGN_OR_RETURN(file, CameraFromJson(camera_text, base + "_camera.json"));
  file.camera = FromBlenderPixels(file.camera);
  const ImageExtent extent{file.camera.width, file.camera.height};
  ELS_ASSIGN_OR_RETURN(rgb, ReadRgbPng(base + "_rgb.png", extent, base + "_camera.json"));
  ImageDepth depth;
  if (sensing == Sensing::kRgbd) {
    ELS_ASSIGN_OR_RETURN(read, ReadDepth(base + "_depth.png", file.depth_scale, extent, base + "_camera.json"));
    depth = std::move(read);
  }
  ELS_RETURN_IF_ERROR(FuseView(rgb, depth, file.camera, sensing, map, hooks));
  return file.camera;
}

StatusOr<ClevrEval> EvaluateClevr(const std::string& dir, const std::string& expressions, Sensing sensing,
                                  const WhatModel& what, const WhereModel& where, const EvalHooks& hooks) {
  ELS_ASSIGN_OR_RETURN(scenes_text, ReadFile(dir + "/scenes.json"));
  const nlohmann::json scenes = nlohmann::json::parse(scenes_text, nullptr, false);
  if (scenes.is_discarded() || !scenes.contains("scenes")) return Corrupt(InFile(dir + "/scenes.json", "not a CLEVR scenes file"));
  const std::string file = expressions.find('/') == std::string::npos ? dir + "/" + expressions : expressions;
  ELS_ASSIGN_OR_RETURN(lines, ReadFile(file));
  ClevrEval out;
  FeatureMap map;
  long long loaded = -1;
  Camera camera;
  std::vector<Box> candidates;  // the loaded image's proposals
  CandidateReadings read;       // and what grounding reads of them
  const std::vector<std::string_view> rows = SplitLines(lines);
  for (size_t i = 0; i < rows.size(); ++i) {
    if (hooks.Interrupted()) return Interrupted();
    const int line_number = static_cast<int>(i) + 1;
    const std::string line(rows[i]);
    if (line.empty()) continue;
    const std::vector<std::string> fields = TabFields(line);
    const std::string where_text = file + ":" + std::to_string(line_number);
    if (fields.size() != 4) return Corrupt(where_text + ": expected image TAB target TAB family TAB expression");
    const std::optional<long long> image = ParseInt(fields[0]), target = ParseInt(fields[1]);
    if (!image || !target || *image < 0 || *image >= static_cast<long long>(scenes["scenes"].size()))
      return Corrupt(where_text + ": bad image or target index");
    const nlohmann::json& objects = scenes["scenes"][*image]["objects"];
    if (*target < 0 || *target >= static_cast<long long>(objects.size())) return Corrupt(where_text + ": bad target");
    if (loaded != *image) {
      ELS_ASSIGN_OR_RETURN(fused, LoadClevrImage(dir, *image, sensing, map, hooks));
      camera = fused;
      loaded = *image;
      candidates.clear();
      for (const Proposal& p : ProposeBoxes(map)) candidates.push_back(p.box);
      read = ReadInMap(candidates, map);
    }
    StatusOr<DependencyTree> tree = ParseUtterance(fields[3]);
    if (!tree.ok()) return Status(tree.status().code(), where_text + ": " + tree.status().message());
    GroundingOptions options;
    options.view = camera;
    ELS_ASSIGN_OR_RETURN(grounding, Ground(*tree, candidates, read.features, what, where, options));
    // Right when it names one box, the target's.
    const int named = NamedCandidate(grounding);
    bool ok = false;
    if (named >= 0) {
      const Box& box = candidates[named];
      double nearest = 1e9;
      int index = -1;
      for (size_t i = 0; i < objects.size(); ++i) {
        const auto& c = objects[i]["3d_coords"];
        const double d = std::hypot(c[0].get<double>() - box.center.x(), c[1].get<double>() - box.center.y());
        if (d < nearest) nearest = d, index = static_cast<int>(i);
      }
      ok = index == *target && nearest <= 0.5;
    }
    ++out.total;
    out.right += ok;
    const auto family = std::find(out.families.begin(), out.families.end(), fields[2]);
    const size_t f = static_cast<size_t>(family - out.families.begin());
    if (family == out.families.end()) out.families.push_back(fields[2]), out.family_counts.emplace_back(0, 0);
    out.family_counts[f].first += ok;
    ++out.family_counts[f].second;
    if (!ok) out.wrong.push_back(where_text + ": wrong: " + fields[3]);
  }
  return out;
}

}  // namespace els
