#include "vision/what_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "vision/detection_eval.h"
#include "vision/flat_space.h"
#include "vision/proposals.h"
#include "world/attributes.h"
#include "world/intersection.h"
#include "lang/base/json_text.h"
#include "lang/base/json_reader.h"

namespace els {
namespace {

constexpr int kCells = kCropCellFeatures / 2;
constexpr int kColourFeatures = kCropColourFeatures;
constexpr int kHueFeatures = kCropHueFeatures;  // the first colour features: hue, saturation, value
constexpr int kSpreadFeature = kHueFeatures + 1;  // the colour features' brightness spread
constexpr int kFeatures = kCropFeatures;
// A proposal overlapping an object by this much but less than 0.5 is
// neither that object nor empty, and is not trained on.
constexpr double kIgnoredIou = 0.25;
// An empty box keeps this far (metres) from every object, so that a surface
// lifted a little off its object is not taken for nothing.
constexpr double kEmptyClearance = 0.3;

// Which features a word's template may use: colours hue, saturation and
// value; materials all colour statistics; sizes the size, shapes and "object" the cells and the
// size.
Eigen::VectorXf FeatureMask(const std::string& word) {
  Eigen::VectorXf mask = Eigen::VectorXf::Zero(kFeatures);
  auto in = [&word](std::span<const std::string> names) {
    return std::find(names.begin(), names.end(), word) != names.end();
  };
  if (in(ColorNames())) {
    mask.segment(2 * kCells, kHueFeatures).setOnes();
  } else if (in(MaterialNames())) {
    mask.segment(2 * kCells, kColourFeatures).setOnes();
  } else if (in(SizeNames())) {
    mask.tail(2).setOnes();
  } else {  // shapes and "object": geometry alone
    mask.head(2 * kCells).setOnes();
    mask.tail(2).setOnes();
  }
  return mask;
}

// The materials share a layer of ReLU units over their features (the colour
// statistics). Shapes have none: 64 units over the cells and the size named
// the shapes at true boxes better, but at proposals worse (a proposal sits a
// little off its object).
constexpr int kMaterialUnits = 32;

bool IsMaterial(const std::string& word) {
  return std::find(MaterialNames().begin(), MaterialNames().end(), word) != MaterialNames().end();
}

std::vector<std::string> Attribute(const Attributes& a) {
  std::vector<std::string> words;
  for (const std::string* w : {&a.color, &a.shape, &a.size, &a.material})
    if (!w->empty()) words.push_back(*w);
  return words;
}

// Colour statistics of a set of sRGB colours in [0, 1], written to out[0..12).
void ColourStatistics(const std::vector<Eigen::Vector3d>& colours, float* out) {
  if (colours.empty()) return;
  const double n = static_cast<double>(colours.size());
  double bright_sum = 0, bright_square = 0, saturation = 0, highlights = 0, whites = 0, top_bright = 0;
  std::vector<float> brightness;
  Eigen::Vector3d rgb = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& c : colours) {
    const double b = c.mean(), top = c.maxCoeff();
    rgb += c;
    bright_sum += b;
    bright_square += b * b;
    saturation += top > 1e-6 ? (top - c.minCoeff()) / top : 0;
    highlights += top > 0.9;
    whites += c.minCoeff() > 0.75;
    top_bright = std::max(top_bright, b);
    brightness.push_back(static_cast<float>(b));
  }
  rgb /= n;
  const double b = bright_sum / n;
  const double spread = std::sqrt(std::max(0.0, bright_square / n - b * b));
  std::nth_element(brightness.begin(), brightness.begin() + brightness.size() / 2, brightness.end());
  const double median = brightness[brightness.size() / 2];
  double glints = 0;
  for (float v : brightness) glints += v > 1.5 * median + 0.05;
  // Hue, saturation and value of the mean colour: hue carries over to
  // other renderers and lighting much better than the raw values do.
  const double top = rgb.maxCoeff(), low = rgb.minCoeff(), sat = top > 1e-6 ? (top - low) / top : 0;
  double hue = 0;
  if (top - low > 1e-6) {
    if (top == rgb.x()) hue = (rgb.y() - rgb.z()) / (top - low);
    else if (top == rgb.y()) hue = 2 + (rgb.z() - rgb.x()) / (top - low);
    else hue = 4 + (rgb.x() - rgb.y()) / (top - low);
  }
  hue *= std::numbers::pi / 3;
  // A linear template over cos and sin of the hue is one bump half a turn
  // wide; its second and third harmonics let it be narrower (brown lies
  // between red and yellow). They are weighed by the saturation, as the
  // hue of a gray is a faint tint.
  const float colour[kColourFeatures] = {
      static_cast<float>(sat * std::cos(hue)), static_cast<float>(sat * std::sin(hue)),
      static_cast<float>(std::cos(hue)),       static_cast<float>(std::sin(hue)),
      static_cast<float>(sat),                 static_cast<float>(top),
      static_cast<float>(sat * std::cos(2 * hue)), static_cast<float>(sat * std::sin(2 * hue)),
      static_cast<float>(sat * std::cos(3 * hue)), static_cast<float>(sat * std::sin(3 * hue)),
      static_cast<float>(saturation / n),      static_cast<float>(spread),
      static_cast<float>(highlights / n),      static_cast<float>(spread / (b + 1e-3)),
      static_cast<float>(glints / n + whites / n), static_cast<float>(top_bright - b)};
  std::copy(colour, colour + kColourFeatures, out);
}

std::vector<std::string> Words(const Object& o) {
  return {std::string(Name(o.color)), std::string(Name(o.shape)), std::string(Name(o.size)),
          std::string(Name(o.material))};
}

}  // namespace

void AddViewExamples(const Scene& scene, const std::vector<int>& visible, const FeatureMap& map, Rng& rng,
                     std::vector<WhatExample>& out) {
  for (int i : visible) out.push_back({CropFeatures(map, scene.object(i).box), Words(scene.object(i))});
  for (const Proposal& p : ProposeBoxes(map)) {
    std::vector<std::string> words;
    double best = 0;
    for (int i : visible) {
      const double iou = Iou3d(p.box, scene.object(i).box);
      if (iou >= 0.5) words = Words(scene.object(i));
      best = std::max(best, iou);
    }
    if (best >= kIgnoredIou && best < 0.5) continue;
    out.push_back({CropFeatures(map, p.box), words});
  }
  for (int e = 0, tries = 0; e < 2 && tries < 50; ++tries) {
    const double r = rng.Uniform() < 0.5 ? 0.35 : 0.7;
    const Box empty{{rng.Uniform(-3.5, 3.5), rng.Uniform(-3.5, 3.5), r}, {r, r, r}, rng.Uniform(0, 1.6)};
    Box clear = empty;
    clear.half_extents.head<2>().array() += kEmptyClearance;
    if (std::any_of(scene.objects().begin(), scene.objects().end(),
                    [&clear](const Object& o) { return Interpenetrate(clear, o.box); }))
      continue;
    out.push_back({CropFeatures(map, empty), {}});
    ++e;
  }
}

void AddImageExamples(const Scene& scene, const std::vector<int>& visible, const FeatureMap& map, const ImageRgb8& rgb,
                      const Camera& camera, Rng& rng, std::vector<WhatExample>& out) {
  std::vector<Box> rects;
  for (int i : visible) {
    rects.push_back(ImageRect(scene.object(i).box, camera));
    out.push_back({ImageCropFeatures(rgb, rects.back()), Words(scene.object(i))});
  }
  for (const Proposal& p : ProposeBoxes(map)) {
    const Box rect = ImageRect(p.box, camera);
    std::vector<std::string> words;
    double best = 0;
    for (size_t k = 0; k < visible.size(); ++k) {
      const double iou = Iou2d(rect, rects[k]);
      if (iou >= 0.5) words = Words(scene.object(visible[k]));
      best = std::max(best, iou);
    }
    if (best >= kIgnoredIou && best < 0.5) continue;
    out.push_back({ImageCropFeatures(rgb, rect), words});
  }
  for (int e = 0, tries = 0; e < 2 && tries < 50; ++tries) {
    const double w = rng.Uniform(8, 40), h = rng.Uniform(8, 40);
    const Box empty{{rng.Uniform(w, camera.width - w), rng.Uniform(h, camera.height - h), 0}, {w, h, 0}, 0};
    if (std::any_of(rects.begin(), rects.end(), [&empty](const Box& r) { return Iou2d(empty, r) > 0; })) continue;
    out.push_back({ImageCropFeatures(rgb, empty), {}});
    ++e;
  }
}

Eigen::VectorXf CropFeatures(const FeatureMap& map, const Box& box) {
  Eigen::VectorXf f = Eigen::VectorXf::Zero(kFeatures);
  const MapGrid& g = map.grid();
  const Eigen::Vector3d ax = box.AxisX(), ay = box.AxisY();
  // 8x8x8 cells over the box, 10% larger than it. Each holds the shares of
  // its 3x3x3 samples' voxels that are occupied and seen free, so that a box
  // moved by less than a cell moves them a little. A map of lifted views
  // alone (its D_A is trained on such maps) also counts its shapes' insides.
  const bool lifted = map.lifted_only();
  const Eigen::Vector3d half = box.half_extents * 1.1;
  constexpr int kSamples = kCropCells * kCropSamples;  // along each axis
  constexpr float share = 1.0f / (kCropSamples * kCropSamples * kCropSamples);
  // The samples' offsets from the box's centre, in voxels, along each axis.
  std::array<Eigen::Vector3d, kSamples> along_x, along_y, along_z;
  for (int s = 0; s < kSamples; ++s) {
    const double t = ((s + 0.5) / kSamples * 2 - 1) / g.voxel_m;
    along_x[s] = ax * (t * half.x());
    along_y[s] = ay * (t * half.y());
    along_z[s] = Eigen::Vector3d::UnitZ() * (t * half.z());
  }
  const Eigen::Vector3d centre = (box.center - g.min_corner) / g.voxel_m;
  for (int w = 0; w < kSamples; ++w)
    for (int v = 0; v < kSamples; ++v) {
      const Eigen::Vector3d row = centre + along_z[w] + along_y[v];
      const int cells = (w / kCropSamples * kCropCells + v / kCropSamples) * kCropCells;
      for (int u = 0; u < kSamples; ++u) {
        const Eigen::Vector3d q = row + along_x[u];
        const int x = static_cast<int>(std::floor(q.x())), y = static_cast<int>(std::floor(q.y())),
                  z = static_cast<int>(std::floor(q.z()));
        if (x < 0 || y < 0 || z < 0 || x >= g.nx || y >= g.ny || z >= g.nz) continue;
        const size_t index = map.Index(x, y, z);
        const int cell = cells + u / kCropSamples;
        if (map.occupied(index) || (lifted && map.inside(index) > map.free(index))) {
          f[cell] += share;
        } else if (map.free(index) > 0) {
          f[kCells + cell] += share;
        }
      }
    }
  // Colour of the occupied voxels inside the box.
  const double reach = box.half_extents.head<2>().norm();
  std::vector<Eigen::Vector3d> colours;
  const int x0 = std::max(0, static_cast<int>((box.center.x() - reach - g.min_corner.x()) / g.voxel_m));
  const int x1 = std::min(g.nx - 1, static_cast<int>((box.center.x() + reach - g.min_corner.x()) / g.voxel_m));
  const int y0 = std::max(0, static_cast<int>((box.center.y() - reach - g.min_corner.y()) / g.voxel_m));
  const int y1 = std::min(g.ny - 1, static_cast<int>((box.center.y() + reach - g.min_corner.y()) / g.voxel_m));
  const int z1 = std::min(g.nz - 1, static_cast<int>((box.center.z() + box.half_extents.z() - g.min_corner.z()) / g.voxel_m));
  for (int z = 1; z <= z1; ++z)
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const size_t i = map.Index(x, y, z);
        if (!map.occupied(i)) continue;
        const Eigen::Vector3d d = map.Center(x, y, z) - box.center;
        if (std::abs(d.dot(ax)) > box.half_extents.x() || std::abs(d.dot(ay)) > box.half_extents.y()) continue;
        colours.push_back(map.color(i).cast<double>());
      }
  ColourStatistics(colours, f.data() + 2 * kCells);
  const double size = box.half_extents.maxCoeff();
  f[2 * kCells + kColourFeatures] = static_cast<float>(size);
  f[2 * kCells + kColourFeatures + 1] = static_cast<float>(size * size);
  return f;
}

void PaintCrop(const Eigen::VectorXf& features, const Box& box, FeatureMap& map) {
  const MapGrid& g = map.grid();
  const float* colour = features.data() + 2 * kCells;
  // The mean colour back from its hue, saturation and value.
  const double hue = std::atan2(colour[3], colour[2]) * 3 / std::numbers::pi;  // in sixths of a turn
  const double sat = std::clamp<double>(colour[4], 0, 1), value = std::clamp<double>(colour[5], 0, 1);
  auto channel = [&](double n) {
    const double k = std::fmod(n + hue + 6, 6);
    return value - value * sat * std::clamp(std::min(k, 4 - k), 0.0, 1.0);
  };
  const Eigen::Vector3f mean(static_cast<float>(channel(5)), static_cast<float>(channel(3)),
                             static_cast<float>(channel(1)));
  const float brightness = mean.mean();
  // Lightened no further than white, so that the mean colour crops back.
  const float swing = brightness > 1e-3f ? std::clamp(std::min(colour[kSpreadFeature] / brightness,
                                                               1 / mean.maxCoeff() - 1), 0.0f, 1.0f)
                                         : 0.0f;
  const Eigen::Vector3d ax = box.AxisX(), ay = box.AxisY();
  const Eigen::Vector3d half = box.half_extents * 1.1;  // the crop's cells, as CropFeatures lays them
  const double reach = half.head<2>().norm();
  auto index = [&](double v, double lo, int n) {
    return std::clamp(static_cast<int>(std::floor((v - lo) / g.voxel_m)), 0, n - 1);
  };
  const Eigen::Vector3d& c = box.center;
  for (int z = index(c.z() - half.z(), g.min_corner.z(), g.nz); z <= index(c.z() + half.z(), g.min_corner.z(), g.nz); ++z)
    for (int y = index(c.y() - reach, g.min_corner.y(), g.ny); y <= index(c.y() + reach, g.min_corner.y(), g.ny); ++y)
      for (int x = index(c.x() - reach, g.min_corner.x(), g.nx); x <= index(c.x() + reach, g.min_corner.x(), g.nx); ++x) {
        const Eigen::Vector3d d = map.Center(x, y, z) - c;
        int cell[3];
        const double q[3] = {d.dot(ax) / half.x(), d.dot(ay) / half.y(), d.z() / half.z()};
        bool inside = true;
        for (int a = 0; a < 3; ++a) {
          inside = inside && std::abs(q[a]) <= 1;
          cell[a] = std::clamp(static_cast<int>(std::floor((q[a] + 1) / 2 * kCropCells)), 0, kCropCells - 1);
        }
        if (!inside) continue;
        const int at = (cell[2] * kCropCells + cell[1]) * kCropCells + cell[0];
        // The cell's likeliest state: occupied, seen free or unknown.
        const float occupied = features[at], free = features[kCells + at], unknown = 1 - occupied - free;
        const bool is_occupied = occupied >= free && occupied >= unknown, is_free = !is_occupied && free >= unknown;
        const float shade = 1 + ((x + y + z) % 2 ? swing : -swing);
        map.Paint(map.Index(x, y, z), is_occupied ? FeatureMap::kMeasured : 0, is_free ? FeatureMap::kMeasured : 0,
                  (mean * shade).cwiseMin(1.0f));
      }
}

Eigen::VectorXf ImageCropFeatures(const ImageRgb8& image, const Box& rect) {
  Eigen::VectorXf f = Eigen::VectorXf::Zero(kFeatures);
  const int u0 = std::clamp(static_cast<int>(rect.center.x() - rect.half_extents.x()), 0, image.width - 1);
  const int u1 = std::clamp(static_cast<int>(rect.center.x() + rect.half_extents.x()), 0, image.width - 1);
  const int v0 = std::clamp(static_cast<int>(rect.center.y() - rect.half_extents.y()), 0, image.height - 1);
  const int v1 = std::clamp(static_cast<int>(rect.center.y() + rect.half_extents.y()), 0, image.height - 1);
  auto pixel = [&image](int u, int v) -> Eigen::Vector3d {
    return Eigen::Vector3d(image.at(u, v, 0), image.at(u, v, 1), image.at(u, v, 2)) / 255.0;
  };
  // The background: the median of the border's pixels, channel by channel.
  std::vector<double> border[3];
  for (int u = u0; u <= u1; ++u)
    for (int v : {v0, v1})
      for (int c = 0; c < 3; ++c) border[c].push_back(pixel(u, v)[c]);
  for (int v = v0; v <= v1; ++v)
    for (int u : {u0, u1})
      for (int c = 0; c < 3; ++c) border[c].push_back(pixel(u, v)[c]);
  Eigen::Vector3d background;
  for (int c = 0; c < 3; ++c) {
    std::nth_element(border[c].begin(), border[c].begin() + border[c].size() / 2, border[c].end());
    background[c] = border[c][border[c].size() / 2];
  }
  constexpr int kGrid = 16;
  std::vector<Eigen::Vector3d> foreground;
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const Eigen::Vector3d c = pixel(u, v);
      const bool object = (c - background).cwiseAbs().maxCoeff() > 0.08;
      const int gx = std::min(kGrid - 1, (u - u0) * kGrid / std::max(1, u1 - u0 + 1));
      const int gy = std::min(kGrid - 1, (v - v0) * kGrid / std::max(1, v1 - v0 + 1));
      const double area = static_cast<double>(kGrid * kGrid) / ((u1 - u0 + 1) * (v1 - v0 + 1));
      f[gy * kGrid + gx] += static_cast<float>(object * area);
      f[kGrid * kGrid + gy * kGrid + gx] += static_cast<float>(c.mean() * area);
      if (object) foreground.push_back(c);
    }
  ColourStatistics(foreground, f.data() + 2 * kCells);
  const double height = 2 * rect.half_extents.y() / image.height;
  f[2 * kCells + kColourFeatures] = static_cast<float>(height);
  f[2 * kCells + kColourFeatures + 1] = static_cast<float>(height * height);
  return f;
}

StatusOr<WhatModel> WhatModel::Train(std::span<const WhatExample> examples, const WhatTrainingOptions& o) {
  if (examples.empty()) return InvalidArgument("no examples to train the what detector on");
  const int n = static_cast<int>(examples.size());
  WhatModel model;
  model.words_ = {"object"};
  for (const WhatExample& e : examples) {
    if (e.features.size() != kFeatures) return InvalidArgument("an example has the wrong number of features");
    for (const std::string& w : e.words)
      if (std::find(model.words_.begin(), model.words_.end(), w) == model.words_.end()) model.words_.push_back(w);
  }
  std::sort(model.words_.begin() + 1, model.words_.end());
  const int m = static_cast<int>(model.words_.size());
  Eigen::MatrixXf X(n, kFeatures), Y = Eigen::MatrixXf::Zero(n, m);
  for (int i = 0; i < n; ++i) {
    X.row(i) = examples[i].features.transpose();
    Y(i, 0) = examples[i].words.empty() ? 0 : 1;
    for (const std::string& w : examples[i].words)
      Y(i, std::find(model.words_.begin(), model.words_.end(), w) - model.words_.begin()) = 1;
  }
  model.mean_ = X.colwise().mean().transpose();
  model.scale_ = ((X.rowwise() - model.mean_.transpose()).array().square().colwise().mean().sqrt().transpose())
                     .cwiseMax(1e-3f)
                     .cwiseInverse();
  X = ((X.rowwise() - model.mean_.transpose()).array().rowwise() * model.scale_.transpose().array()).matrix();
  Eigen::MatrixXf mask(kFeatures, m);
  for (int w = 0; w < m; ++w) mask.col(w) = FeatureMask(model.words_[w]);
  // "object" learns from every crop; the attribute words only from crops of
  // objects (they are p(word | object)).
  Eigen::MatrixXf weight = Eigen::MatrixXf::Ones(n, m);
  for (int i = 0; i < n; ++i)
    if (examples[i].words.empty()) weight.row(i).tail(m - 1).setZero();
  const Eigen::RowVectorXf counts = weight.colwise().sum().cwiseMax(1.0f);
  // The parameters: templates W (features x words) and biases b; the
  // materials' unit layer over their features `inputs` (XU, standardised):
  // weights U (inputs x units), biases c, and unit templates V (units x
  // words, zero off the materials); A is the units' outputs. Without
  // material words the layer has no units.
  std::vector<int> inputs;
  Eigen::RowVectorXf material = Eigen::RowVectorXf::Zero(m);
  model.unit_layer_.assign(static_cast<size_t>(m), -1);
  for (int w = 0; w < m; ++w) {
    if (!IsMaterial(model.words_[w])) continue;
    material[w] = 1;
    model.unit_layer_[static_cast<size_t>(w)] = 0;
    if (inputs.empty())
      for (int f = 0; f < kFeatures; ++f)
        if (mask(f, w) != 0) inputs.push_back(f);
  }
  const int d = static_cast<int>(inputs.size()), units = inputs.empty() ? 0 : kMaterialUnits;
  Eigen::MatrixXf XU(n, d), U(d, units), V = Eigen::MatrixXf::Zero(units, m), A;
  Eigen::MatrixXf c = Eigen::MatrixXf::Zero(1, units);
  for (int k = 0; k < d; ++k) XU.col(k) = X.col(inputs[static_cast<size_t>(k)]);
  Rng rng(o.seed);
  const float spread = 1 / std::sqrt(static_cast<float>(std::max(1, d)));
  for (int u = 0; u < units; ++u)
    for (int k = 0; k < d; ++k) U(k, u) = static_cast<float>(rng.Normal()) * spread;
  // Full-batch Adam on cross-entropy and an L2 term.
  const float beta1 = 0.9f, beta2 = 0.999f, eps = 1e-8f, rate = static_cast<float>(o.learning_rate);
  const float l2 = static_cast<float>(o.l2);
  struct Moments {
    Eigen::MatrixXf first, second;
  };
  auto step = [&](Eigen::Ref<Eigen::MatrixXf> p, Moments& s, const Eigen::MatrixXf& g, int epoch) {
    if (s.first.size() == 0) s.first = s.second = Eigen::MatrixXf::Zero(g.rows(), g.cols());
    const float c1 = 1 - std::pow(beta1, epoch), c2 = 1 - std::pow(beta2, epoch);
    s.first = beta1 * s.first + (1 - beta1) * g;
    s.second = beta2 * s.second + (1 - beta2) * g.cwiseProduct(g);
    p -= (rate * (s.first / c1).array() / ((s.second / c2).array().sqrt() + eps)).matrix();
  };
  Eigen::MatrixXf W = Eigen::MatrixXf::Zero(kFeatures, m), b = Eigen::MatrixXf::Zero(1, m);
  Moments sW, sb, sU, sV, sc;
  // The parameters at the epoch of the lowest objective (cross-entropy and
  // the L2 term): each word's own, or the unit layer's with the materials'
  // (at a constant step the objective spikes now and then, and the last
  // epoch may fall on a spike).
  Eigen::MatrixXf best_W = W, best_b = b, best_U = U, best_V = V, best_c = c;
  Eigen::RowVectorXf best_word = Eigen::RowVectorXf::Constant(m, std::numeric_limits<float>::infinity());
  float best_layer = std::numeric_limits<float>::infinity();
  Eigen::MatrixXf P(n, m), back;
  for (int epoch = 1; epoch <= o.epochs; ++epoch) {
    P.noalias() = X * W;
    P.rowwise() += b.row(0);
    A.noalias() = XU * U;
    A = (A.rowwise() + c.row(0)).cwiseMax(0);
    P.noalias() += A * V;
    // Cross-entropy is softplus(-z) where the word holds, softplus(z) where not.
    const Eigen::ArrayXXf z = P.array() * (1 - 2 * Y.array());
    Eigen::RowVectorXf objective = ((z.max(0) + (-z.abs()).exp().log1p()) * weight.array()).colwise().sum() / counts.array();
    objective += 0.5f * l2 * W.colwise().squaredNorm();
    objective += 0.5f * l2 * V.colwise().squaredNorm();
    const float layer_objective = (objective.array() * material.array()).sum() + 0.5f * l2 * U.squaredNorm();
    const bool layer_better = units > 0 && layer_objective < best_layer;
    if (layer_better) {
      best_layer = layer_objective;
      best_U = U;
      best_V = V;
      best_c = c;
    }
    for (int w = 0; w < m; ++w) {
      if (material[w] != 0 ? !layer_better : objective[w] >= best_word[w]) continue;
      best_word[w] = objective[w];
      best_W.col(w) = W.col(w);
      best_b(0, w) = b(0, w);
    }
    // The gradient of the mean cross-entropy by the scores: (sigmoid - y)
    // where it counts.
    P = (((-P.array()).exp() + 1).inverse() - Y.array()) * weight.array();
    P = P.array().rowwise() / counts.array();
    step(W, sW, (X.transpose() * P + l2 * W).cwiseProduct(mask), epoch);
    step(b, sb, P.colwise().sum(), epoch);
    back.noalias() = P * V.transpose();
    back = back.cwiseProduct((A.array() > 0).cast<float>().matrix());
    step(V, sV, ((A.transpose() * P + l2 * V).array().rowwise() * material.array()).matrix(), epoch);
    step(U, sU, XU.transpose() * back + l2 * U, epoch);
    step(c, sc, back.colwise().sum(), epoch);
  }
  for (int w = 0; w < m; ++w) {
    model.templates_.push_back(best_W.col(w));
    model.biases_.push_back(best_b(0, w));
    model.unit_templates_.push_back(material[w] != 0 ? Eigen::VectorXf(best_V.col(w)) : Eigen::VectorXf());
  }
  if (units > 0) model.units_.push_back({inputs, best_U.transpose(), best_c.transpose()});
  return model;
}

std::vector<std::string> WhatModel::Words() const { return words_; }

double WhatModel::Probability(size_t w, const Eigen::VectorXf& x, std::vector<Eigen::VectorXf>& outputs) const {
  float s = templates_[w].dot(x) + biases_[w];
  if (const int l = unit_layer_[w]; l >= 0) {
    const Units& layer = units_[static_cast<size_t>(l)];
    Eigen::VectorXf& a = outputs[static_cast<size_t>(l)];
    if (a.size() == 0) {
      Eigen::VectorXf in(static_cast<Eigen::Index>(layer.inputs.size()));
      for (size_t k = 0; k < layer.inputs.size(); ++k) in[static_cast<Eigen::Index>(k)] = x[layer.inputs[k]];
      a = (layer.weights * in + layer.bias).cwiseMax(0);
    }
    s += unit_templates_[w].dot(a);
  }
  return 1.0 / (1.0 + std::exp(-static_cast<double>(s)));
}

StatusOr<size_t> WhatModel::WordIndex(std::string_view word) const {
  const auto it = std::find(words_.begin(), words_.end(), word);
  if (it == words_.end())
    return FailedPrecondition("the what detector has no template for \"" + std::string(word) +
                              "\" (its training data had none)");
  return static_cast<size_t>(it - words_.begin());
}

StatusOr<double> WhatModel::WordProbability(std::string_view word, const Eigen::VectorXf& features) const {
  ELS_ASSIGN_OR_RETURN(w, WordIndex(word));
  if (features.size() != mean_.size()) return InvalidArgument("features of the wrong size");
  std::vector<Eigen::VectorXf> outputs(units_.size());
  return Probability(w, ((features - mean_).array() * scale_.array()).matrix(), outputs);
}

StatusOr<double> WhatModel::Score(const Attributes& phrase, const Eigen::VectorXf& features) const {
  std::vector<std::string> words = Attribute(phrase);
  words.insert(words.begin(), "object");
  if (features.size() != mean_.size()) return InvalidArgument("features of the wrong size");
  const Eigen::VectorXf x = ((features - mean_).array() * scale_.array()).matrix();
  std::vector<Eigen::VectorXf> outputs(units_.size());
  double score = 1;
  for (const std::string& word : words) {
    ELS_ASSIGN_OR_RETURN(w, WordIndex(word));
    score *= Probability(w, x, outputs);
  }
  return score;
}

std::string WhatModel::ToJson() const {
  auto vector = [](const Eigen::VectorXf& v) { return std::vector<float>(v.data(), v.data() + v.size()); };
  nlohmann::json units = nlohmann::json::array();
  for (const Units& layer : units_) {
    const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = layer.weights;
    units.push_back({{"inputs", layer.inputs},
                     {"weights", std::vector<float>(rows.data(), rows.data() + rows.size())},
                     {"bias", vector(layer.bias)}});
  }
  nlohmann::json templates = nlohmann::json::object();
  for (size_t w = 0; w < words_.size(); ++w) {
    nlohmann::json entry = {{"weights", vector(templates_[w])}, {"bias", biases_[w]}};
    if (unit_layer_[w] >= 0) {
      entry["layer"] = unit_layer_[w];
      entry["unit_weights"] = vector(unit_templates_[w]);
    }
    templates[words_[w]] = std::move(entry);
  }
  const nlohmann::json doc = {{"format", "els-what"}, {"version", 2},        {"features", mean_.size()},
                              {"mean", vector(mean_)}, {"scale", vector(scale_)}, {"units", units},
                              {"templates", templates}};
  return JsonText(doc);
}

StatusOr<WhatModel> WhatModel::FromJson(std::string_view text, const std::string& source) {
  using json_reader::Node;
  ELS_ASSIGN_OR_RETURN(doc, json_reader::Parse(text, source));
  const Node root(doc, source, "");
  ELS_RETURN_IF_ERROR(root.ExpectFormat("els-what"));
  WhatModel model;
  ELS_ASSIGN_OR_RETURN(mean, root.Field("mean"));
  ELS_ASSIGN_OR_RETURN(mean_v, mean.Floats(kFeatures));
  model.mean_ = mean_v;
  ELS_ASSIGN_OR_RETURN(scale, root.Field("scale"));
  ELS_ASSIGN_OR_RETURN(scale_v, scale.Floats(kFeatures));
  model.scale_ = scale_v;
  // Version 1 files have no units.
  static const nlohmann::json kNoUnits = nlohmann::json::array();
  const Node units = root.Has("units") ? root.Field("units").value() : Node(kNoUnits, source, "units");
  ELS_ASSIGN_OR_RETURN(layers, units.ArraySize());
  for (size_t l = 0; l < layers; ++l) {
    const Node layer = units.At(l);
    Units u;
    ELS_ASSIGN_OR_RETURN(inputs, layer.Field("inputs"));
    ELS_ASSIGN_OR_RETURN(count, inputs.ArraySize());
    for (size_t k = 0; k < count; ++k) {
      ELS_ASSIGN_OR_RETURN(f, inputs.At(k).Number());
      if (f != std::floor(f) || f < 0 || f >= kFeatures) return inputs.At(k).Error("expected a feature index");
      u.inputs.push_back(static_cast<int>(f));
    }
    ELS_ASSIGN_OR_RETURN(bias, layer.Field("bias"));
    ELS_ASSIGN_OR_RETURN(size, bias.ArraySize());
    ELS_ASSIGN_OR_RETURN(bias_v, bias.Floats(size));
    u.bias = bias_v;
    ELS_ASSIGN_OR_RETURN(weights, layer.Field("weights"));
    ELS_ASSIGN_OR_RETURN(weights_v, weights.Floats(size * count));
    u.weights = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        weights_v.data(), static_cast<Eigen::Index>(size), static_cast<Eigen::Index>(count));
    model.units_.push_back(std::move(u));
  }
  ELS_ASSIGN_OR_RETURN(templates, root.Field("templates"));
  if (!templates.json().is_object()) return templates.Error("expected an object");
  for (const auto& [word, value] : templates.json().items()) {
    ELS_ASSIGN_OR_RETURN(entry, templates.Field(word));
    ELS_ASSIGN_OR_RETURN(weights, entry.Field("weights"));
    ELS_ASSIGN_OR_RETURN(w, weights.Floats(kFeatures));
    ELS_ASSIGN_OR_RETURN(bias, entry.Field("bias"));
    ELS_ASSIGN_OR_RETURN(b, bias.Number());
    int layer = -1;
    Eigen::VectorXf unit_weights;
    if (entry.Has("layer")) {
      ELS_ASSIGN_OR_RETURN(l, entry.Field("layer"));
      ELS_ASSIGN_OR_RETURN(index, l.Number());
      if (index != std::floor(index) || index < 0 || index >= static_cast<double>(model.units_.size()))
        return l.Error("expected the index of a unit layer");
      layer = static_cast<int>(index);
      ELS_ASSIGN_OR_RETURN(v, entry.Field("unit_weights"));
      ELS_ASSIGN_OR_RETURN(v_f, v.Floats(static_cast<size_t>(model.units_[static_cast<size_t>(layer)].bias.size())));
      unit_weights = v_f;
    }
    model.words_.push_back(word);
    model.templates_.push_back(w);
    model.biases_.push_back(static_cast<float>(b));
    model.unit_layer_.push_back(layer);
    model.unit_templates_.push_back(unit_weights);
  }
  if (std::find(model.words_.begin(), model.words_.end(), "object") == model.words_.end())
    return templates.Error("needs an \"object\" template");
  return model;
}

}  // namespace els
