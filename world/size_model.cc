#include "world/size_model.h"

#include <cmath>

#include "lang/base/json_text.h"
#include "lang/base/json_reader.h"

namespace els {

StatusOr<SizeModel> SizeModel::Train(std::span<const SizeExample> examples) {
  if (examples.empty()) return InvalidArgument("no examples to train the size model on");
  SizeModel model;
  // Sums of differences from each kind's first example, so that sizes which
  // never vary get exactly that size and no deviation.
  std::array<Eigen::Vector3d, 8> first, sum, square;
  sum.fill(Eigen::Vector3d::Zero());
  square.fill(Eigen::Vector3d::Zero());
  for (const SizeExample& e : examples) {
    const int k = Index(e.shape, e.size);
    if (model.kinds_[k].count++ == 0) first[k] = e.half_extents;
    sum[k] += e.half_extents - first[k];
  }
  for (int k = 0; k < 8; ++k)
    if (model.kinds_[k].count > 0) model.kinds_[k].mean = first[k] + sum[k] / model.kinds_[k].count;
  for (const SizeExample& e : examples) {
    const int k = Index(e.shape, e.size);
    square[k] += (e.half_extents - model.kinds_[k].mean).cwiseAbs2();
  }
  for (int k = 0; k < 8; ++k)
    if (model.kinds_[k].count > 0) model.kinds_[k].sigma = (square[k] / model.kinds_[k].count).cwiseSqrt();
  return model;
}

Eigen::Vector3d SizeModel::Mean(Shape shape, SizeClass size) const {
  const Kind& kind = kinds_[Index(shape, size)];
  return kind.count > 0 ? kind.mean : HalfExtents(shape, size);
}

SizeDraw SizeModel::Sample(std::optional<Shape> shape, std::optional<SizeClass> size, Rng& rng) const {
  // The kinds the phrase allows, weighted by their counts; all of them
  // equally if none was seen.
  int total = 0;
  for (int k = 0; k < 8; ++k) {
    const Shape s = static_cast<Shape>(k / 2);
    const SizeClass c = static_cast<SizeClass>(k % 2);
    if ((!shape || *shape == s) && (!size || *size == c)) total += kinds_[k].count;
  }
  int chosen = -1;
  if (total > 0) {
    int pick = rng.Index(total);
    for (int k = 0; k < 8 && chosen < 0; ++k) {
      const Shape s = static_cast<Shape>(k / 2);
      const SizeClass c = static_cast<SizeClass>(k % 2);
      if (!((!shape || *shape == s) && (!size || *size == c))) continue;
      if (pick < kinds_[k].count) chosen = k;
      pick -= kinds_[k].count;
    }
  } else {
    const Shape s = shape ? *shape : static_cast<Shape>(rng.Index(4));
    const SizeClass c = size ? *size : static_cast<SizeClass>(rng.Index(2));
    chosen = Index(s, c);
  }
  SizeDraw draw{static_cast<Shape>(chosen / 2), static_cast<SizeClass>(chosen % 2), {}};
  const Kind& kind = kinds_[chosen];
  if (kind.count == 0) {
    draw.half_extents = HalfExtents(draw.shape, draw.size);
    return draw;
  }
  for (int i = 0; i < 3; ++i)
    draw.half_extents[i] = kind.sigma[i] > 0 ? std::max(0.5 * kind.mean[i], kind.mean[i] + kind.sigma[i] * rng.Normal())
                                             : kind.mean[i];
  return draw;
}

std::string SizeModel::ToJson() const {
  nlohmann::json kinds = nlohmann::json::array();
  for (int k = 0; k < 8; ++k) {
    const Kind& kind = kinds_[k];
    if (kind.count == 0) continue;
    kinds.push_back({{"shape", Name(static_cast<Shape>(k / 2))},
                     {"size", Name(static_cast<SizeClass>(k % 2))},
                     {"count", kind.count},
                     {"mean", {kind.mean.x(), kind.mean.y(), kind.mean.z()}},
                     {"sigma", {kind.sigma.x(), kind.sigma.y(), kind.sigma.z()}}});
  }
  const nlohmann::json doc = {{"format", "els-size"}, {"version", 1}, {"kinds", kinds}};
  return JsonText(doc);
}

StatusOr<SizeModel> SizeModel::FromJson(std::string_view text, const std::string& source) {
  using json_reader::Node;
  ELS_ASSIGN_OR_RETURN(doc, json_reader::Parse(text, source));
  const Node root(doc, source, "");
  ELS_RETURN_IF_ERROR(root.ExpectFormat("els-size"));
  ELS_ASSIGN_OR_RETURN(kinds, root.Field("kinds"));
  ELS_ASSIGN_OR_RETURN(n, kinds.ArraySize());
  SizeModel model;
  for (size_t i = 0; i < n; ++i) {
    const Node entry = kinds.At(i);
    ELS_ASSIGN_OR_RETURN(shape_node, entry.Field("shape"));
    ELS_ASSIGN_OR_RETURN(shape, shape_node.Enumerated<Shape>(ShapeNames(), ParseShape));
    ELS_ASSIGN_OR_RETURN(size_node, entry.Field("size"));
    ELS_ASSIGN_OR_RETURN(size, size_node.Enumerated<SizeClass>(SizeNames(), ParseSize));
    ELS_ASSIGN_OR_RETURN(count_node, entry.Field("count"));
    ELS_ASSIGN_OR_RETURN(count, count_node.Number());
    if (!(count >= 1 && count <= 1e9 && count == std::floor(count))) return count_node.Error("expected a count >= 1");
    ELS_ASSIGN_OR_RETURN(mean_node, entry.Field("mean"));
    ELS_ASSIGN_OR_RETURN(mean, mean_node.Numbers(3));
    ELS_ASSIGN_OR_RETURN(sigma_node, entry.Field("sigma"));
    ELS_ASSIGN_OR_RETURN(sigma, sigma_node.Numbers(3));
    Kind& kind = model.kinds_[Index(shape, size)];
    if (kind.count > 0) return entry.Error("a second entry for this shape and size");
    kind.count = static_cast<int>(count);
    kind.mean = {mean[0], mean[1], mean[2]};
    kind.sigma = {sigma[0], sigma[1], sigma[2]};
    if ((kind.mean.array() < 0).any() || (kind.sigma.array() < 0).any())
      return entry.Error("sizes and deviations must not be negative");
  }
  return model;
}

std::vector<SizeExample> SizeExamples(const Scene& scene) {
  std::vector<SizeExample> examples;
  for (const Object& o : scene.objects()) examples.push_back({o.shape, o.size, o.box.half_extents});
  return examples;
}

}  // namespace els
