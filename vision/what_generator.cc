#include "vision/what_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <Eigen/Cholesky>
#include <nlohmann/json.hpp>

#include "world/attributes.h"
#include "lang/base/json_text.h"
#include "lang/base/json_reader.h"

namespace els {
namespace {

struct Part {
  int begin, size;
};
// Shapes, colours, materials, sizes (see what_model.h for the layout).
constexpr int kMaxFullCovariance = 16;  // parts up to this size get a full covariance
constexpr std::array<Part, 4> kParts = {{{0, kCropCellFeatures},
                                         {kCropCellFeatures, kCropHueFeatures},
                                         {kCropCellFeatures + kCropHueFeatures, kCropColourFeatures - kCropHueFeatures},
                                         {kCropCellFeatures + kCropColourFeatures, 2}}};

int PartOf(const std::string& word) {
  auto in = [&word](std::span<const std::string> names) {
    return std::find(names.begin(), names.end(), word) != names.end();
  };
  if (in(ShapeNames())) return 0;
  if (in(ColorNames())) return 1;
  if (in(MaterialNames())) return 2;
  if (in(SizeNames())) return 3;
  return -1;
}

// The phrase's word for each part ("" when it leaves the part open).
std::array<std::string, 4> Stated(const Attributes& a) { return {a.shape, a.color, a.material, a.size}; }

}  // namespace

StatusOr<WhatGenerator> WhatGenerator::Train(std::span<const WhatExample> examples) {
  WhatGenerator g;
  std::vector<const WhatExample*> objects;
  for (const WhatExample& e : examples) {
    if (e.features.size() != kCropFeatures) return InvalidArgument("an example has the wrong number of features");
    if (!e.words.empty()) objects.push_back(&e);
  }
  if (objects.size() < 2) return InvalidArgument("G_A needs crops of at least two objects");
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(kCropFeatures), square = sum;
  for (const WhatExample* e : objects) {
    const Eigen::VectorXd f = e->features.cast<double>();
    sum += f;
    square += f.cwiseProduct(f);
  }
  const double n = static_cast<double>(objects.size());
  g.spread_ = ((square / n - (sum / n).cwiseAbs2()).cwiseMax(0).cwiseSqrt().array() + 1e-3).matrix().cast<float>();
  std::vector<std::string> names;
  for (const WhatExample* e : objects)
    for (const std::string& w : e->words)
      if (PartOf(w) >= 0 && std::find(names.begin(), names.end(), w) == names.end()) names.push_back(w);
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    Word word{name, PartOf(name), 0, {}, {}, {}};
    const Part part = kParts[static_cast<size_t>(word.part)];
    const bool full = part.size <= kMaxFullCovariance;
    Eigen::VectorXd s = Eigen::VectorXd::Zero(part.size), q = s;
    Eigen::MatrixXd outer = Eigen::MatrixXd::Zero(full ? part.size : 0, full ? part.size : 0);
    for (const WhatExample* e : objects) {
      if (std::find(e->words.begin(), e->words.end(), name) == e->words.end()) continue;
      const Eigen::VectorXd f = e->features.segment(part.begin, part.size).cast<double>();
      s += f;
      q += f.cwiseProduct(f);
      if (full) outer += f * f.transpose();
      ++word.count;
    }
    const double k = word.count;
    word.mean = (s / k).cast<float>();
    word.stddev = (q / k - (s / k).cwiseAbs2()).cwiseMax(0).cwiseSqrt().cast<float>();
    if (full) {
      Eigen::MatrixXd covariance = outer / k - (s / k) * (s / k).transpose();
      covariance.diagonal().array() += 1e-8;
      const Eigen::LLT<Eigen::MatrixXd> llt(covariance);
      if (llt.info() == Eigen::Success) word.factor = Eigen::MatrixXd(llt.matrixL()).cast<float>();  // else diagonal
    }
    g.words_.push_back(std::move(word));
  }
  return g;
}

const WhatGenerator::Word* WhatGenerator::Find(const std::string& name) const {
  for (const Word& w : words_)
    if (w.name == name) return &w;
  return nullptr;
}

StatusOr<Eigen::VectorXf> WhatGenerator::Sample(const Attributes& phrase, Rng& rng) const {
  Eigen::VectorXf f = Eigen::VectorXf::Zero(kCropFeatures);
  const std::array<std::string, 4> stated = Stated(phrase);
  for (int p = 0; p < 4; ++p) {
    const Word* word = nullptr;
    if (!stated[static_cast<size_t>(p)].empty()) {
      word = Find(stated[static_cast<size_t>(p)]);
      if (word == nullptr)
        return FailedPrecondition("the what generator has seen no \"" + stated[static_cast<size_t>(p)] + "\" object");
    } else {  // drawn by how often each word of this kind was seen
      int total = 0;
      for (const Word& w : words_) total += w.part == p ? w.count : 0;
      if (total == 0) continue;
      int pick = static_cast<int>(rng.Uniform() * total);
      for (const Word& w : words_)
        if (w.part == p && (pick -= w.count) < 0) {
          word = &w;
          break;
        }
    }
    const Part part = kParts[static_cast<size_t>(p)];
    Eigen::VectorXf z(part.size);
    for (int i = 0; i < part.size; ++i) z[i] = static_cast<float>(rng.Normal());
    const Eigen::VectorXf noise =
        word->factor.size() ? Eigen::VectorXf(word->factor * z) : Eigen::VectorXf(word->stddev.cwiseProduct(z));
    f.segment(part.begin, part.size) = word->mean + noise;
  }
  f.head(kCropCellFeatures) = f.head(kCropCellFeatures).cwiseMax(0).cwiseMin(1);  // cells are fractions
  return f;
}

double WhatGenerator::Distance(const Attributes& phrase, const Eigen::VectorXf& a, const Eigen::VectorXf& b) const {
  const std::array<std::string, 4> stated = Stated(phrase);
  const bool any = std::any_of(stated.begin(), stated.end(), [](const std::string& s) { return !s.empty(); });
  double sum = 0;
  int parts = 0;
  for (int p = 0; p < 4; ++p) {
    if (any && stated[static_cast<size_t>(p)].empty()) continue;
    const Part part = kParts[static_cast<size_t>(p)];
    double squared = 0;
    for (int i = part.begin; i < part.begin + part.size; ++i) squared += std::pow((a[i] - b[i]) / spread_[i], 2);
    sum += std::sqrt(squared / part.size);
    ++parts;
  }
  return parts ? sum / parts : 0;
}

std::string WhatGenerator::ToJson() const {
  auto vector = [](const Eigen::VectorXf& v) { return std::vector<float>(v.data(), v.data() + v.size()); };
  nlohmann::json words = nlohmann::json::object();
  for (const Word& w : words_) {
    words[w.name] = {{"count", w.count}, {"mean", vector(w.mean)}, {"stddev", vector(w.stddev)}};
    if (w.factor.size()) {  // row by row
      const Eigen::MatrixXf rows = w.factor.transpose();
      words[w.name]["factor"] = std::vector<float>(rows.data(), rows.data() + rows.size());
    }
  }
  const nlohmann::json doc = {{"format", "els-what-generator"}, {"version", 2}, {"features", kCropFeatures},
                              {"spread", vector(spread_)}, {"words", words}};
  return JsonText(doc);
}

StatusOr<WhatGenerator> WhatGenerator::FromJson(std::string_view text, const std::string& source) {
  using json_reader::Node;
  ELS_ASSIGN_OR_RETURN(doc, json_reader::Parse(text, source));
  const Node root(doc, source, "");
  ELS_RETURN_IF_ERROR(root.ExpectFormat("els-what-generator"));
  WhatGenerator g;
  ELS_ASSIGN_OR_RETURN(spread, root.Field("spread"));
  ELS_ASSIGN_OR_RETURN(spread_v, spread.Floats(kCropFeatures));
  g.spread_ = spread_v;
  ELS_ASSIGN_OR_RETURN(words, root.Field("words"));
  if (!words.json().is_object()) return words.Error("expected an object");
  for (const auto& [name, value] : words.json().items()) {
    const int p = PartOf(name);
    ELS_ASSIGN_OR_RETURN(entry, words.Field(name));
    if (p < 0) return entry.Error("not a shape, colour, material or size");
    const int size = kParts[static_cast<size_t>(p)].size;
    ELS_ASSIGN_OR_RETURN(count, entry.Field("count"));
    ELS_ASSIGN_OR_RETURN(k, count.Number());
    ELS_ASSIGN_OR_RETURN(mean, entry.Field("mean"));
    ELS_ASSIGN_OR_RETURN(mean_v, mean.Floats(static_cast<size_t>(size)));
    ELS_ASSIGN_OR_RETURN(stddev, entry.Field("stddev"));
    ELS_ASSIGN_OR_RETURN(stddev_v, stddev.Floats(static_cast<size_t>(size)));
    Eigen::MatrixXf factor;
    if (size <= kMaxFullCovariance && entry.json().contains("factor")) {
      ELS_ASSIGN_OR_RETURN(factor_node, entry.Field("factor"));
      ELS_ASSIGN_OR_RETURN(factor_v, factor_node.Floats(static_cast<size_t>(size * size)));
      factor = Eigen::Map<const Eigen::MatrixXf>(factor_v.data(), size, size).transpose();
    }
    g.words_.push_back({name, p, static_cast<int>(k), mean_v, stddev_v, factor});
  }
  return g;
}

}  // namespace els
