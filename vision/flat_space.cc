#include "vision/flat_space.h"

#include <algorithm>
#include <limits>

#include "world/imagination.h"
#include "world/random.h"

namespace els {
namespace {

constexpr double kDistance = 12;

Status OnlyDirections(const DependencyTree& tree) {
  for (const Relation& r : tree.relations)
    if (IsStacking(r.name)) return FailedPrecondition("the 2D baseline knows only directions, not \"" + r.name + "\"");
  return Status::Ok();
}

}  // namespace

Camera ReferenceCamera() { return CameraForView(View{0, 30}, Eigen::Vector3d::Zero(), kDistance, 480, 320); }

Eigen::Vector2d FlatPoint(const Eigen::Vector3d& p_W) {
  static const Camera camera = ReferenceCamera();
  const Eigen::Vector3d p = camera.Project(p_W);
  return {(p.x() - camera.cx) / camera.fx * kDistance, -(p.y() - camera.cy) / camera.fy * kDistance};
}

Box FlatBox(const Box& box) {
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (const Eigen::Vector3d& corner : box.Corners()) {
    const Eigen::Vector2d flat = FlatPoint(corner);
    low = low.cwiseMin(flat);
    high = high.cwiseMax(flat);
  }
  Box flat;
  flat.center << (low + high) / 2, 0;
  flat.half_extents << (high - low) / 2, 0;
  return flat;
}

Scene FlatScene(const Scene& scene) {
  Scene flat = scene;
  for (size_t i = 0; i < scene.size(); ++i) flat.SetBox(i, FlatBox(scene.object(i).box));
  return flat;
}

std::vector<WhereExample> FlatPairExamples(const Scene& scene) {
  std::vector<WhereExample> examples = PairExamples(scene);
  for (WhereExample& e : examples) {
    e.subject = FlatBox(e.subject);
    e.object = FlatBox(e.object);
  }
  return examples;
}

Box FlatFromPixels(const Box& rect, const Camera& camera) {
  Box flat;
  flat.center = {(rect.center.x() - camera.cx) / camera.fx * kDistance, -(rect.center.y() - camera.cy) / camera.fy * kDistance, 0};
  flat.half_extents = {rect.half_extents.x() / camera.fx * kDistance, rect.half_extents.y() / camera.fy * kDistance, 0};
  return flat;
}

double Iou2d(const Box& a, const Box& b) {
  const Eigen::Vector2d low = (a.center - a.half_extents).head<2>().cwiseMax((b.center - b.half_extents).head<2>());
  const Eigen::Vector2d high = (a.center + a.half_extents).head<2>().cwiseMin((b.center + b.half_extents).head<2>());
  const Eigen::Vector2d side = (high - low).cwiseMax(0.0);
  const double inter = side.prod();
  const double area_a = 4 * a.half_extents.head<2>().prod(), area_b = 4 * b.half_extents.head<2>().prod();
  return inter > 0 ? inter / (area_a + area_b - inter) : 0.0;
}

StatusOr<Scene> ImagineFlat(const DependencyTree& tree, const WhereModel& where, const SizeModel& sizes, uint64_t seed) {
  if (tree.kind != UtteranceKind::kDescription) return InvalidArgument("only a description can be imagined");
  ELS_RETURN_IF_ERROR(OnlyDirections(tree));
  Rng rng(seed);
  Scene canvas;
  for (size_t k = 0; k < tree.objects.size(); ++k) {
    Object o = DrawObject(tree.objects[k].attributes, sizes, rng);
    // As in 3D: relative to the first related object already drawn.
    std::vector<bool> drawn(tree.objects.size(), false);
    for (size_t j = 0; j < k; ++j) drawn[j] = true;
    const Anchor anchor = FindAnchor(tree, static_cast<int>(k), drawn);
    bool clear = false;
    for (int attempt = 0; attempt < 50 && !clear; ++attempt) {
      if (anchor.relation != nullptr) {
        ELS_ASSIGN_OR_RETURN(offset, where.SampleOffset(anchor.relation->name, rng));
        const Eigen::Vector3d flat(offset.x(), offset.y(), 0);
        o.box.center = canvas.object(anchor.drawn).box.center + (anchor.subject ? flat : Eigen::Vector3d(-flat));
      } else {
        const double spread = canvas.empty() ? 0.5 : 3.0;
        o.box.center = {rng.Uniform(-spread, spread), rng.Uniform(-spread, spread), 0};
      }
      clear = std::none_of(canvas.objects().begin(), canvas.objects().end(),
                           [&o](const Object& placed) { return Iou2d(o.box, placed.box) > 0.1; });
    }
    canvas.Add(o);
  }
  return canvas;
}

CanvasSpace Space2d(const WhereModel& where, const SizeModel& sizes, double min_probability) {
  CanvasSpace space;
  space.draw = [&where, &sizes](const DependencyTree& tree, uint64_t seed) {
    return ImagineFlat(tree, where, sizes, seed);
  };
  space.check = [&where, min_probability](const DependencyTree& tree, const std::vector<int>& relations,
                                          Scene& canvas) -> StatusOr<int> {
    for (size_t i = 0; i < canvas.size(); ++i)
      for (size_t j = i + 1; j < canvas.size(); ++j)
        if (Iou2d(canvas.object(i).box, canvas.object(j).box) > 0.1) return -1;
    int satisfied = 0;
    for (int r : relations) {
      const Relation& rel = tree.relations[r];
      ELS_ASSIGN_OR_RETURN(p, where.Probability(rel.name, canvas.object(tree.mentions[rel.subject].object).box,
                                                canvas.object(tree.mentions[rel.object].object).box));
      satisfied += p > min_probability;
    }
    return satisfied;
  };
  return space;
}

}  // namespace els
