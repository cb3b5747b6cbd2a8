#include "world/imagination.h"

#include <cmath>

#include "world/intersection.h"
#include "world/random.h"

namespace els {
namespace {

int SubjectOf(const DependencyTree& t, const Relation& r) { return t.mentions[r.subject].object; }
int ObjectOf(const DependencyTree& t, const Relation& r) { return t.mentions[r.object].object; }

// The order objects are drawn in: first-mention order, except that a support
// or container goes before what rests on or in it (as far as that is
// possible: a cycle keeps first-mention order).
std::vector<int> DrawingOrder(const DependencyTree& tree) {
  const int n = static_cast<int>(tree.objects.size());
  std::vector<bool> drawn(static_cast<size_t>(n), false);
  std::vector<int> order;
  while (static_cast<int>(order.size()) < n) {
    int next = -1;
    for (int k = 0; k < n && next < 0; ++k) {
      if (drawn[k]) continue;
      bool waits = false;
      for (const Relation& r : tree.relations)
        waits |= IsStacking(r.name) && SubjectOf(tree, r) == k && !drawn[ObjectOf(tree, r)] && ObjectOf(tree, r) != k;
      if (!waits) next = k;
    }
    if (next < 0)
      for (int k = n - 1; k >= 0; --k)
        if (!drawn[k]) next = k;
    drawn[next] = true;
    order.push_back(next);
  }
  return order;
}

// A place for `o` resting in or on `support`: near its centre (a seeded
// offset, never quite zero, that keeps the footprint inside a bowl's wall),
// its bottom on the bowl's floor or on the support's top.
Eigen::Vector3d Rest(const Object& o, const Object& support, bool in, Rng& rng) {
  const Eigen::Vector3d& h = support.box.half_extents;
  const double reach = o.shape == Shape::kCube ? o.box.half_extents.head<2>().norm() : o.box.half_extents.x();
  const double slack = in ? std::max(0.0, (1 - kBowlWall) * h.x() - reach) : 0.25 * std::min(h.x(), reach);
  const double angle = rng.Uniform(0, 6.283185307179586), radius = slack * std::sqrt(rng.Uniform(0.04, 1));
  const double bottom = in ? support.box.center.z() - h.z() + kBowlWall * h.x() : support.box.center.z() + h.z();
  return {support.box.center.x() + radius * std::cos(angle), support.box.center.y() + radius * std::sin(angle),
          bottom + o.box.half_extents.z()};
}

}  // namespace

bool IsStacking(std::string_view relation) { return relation == "in" || relation == "on"; }

Anchor FindAnchor(const DependencyTree& tree, int k, const std::vector<bool>& drawn) {
  for (const Relation& r : tree.relations)
    if (IsStacking(r.name) && SubjectOf(tree, r) == k && drawn[ObjectOf(tree, r)]) return {&r, ObjectOf(tree, r), true};
  for (const Relation& r : tree.relations) {
    if (IsStacking(r.name)) continue;
    const int s = SubjectOf(tree, r), o = ObjectOf(tree, r);
    if (s == k && drawn[o]) return {&r, o, true};
    if (o == k && drawn[s]) return {&r, s, false};
  }
  return {};
}

Object DrawObject(const Attributes& a, const SizeModel& sizes, Rng& rng) {
  const SizeDraw kind = sizes.Sample(ParseShape(a.shape), ParseSize(a.size), rng);
  const std::optional<Color> color = ParseColor(a.color);
  const Color c = color ? *color : static_cast<Color>(rng.Index(8));
  const std::optional<Material> material = ParseMaterial(a.material);
  const Material m = material ? *material : static_cast<Material>(rng.Index(2));
  Object o{kind.shape, c, kind.size, m, {}};
  o.box.half_extents = kind.half_extents;
  return o;
}

bool Contains(const DependencyTree& tree, int container, int k) {
  for (const Relation& r : tree.relations)
    if (r.name == "in" && SubjectOf(tree, r) == k && ObjectOf(tree, r) == container) return true;
  return false;
}

StatusOr<Imagination> Imagine(const DependencyTree& said, const WhereModel& where, const SizeModel& sizes,
                              const ImagineOptions& options) {
  if (said.kind != UtteranceKind::kDescription)
    return InvalidArgument("only a description can be imagined; this is " + std::string(Name(said.kind) == "refexp"
                                                                                             ? "a referring expression"
                                                                                             : "an instruction"));
  ELS_ASSIGN_OR_RETURN(tree, StatedScene(said));
  Rng rng(options.seed);
  Imagination result;
  std::vector<Object> objects(tree.objects.size());
  std::vector<bool> drawn(tree.objects.size(), false);
  std::vector<int> placed;  // drawn objects, in drawing order
  for (int k : DrawingOrder(tree)) {
    Object o = DrawObject(tree.objects[k].attributes, sizes, rng);
    o.box.yaw_rad = rng.Uniform(0, 6.283185307179586);
    const Anchor anchor = FindAnchor(tree, k, drawn);
    // The stated relations between k and drawn objects that D_S can judge,
    // besides the anchor's: each draw is kept only if it satisfies them too
    // (rejection sampling from the product of their densities), else the
    // draw that satisfies most of them.
    std::vector<const Relation*> others;
    for (const Relation& r : tree.relations) {
      const int a = SubjectOf(tree, r), b = ObjectOf(tree, r);
      if (&r == anchor.relation || IsStacking(r.name) || !where.Knows(r.name)) continue;
      if ((a == k && drawn[b]) || (b == k && drawn[a])) others.push_back(&r);
    }
    Box best_box = o.box;
    int best = -1;  // relations the best clear draw satisfies; -1: none clear yet
    bool clear = false;
    for (int attempt = 0; attempt < options.max_tries && best < static_cast<int>(others.size()); ++attempt) {
      if (anchor.relation != nullptr && IsStacking(anchor.relation->name)) {
        o.box.center = Rest(o, objects[anchor.drawn], anchor.relation->name == "in", rng);
      } else {
        Eigen::Vector3d p;
        if (anchor.relation != nullptr) {
          ELS_ASSIGN_OR_RETURN(offset, where.SampleOffset(anchor.relation->name, rng));
          ++result.samples;
          p = objects[anchor.drawn].box.center + (anchor.subject ? offset : Eigen::Vector3d(-offset));
        } else {
          const double spread = placed.empty() ? 0.5 : 3.0;
          p = Eigen::Vector3d(rng.Uniform(-spread, spread), rng.Uniform(-spread, spread), 0);
        }
        o.box.center = {p.x(), p.y(), o.box.half_extents.z()};  // on the ground
      }
      clear = true;
      for (int j : placed)
        if (!Contains(tree, j, k) && IouAbove(o.box, objects[j].box, options.max_iou)) clear = false;
      if (!clear) continue;
      int satisfied = 0;
      for (const Relation* r : others) {
        const int a = SubjectOf(tree, *r), b = ObjectOf(tree, *r);
        const Box& subject = a == k ? o.box : objects[a].box;
        const Box& object = b == k ? o.box : objects[b].box;
        ELS_ASSIGN_OR_RETURN(p, where.TrustedProbability(r->name, subject, object));
        satisfied += p > options.min_probability;
      }
      if (satisfied > best) best = satisfied, best_box = o.box;
    }
    if (best >= 0) o.box = best_box;
    if (best < 0) ++result.crowded;
    objects[k] = o;
    drawn[k] = true;
    placed.push_back(k);
  }
  result.scene = Scene(std::move(objects));
  return result;
}

}  // namespace els
