#include "world/where_model.h"

#include <algorithm>
#include <cmath>

#include "lang/lexicon.h"
#include "lang/base/json_text.h"
#include "lang/base/json_reader.h"
#include "world/relations.h"

namespace els {
namespace {

constexpr int kFeatures = 9;
constexpr int kHidden = 16;
constexpr double kScale = 1.0 / 3.0;  // metres to network inputs

Eigen::Matrix<double, kFeatures, 1> Features(const Box& subject, const Box& object) {
  Eigen::Matrix<double, kFeatures, 1> f;
  f << subject.center - object.center, subject.half_extents, object.half_extents;
  return f * kScale;
}

int RelationIndex(std::string_view name) {
  const auto names = RelationNames();
  for (size_t r = 0; r < names.size(); ++r)
    if (names[r] == name) return static_cast<int>(r);
  return -1;
}

double Sigmoid(double s) { return 1.0 / (1.0 + std::exp(-s)); }

}  // namespace

StatusOr<WhereModel> WhereModel::Train(std::span<const WhereExample> all, const WhereTrainingOptions& o) {
  Rng rng(o.seed);
  // A seeded subset, if there are too many examples.
  std::vector<size_t> chosen(all.size());
  for (size_t i = 0; i < chosen.size(); ++i) chosen[i] = i;
  for (size_t i = 0; i + 1 < chosen.size() && i < o.max_examples; ++i)
    std::swap(chosen[i], chosen[i + rng.Index(static_cast<int>(chosen.size() - i))]);
  chosen.resize(std::min(chosen.size(), o.max_examples));
  const int n = static_cast<int>(chosen.size());
  Eigen::MatrixXd X(n, kFeatures);
  for (int i = 0; i < n; ++i) X.row(i) = Features(all[chosen[i]].subject, all[chosen[i]].object).transpose();

  WhereModel model;
  const auto names = RelationNames();
  model.relations_.resize(names.size());
  for (size_t r = 0; r < names.size(); ++r) {
    Eigen::VectorXd y(n);
    std::vector<Eigen::Vector3d> offsets;
    for (int i = 0; i < n; ++i) {
      const WhereExample& e = all[chosen[i]];
      y[i] = (e.holds >> r) & 1u;
      if (y[i] > 0) offsets.push_back(e.subject.center - e.object.center);
    }
    const int positives = static_cast<int>(offsets.size());
    if (positives < o.min_examples || n - positives < o.min_examples) continue;

    // D_S: 9 -> 16 tanh -> sigmoid, full-batch Adam on cross-entropy.
    Classifier c;
    for (int k = 0; k < c.w1.size(); ++k) c.w1.data()[k] = rng.Uniform(-1, 1);
    c.b1.setZero();
    for (int k = 0; k < kHidden; ++k) c.w2[k] = rng.Uniform(-1, 1);
    Eigen::MatrixXd m1 = Eigen::MatrixXd::Zero(kHidden, kFeatures), v1 = m1;
    Eigen::VectorXd mb1 = Eigen::VectorXd::Zero(kHidden), vb1 = mb1, m2 = mb1, v2 = mb1;
    double mb2 = 0, vb2 = 0;
    const double beta1 = 0.9, beta2 = 0.999, eps = 1e-8;
    // Buffers reused by every epoch (n can be large).
    Eigen::MatrixXd H(n, kHidden), dZ(n, kHidden);
    Eigen::VectorXd ds(n);
    for (int epoch = 1; epoch <= o.epochs; ++epoch) {
      H.noalias() = X * c.w1.transpose();
      H = (H.rowwise() + c.b1.transpose()).array().tanh();
      ds.noalias() = H * c.w2;
      ds = ((ds.array() + c.b2).unaryExpr([](double v) { return Sigmoid(v); }).matrix() - y) / n;
      const Eigen::VectorXd gw2 = H.transpose() * ds;
      const double gb2 = ds.sum();
      dZ = ((ds * c.w2.transpose()).array() * (1 - H.array().square())).matrix();
      const Eigen::MatrixXd gw1 = dZ.transpose() * X;
      const Eigen::VectorXd gb1 = dZ.colwise().sum().transpose();
      const double c1 = 1 - std::pow(beta1, epoch), c2 = 1 - std::pow(beta2, epoch);
      auto adam = [&](auto& w, auto& m, auto& v, const auto& g) {
        m = beta1 * m + (1 - beta1) * g;
        v = beta2 * v + (1 - beta2) * g.cwiseProduct(g);
        w -= (o.learning_rate * (m / c1).array() / ((v / c2).array().sqrt() + eps)).matrix();
      };
      adam(c.w1, m1, v1, gw1);
      adam(c.b1, mb1, vb1, gb1);
      adam(c.w2, m2, v2, gw2);
      mb2 = beta1 * mb2 + (1 - beta1) * gb2;
      vb2 = beta2 * vb2 + (1 - beta2) * gb2 * gb2;
      c.b2 -= o.learning_rate * (mb2 / c1) / (std::sqrt(vb2 / c2) + eps);
    }

    // G_S: a mixture of diagonal Gaussians over the positives' offsets, by EM.
    Mixture g;
    const int k_count = std::min(o.components, positives);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero(), var = Eigen::Vector3d::Zero();
    for (const auto& x : offsets) mean += x;
    mean /= positives;
    for (const auto& x : offsets) var += (x - mean).cwiseAbs2();
    var /= positives;
    for (int k = 0; k < k_count; ++k) {
      g.weights.push_back(1.0 / k_count);
      g.means.push_back(offsets[rng.Index(positives)]);
      g.sigmas.push_back(var.cwiseSqrt().cwiseMax(0.02));
    }
    std::vector<double> resp(static_cast<size_t>(positives) * k_count);
    for (int iteration = 0; iteration < 50; ++iteration) {
      for (int i = 0; i < positives; ++i) {
        double total = 0;
        for (int k = 0; k < k_count; ++k) {
          const Eigen::Vector3d z = (offsets[i] - g.means[k]).cwiseQuotient(g.sigmas[k]);
          const double density = g.weights[k] * std::exp(-0.5 * z.squaredNorm()) / g.sigmas[k].prod();
          resp[i * k_count + k] = density;
          total += density;
        }
        for (int k = 0; k < k_count; ++k) resp[i * k_count + k] = total > 0 ? resp[i * k_count + k] / total : 1.0 / k_count;
      }
      for (int k = 0; k < k_count; ++k) {
        double weight = 0;
        Eigen::Vector3d m = Eigen::Vector3d::Zero(), s = Eigen::Vector3d::Zero();
        for (int i = 0; i < positives; ++i) {
          weight += resp[i * k_count + k];
          m += resp[i * k_count + k] * offsets[i];
        }
        if (weight < 1e-9) continue;
        m /= weight;
        for (int i = 0; i < positives; ++i) s += resp[i * k_count + k] * (offsets[i] - m).cwiseAbs2();
        g.weights[k] = weight / positives;
        g.means[k] = m;
        g.sigmas[k] = (s / weight).cwiseSqrt().cwiseMax(0.02);
      }
    }
    model.relations_[r] = Learned{std::move(c), std::move(g)};
  }
  return model;
}

const WhereModel::Learned* WhereModel::Find(std::string_view relation) const {
  const int r = RelationIndex(relation);
  if (r < 0 || r >= static_cast<int>(relations_.size()) || !relations_[r]) return nullptr;
  return &*relations_[r];
}

bool WhereModel::Knows(std::string_view relation) const {
  const auto learned = LearnedRelation(relation);
  return learned && Find(learned->first) != nullptr;
}

StatusOr<double> WhereModel::Probability(std::string_view relation, const Box& subject, const Box& object) const {
  if (const auto learned = LearnedRelation(relation); learned && learned->second)
    return Probability(learned->first, object, subject);
  const Learned* l = Find(relation);
  if (l == nullptr) return FailedPrecondition("the where model has not learned \"" + std::string(relation) + "\"");
  const Eigen::Matrix<double, kHidden, 1> h = (l->classifier.w1 * Features(subject, object) + l->classifier.b1).array().tanh();
  return Sigmoid(l->classifier.w2.dot(h) + l->classifier.b2);
}

StatusOr<double> WhereModel::TrustedProbability(std::string_view relation, const Box& subject,
                                                const Box& object) const {
  if ((subject.center - object.center).head<2>().cwiseAbs().maxCoeff() <= kTrustedOffsetM)
    return Probability(relation, subject, object);
  Object a, b;
  a.box = subject;
  b.box = object;
  return Holds(relation, a, b) ? 1.0 : 0.0;
}

StatusOr<Eigen::Vector3d> WhereModel::SampleOffset(std::string_view relation, Rng& rng) const {
  if (const auto learned = LearnedRelation(relation); learned && learned->second) {
    ELS_ASSIGN_OR_RETURN(offset, SampleOffset(learned->first, rng));
    return Eigen::Vector3d(-offset);
  }
  const Learned* l = Find(relation);
  if (l == nullptr) return FailedPrecondition("the where model has not learned \"" + std::string(relation) + "\"");
  const Mixture& g = l->mixture;
  double u = rng.Uniform();
  size_t k = 0;
  while (k + 1 < g.weights.size() && u >= g.weights[k]) u -= g.weights[k++];
  const Eigen::Vector3d noise(rng.Normal(), rng.Normal(), rng.Normal());
  return Eigen::Vector3d(g.means[k] + g.sigmas[k].cwiseProduct(noise));
}

std::string WhereModel::ToJson() const {
  using Json = nlohmann::json;
  auto vector = [](const auto& v) {
    Json a = Json::array();
    for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
    return a;
  };
  Json relations = Json::object();
  const auto names = RelationNames();
  for (size_t r = 0; r < relations_.size(); ++r) {
    if (!relations_[r]) continue;
    const Learned& l = *relations_[r];
    Json w1 = Json::array();
    for (int i = 0; i < l.classifier.w1.rows(); ++i) w1.push_back(vector(Eigen::VectorXd(l.classifier.w1.row(i))));
    Json means = Json::array(), sigmas = Json::array();
    for (size_t k = 0; k < l.mixture.weights.size(); ++k) {
      means.push_back(vector(l.mixture.means[k]));
      sigmas.push_back(vector(l.mixture.sigmas[k]));
    }
    relations[names[r]] = {{"classifier", {{"w1", w1}, {"b1", vector(l.classifier.b1)}, {"w2", vector(l.classifier.w2)},
                                            {"b2", l.classifier.b2}}},
                           {"mixture", {{"weights", l.mixture.weights}, {"means", means}, {"sigmas", sigmas}}}};
  }
  Json doc = {{"format", "els-where"}, {"version", 1}, {"relations", relations}};
  return JsonText(doc);
}

StatusOr<WhereModel> WhereModel::FromJson(std::string_view text, const std::string& source) {
  using json_reader::Node;
  ELS_ASSIGN_OR_RETURN(doc, json_reader::Parse(text, source));
  const Node root(doc, source, "");
  ELS_RETURN_IF_ERROR(root.ExpectFormat("els-where"));
  ELS_ASSIGN_OR_RETURN(relations, root.Field("relations"));
  if (!relations.json().is_object()) return relations.Error("expected an object");
  WhereModel model;
  model.relations_.resize(RelationNames().size());
  auto numbers = [](const Node& node, size_t n) -> StatusOr<Eigen::VectorXd> {
    ELS_ASSIGN_OR_RETURN(values, node.Numbers(n));
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<long>(n)));
  };
  for (const auto& [name, value] : relations.json().items()) {
    const int r = RelationIndex(name);
    ELS_ASSIGN_OR_RETURN(entry, relations.Field(name));
    if (r < 0) return entry.Error("not a relation");
    Learned l;
    ELS_ASSIGN_OR_RETURN(classifier, entry.Field("classifier"));
    ELS_ASSIGN_OR_RETURN(w1, classifier.Field("w1"));
    ELS_ASSIGN_OR_RETURN(rows, w1.ArraySize());
    if (rows != kHidden) return w1.Error("expected " + std::to_string(kHidden) + " rows");
    for (int i = 0; i < kHidden; ++i) {
      ELS_ASSIGN_OR_RETURN(row, numbers(w1.At(static_cast<size_t>(i)), kFeatures));
      l.classifier.w1.row(i) = row.transpose();
    }
    ELS_ASSIGN_OR_RETURN(b1, classifier.Field("b1"));
    ELS_ASSIGN_OR_RETURN(b1v, numbers(b1, kHidden));
    l.classifier.b1 = b1v;
    ELS_ASSIGN_OR_RETURN(w2, classifier.Field("w2"));
    ELS_ASSIGN_OR_RETURN(w2v, numbers(w2, kHidden));
    l.classifier.w2 = w2v;
    ELS_ASSIGN_OR_RETURN(b2, classifier.Field("b2"));
    ELS_ASSIGN_OR_RETURN(b2v, b2.Number());
    l.classifier.b2 = b2v;
    ELS_ASSIGN_OR_RETURN(mixture, entry.Field("mixture"));
    ELS_ASSIGN_OR_RETURN(weights, mixture.Field("weights"));
    ELS_ASSIGN_OR_RETURN(k_count, weights.ArraySize());
    if (k_count == 0) return weights.Error("expected at least one component");
    ELS_ASSIGN_OR_RETURN(wv, numbers(weights, k_count));
    ELS_ASSIGN_OR_RETURN(means, mixture.Field("means"));
    ELS_ASSIGN_OR_RETURN(sigmas, mixture.Field("sigmas"));
    ELS_ASSIGN_OR_RETURN(mean_count, means.ArraySize());
    ELS_ASSIGN_OR_RETURN(sigma_count, sigmas.ArraySize());
    if (mean_count != k_count || sigma_count != k_count) return mixture.Error("needs one mean and sigma per weight");
    for (size_t k = 0; k < k_count; ++k) {
      ELS_ASSIGN_OR_RETURN(m, numbers(means.At(k), 3));
      ELS_ASSIGN_OR_RETURN(s, numbers(sigmas.At(k), 3));
      if ((s.array() <= 0).any()) return sigmas.At(k).Error("standard deviations must be positive");
      l.mixture.weights.push_back(wv[static_cast<long>(k)]);
      l.mixture.means.push_back(m);
      l.mixture.sigmas.push_back(s);
    }
    model.relations_[r] = std::move(l);
  }
  return model;
}

std::vector<WhereExample> PairExamples(const Scene& scene) {
  const auto names = RelationNames();
  std::vector<WhereExample> examples;
  for (size_t i = 0; i < scene.size(); ++i) {
    for (size_t j = 0; j < scene.size(); ++j) {
      if (i == j) continue;
      WhereExample e{scene.object(i).box, scene.object(j).box, 0};
      for (size_t r = 0; r < names.size(); ++r)
        if (Holds(names[r], scene.object(i), scene.object(j))) e.holds |= 1u << r;
      examples.push_back(e);
    }
  }
  return examples;
}

}  // namespace els
