#include "world/imagination.h"

#include "world/intersection.h"
#include "world/random.h"

namespace els {
namespace {

template <typename Enum>
Enum Pick(const std::string& name, std::optional<Enum> (*parse)(std::string_view), int count, Rng& rng) {
  if (std::optional<Enum> value = parse(name)) return *value;
  return static_cast<Enum>(rng.Index(count));
}

// Where object k goes: an offset from a placed object by a stated relation.
struct Anchor {
  const Relation* relation = nullptr;
  int placed = -1;    // the placed object
  bool subject = true;  // k is the relation's subject (else its object)
};

Anchor FindAnchor(const DependencyTree& tree, int k) {
  for (const Relation& r : tree.relations) {
    const int s = tree.mentions[r.subject].object, o = tree.mentions[r.object].object;
    if (s == k && o < k) return {&r, o, true};
    if (o == k && s < k) return {&r, s, false};
  }
  return {};
}

}  // namespace

StatusOr<Imagination> Imagine(const DependencyTree& tree, const WhereModel& where, const ImagineOptions& options) {
  if (tree.kind != UtteranceKind::kDescription)
    return InvalidArgument("only a description can be imagined; this is " + std::string(Name(tree.kind) == "refexp"
                                                                                             ? "a referring expression"
                                                                                             : "an instruction"));
  Rng rng(options.seed);
  Imagination result;
  for (size_t k = 0; k < tree.objects.size(); ++k) {
    const Attributes& a = tree.objects[k].attributes;
    Object o = MakeObject(Pick<Shape>(a.shape, ParseShape, 3, rng), Pick<Color>(a.color, ParseColor, 8, rng),
                          Pick<SizeClass>(a.size, ParseSize, 2, rng), Pick<Material>(a.material, ParseMaterial, 2, rng),
                          0, 0, rng.Uniform(0, 6.283185307179586));
    const Anchor anchor = FindAnchor(tree, static_cast<int>(k));
    bool clear = false;
    for (int attempt = 0; attempt < options.max_tries && !clear; ++attempt) {
      Eigen::Vector3d p;
      if (anchor.relation != nullptr) {
        ELS_ASSIGN_OR_RETURN(offset, where.SampleOffset(anchor.relation->name, rng));
        ++result.samples;
        p = result.scene.object(anchor.placed).box.center + (anchor.subject ? offset : Eigen::Vector3d(-offset));
      } else {
        const double spread = result.scene.empty() ? 0.5 : 3.0;
        p = Eigen::Vector3d(rng.Uniform(-spread, spread), rng.Uniform(-spread, spread), 0);
      }
      o.box.center = {p.x(), p.y(), o.box.half_extents.z()};  // on the ground
      clear = true;
      for (const Object& placed : result.scene.objects())
        if (IouAbove(o.box, placed.box, options.max_iou)) clear = false;
    }
    if (!clear) ++result.crowded;
    result.scene.Add(o);
  }
  return result;
}

}  // namespace els
