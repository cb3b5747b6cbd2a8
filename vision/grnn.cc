#include "vision/grnn.h"

#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#include <glog/logging.h>
#include <torch/torch.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <limits>

#include "lang/base/format.h"

namespace els {
namespace {

namespace F = torch::nn::functional;

// The view's camera for an image x image picture of it.
Camera Resized(const Camera& c, int side) {
  Camera r = c;
  const double sx = static_cast<double>(side) / c.width, sy = static_cast<double>(side) / c.height;
  r.width = r.height = side;
  r.fx *= sx;
  r.cx *= sx;
  r.fy *= sy;
  r.cy *= sy;
  return r;
}

torch::Tensor ImageTensor(const ImageRgb8& image, int side) {
  torch::Tensor t = torch::from_blob(const_cast<uint8_t*>(image.pixels.data()), {image.height, image.width, 3},
                                     torch::kUInt8)
                        .permute({2, 0, 1})
                        .unsqueeze(0)
                        .to(torch::kFloat32)
                        .div(255);
  return F::interpolate(t, F::InterpolateFuncOptions()
                               .size(std::vector<int64_t>{side, side})
                               .mode(torch::kBilinear)
                               .align_corners(false));
}

// The layers. Without gradients, their convolutions call oneDNN directly:
// libtorch sends a small batch-1 convolution to the reference BLAS, which is
// far slower (vision/README.md). With them, libtorch's own convolution,
// whose oneDNN backward is fast (mkldnn_convolution's is not): train at
// batch 2 or more. Upsampling is nearest, then a convolution.
struct Model : torch::nn::Module {
  Model(const GrnnOptions& o) {
    const int c = o.channels;
    auto conv2 = [&](const char* name, int in, int out) {
      return register_module(name, torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 3).padding(1)));
    };
    auto conv3 = [&](const char* name, int in, int out) {
      return register_module(name, torch::nn::Conv3d(torch::nn::Conv3dOptions(in, out, 3).padding(1)));
    };
    enc1 = conv2("enc1", o.depth_input ? 4 : 3, c);
    enc2 = conv2("enc2", c, c);
    enc3 = conv2("enc3", c, c);
    in3 = conv3("in3", 3 * c + 2, c);
    down = conv3("down", c, 2 * c);
    mid = conv3("mid", 2 * c, 2 * c);
    up = conv3("up", 2 * c, c);
    out3 = conv3("out3", 2 * c, c);
    alpha = register_module("alpha", torch::nn::Conv1d(torch::nn::Conv1dOptions(c, 1, 1)));
    dec1 = conv2("dec1", c, c);
    dec2 = conv2("dec2", c, c);
    dec3 = conv2("dec3", c, 3);
  }
  torch::nn::Conv2d enc1{nullptr}, enc2{nullptr}, enc3{nullptr}, dec1{nullptr}, dec2{nullptr}, dec3{nullptr};
  torch::nn::Conv3d in3{nullptr}, down{nullptr}, mid{nullptr}, up{nullptr}, out3{nullptr};
  torch::nn::Conv1d alpha{nullptr};
};

// A 3-wide convolution of `layer`'s weights (padded to keep the size, or
// halve it at stride 2).
template <typename Layer>
torch::Tensor Conv(const Layer& layer, const torch::Tensor& x, int64_t stride = 1) {
  const int64_t dims = x.dim() - 2;
  const std::vector<int64_t> one(static_cast<size_t>(dims), 1), strides(static_cast<size_t>(dims), stride);
  if (torch::GradMode::is_enabled())
    return at::convolution(x, layer->weight, layer->bias, strides, one, one, false, std::vector<int64_t>(dims, 0), 1);
  return at::mkldnn_convolution(x.contiguous(), layer->weight, layer->bias, one, strides, one, 1);
}

// The opacity of each column of C x N features, in [0, 1] (one matmul: a
// 1-wide convolution would be N tiny ones).
torch::Tensor Opacity(const torch::nn::Conv1d& layer, const torch::Tensor& features) {
  const int64_t c = features.size(0);
  return torch::sigmoid(torch::matmul(layer->weight.reshape({1, c}), features.reshape({c, -1})) + layer->bias)
      .reshape({-1});
}

torch::Tensor Doubled(const torch::Tensor& x) {
  const std::vector<double> two(static_cast<size_t>(x.dim() - 2), 2.0);
  return F::interpolate(x, F::InterpolateFuncOptions().scale_factor(two).mode(torch::kNearest));
}

// What the view-prediction head reads of one target camera, at the encoder's
// (S/2)^2 cells.
struct RaySamples {
  torch::Tensor index;   // cells * K voxel indices front to back (G, a zero column, outside the grid)
  torch::Tensor inside;  // cells x 1 x K: 1 where the sample lies in the grid
  torch::Tensor depths;  // K sample depths
  torch::Tensor exit;    // cells: the depth where the ray leaves the grid's box
  torch::Tensor hits;    // cells: 1 where the ray crosses the box
  std::vector<double> ground;  // cells: the depth where the ray sinks into the grid's lowest layer
};

// What the target view says of its rays: the depth of each cell, and which
// samples lie in free space (0) or on a surface other than the ground (1).
struct RayTargets {
  torch::Tensor depth, counted;    // cells
  torch::Tensor occupied, judged;  // cells x 1 x K
};

class TorchGrnn final : public Grnn {
 public:
  explicit TorchGrnn(const GrnnOptions& o) : o_(o) {
    torch::manual_seed(o.seed);
    torch::set_num_threads(o.threads);
    model_ = std::make_shared<Model>(o);
    optimizer_ = NewOptimizer(*model_);
    for (int z = 0; z < o.grid_z; ++z)
      for (int y = 0; y < o.grid_xy; ++y)
        for (int x = 0; x < o.grid_xy; ++x) centres_.push_back(GrnnVoxelCentre(o, x, y, z));
  }

  StatusOr<GrnnLoss> Train(std::span<const GrnnExample> batch) override {
    ELS_RETURN_IF_ERROR(Check(batch));
    return Guarded([&]() -> GrnnLoss {
      model_->train();
      optimizer_->zero_grad();
      const auto [rgb, depth, occupancy, solid] = BatchLoss(batch);
      (rgb + o_.depth_weight * depth + o_.occupancy_weight * occupancy + o_.solid_weight * solid).backward();
      GrnnLoss loss{rgb.item<double>(), depth.item<double>(), occupancy.item<double>(), solid.item<double>()};
      if (group_) AverageOverGroup(loss);
      optimizer_->step();
      ++steps_;
      return loss;
    });
  }

  StatusOr<GrnnLoss> Loss(std::span<const GrnnExample> examples) override {
    ELS_RETURN_IF_ERROR(Check(examples));
    return Guarded([&] {
      torch::NoGradGuard no_grad;
      model_->eval();
      GrnnLoss sum;
      for (const GrnnExample& e : examples) {
        const auto [rgb, depth, occupancy, solid] = BatchLoss(std::span(&e, 1));
        sum.rgb += rgb.item<double>();
        sum.depth += depth.item<double>();
        sum.occupancy += occupancy.item<double>();
        sum.solid += solid.item<double>();
      }
      const double n = std::max<double>(1, static_cast<double>(examples.size()));
      return GrnnLoss{sum.rgb / n, sum.depth / n, sum.occupancy / n, sum.solid / n};
    });
  }

  StatusOr<ImageRgb8> Predict(std::span<const GrnnView> inputs, const Camera& camera) override {
    for (const GrnnView& v : inputs) ELS_RETURN_IF_ERROR(CheckView(v, o_.depth_input));
    if (camera.width < 1 || camera.height < 1) return InvalidArgument("a camera of no pixels");
    return Guarded([&] {
      torch::NoGradGuard no_grad;
      model_->eval();
      torch::Tensor rgb = View(Lift({inputs}), {Rays(camera)})[0][0];  // 3 x S x S
      rgb = rgb.clamp(0, 1).mul(255).round().to(torch::kUInt8).permute({1, 2, 0}).contiguous();
      ImageRgb8 image(o_.image, o_.image, 3);
      std::copy(rgb.data_ptr<uint8_t>(), rgb.data_ptr<uint8_t>() + image.pixels.size(), image.pixels.begin());
      return image;
    });
  }

  StatusOr<std::vector<float>> Occupancy(std::span<const GrnnView> views) override {
    for (const GrnnView& v : views) ELS_RETURN_IF_ERROR(CheckView(v, o_.depth_input));
    return Guarded([&] {
      torch::NoGradGuard no_grad;
      model_->eval();
      const torch::Tensor p = Opacity(model_->alpha, Lift({views}).reshape({o_.channels, -1})).contiguous();
      return std::vector<float>(p.data_ptr<float>(), p.data_ptr<float>() + p.numel());
    });
  }

  Status Join(const GrnnGroup& g) override {
    if (g.ranks < 1 || g.rank < 0 || g.rank >= g.ranks) return InvalidArgument("a group's rank is from 0 to ranks - 1");
    if (g.ranks == 1) return Status::Ok();
    const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(g.timeout_s * 1000));
    try {
      c10d::TCPStoreOptions so;
      so.port = static_cast<uint16_t>(g.port);
      so.isServer = g.rank == 0;
      so.numWorkers = static_cast<size_t>(g.ranks);
      so.timeout = timeout;
      auto store = c10::make_intrusive<c10d::TCPStore>(g.host, so);
      auto options = c10d::ProcessGroupGloo::Options::create(timeout);
      const bool loopback = g.host == "127.0.0.1" || g.host == "localhost";
      options->devices.push_back(loopback ? c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1")
                                          : c10d::ProcessGroupGloo::createDefaultDevice());
      group_ = c10::make_intrusive<c10d::ProcessGroupGloo>(store, g.rank, g.ranks, options);
      ranks_ = g.ranks;
      torch::NoGradGuard no_grad;
      std::vector<torch::Tensor> flat{Flat(model_->parameters())};
      group_->broadcast(flat)->wait();
      Unflat(flat[0], model_->parameters());
    } catch (const std::exception& e) {
      group_.reset();
      return IoError(Format("rank %d of %d cannot join at %s:%d: %s", g.rank, g.ranks, g.host.c_str(), g.port, FirstLine(e.what()).c_str()));
    }
    return Status::Ok();
  }

  StatusOr<bool> AnyStops(bool mine) override {
    if (!group_) return mine;
    return Guarded([&] {
      std::vector<torch::Tensor> flag{torch::full({1}, mine ? 1.0f : 0.0f)};
      c10d::AllreduceOptions max;
      max.reduceOp = c10d::ReduceOp::MAX;
      group_->allreduce(flag, max)->wait();
      return flag[0].item<float>() > 0;
    });
  }

  Status Save(const std::string& path) override {
    const std::string temp = path + ".partial";
    try {
      torch::serialize::OutputArchive archive, model, optimizer;
      model_->save(model);
      optimizer_->save(optimizer);
      archive.write("model", model);
      archive.write("optimizer", optimizer);
      archive.write("steps", torch::tensor(steps_, torch::kInt64));
      archive.write("recipe", c10::IValue(recipe_));
      archive.save_to(temp);
    } catch (const std::exception& e) {
      std::remove(temp.c_str());
      return IoError(path + ": cannot save the GRNN: " + FirstLine(e.what()));
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
      std::remove(temp.c_str());
      return IoError(path + ": cannot rename the saved GRNN into place");
    }
    return Status::Ok();
  }

  // Into a new model first: libtorch takes a saved tensor of another shape
  // as it is.
  Status Load(const std::string& path) override {
    auto loaded = std::make_shared<Model>(o_);
    std::unique_ptr<torch::optim::Adam> optimizer;
    torch::Tensor steps;
    c10::IValue recipe;
    try {
      torch::serialize::InputArchive archive, model, state;
      archive.load_from(path);
      archive.read("model", model);
      loaded->load(model);
      const auto want = model_->named_parameters(), got = loaded->named_parameters();
      for (const auto& p : want)
        if (!got.contains(p.key()) || got[p.key()].sizes() != p.value().sizes())
          return Corrupt(path + ": its " + p.key() + " does not fit these options (another image, grid, channels or input)");
      optimizer = NewOptimizer(*loaded);
      archive.read("optimizer", state);
      optimizer->load(state);
      archive.read("steps", steps);
      if (!archive.try_read("recipe", recipe) || !recipe.isString()) recipe = std::string();
    } catch (const std::exception& e) {
      return Corrupt(path + ": not a GRNN's weights: " + FirstLine(e.what()));
    }
    model_ = loaded;
    optimizer_ = std::move(optimizer);
    steps_ = steps.item<int64_t>();
    recipe_ = recipe.toStringRef();
    return Status::Ok();
  }

  int64_t Parameters() const override {
    int64_t n = 0;
    for (const torch::Tensor& p : model_->parameters()) n += p.numel();
    return n;
  }

  std::vector<float> Weights() const override {
    torch::NoGradGuard no_grad;
    const torch::Tensor flat = Flat(model_->parameters());
    return std::vector<float>(flat.data_ptr<float>(), flat.data_ptr<float>() + flat.numel());
  }

  int64_t steps() const override { return steps_; }
  void set_recipe(std::string recipe) override { recipe_ = std::move(recipe); }
  const std::string& recipe() const override { return recipe_; }

 private:
  std::unique_ptr<torch::optim::Adam> NewOptimizer(Model& model) const {
    return std::make_unique<torch::optim::Adam>(model.parameters(), torch::optim::AdamOptions(o_.learning_rate));
  }

  static std::string FirstLine(const std::string& what) { return what.substr(0, what.find('\n')); }

  // libtorch and Gloo report by exceptions.
  template <typename F>
  auto Guarded(F&& f) -> StatusOr<decltype(f())> {
    try {
      return f();
    } catch (const std::exception& e) {
      return Internal("libtorch: " + FirstLine(e.what()));
    }
  }

  static Status CheckView(const GrnnView& v, bool needs_depth) {
    if (v.rgb.width != v.camera.width || v.rgb.height != v.camera.height || v.rgb.channels != 3)
      return InvalidArgument(Format("a %dx%d view has a %dx%d camera", v.rgb.width, v.rgb.height, v.camera.width,
                                    v.camera.height));
    if (!v.depth.pixels.empty() && (v.depth.width != v.rgb.width || v.depth.height != v.rgb.height))
      return InvalidArgument(Format("a %dx%d view has a %dx%d depth map", v.rgb.width, v.rgb.height, v.depth.width,
                                    v.depth.height));
    if (needs_depth && v.depth.pixels.empty()) return InvalidArgument("this GRNN lifts RGB-D views: a view has no depth");
    return Status::Ok();
  }

  Status Check(std::span<const GrnnExample> examples) const {
    for (const GrnnExample& e : examples) {
      for (const GrnnView& v : e.inputs) ELS_RETURN_IF_ERROR(CheckView(v, o_.depth_input));
      ELS_RETURN_IF_ERROR(CheckView(e.target, false));
      if (!e.solid.empty() && e.solid.size() != centres_.size())
        return InvalidArgument(Format("an example's solids have %zu voxels, the grid %zu", e.solid.size(), centres_.size()));
    }
    return Status::Ok();
  }

  static torch::Tensor Flat(const std::vector<torch::Tensor>& tensors) {
    std::vector<torch::Tensor> parts;
    for (const torch::Tensor& t : tensors) parts.push_back(t.detach().reshape({-1}));
    return torch::cat(parts);
  }

  static void Unflat(const torch::Tensor& flat, const std::vector<torch::Tensor>& tensors) {
    int64_t at = 0;
    for (const torch::Tensor& t : tensors) {
      t.detach().copy_(flat.slice(0, at, at + t.numel()).reshape(t.sizes()));
      at += t.numel();
    }
  }

  // The group's mean gradient replaces this rank's, and the group's mean
  // losses this rank's.
  void AverageOverGroup(GrnnLoss& loss) {
    std::vector<torch::Tensor> grads;
    for (const torch::Tensor& p : model_->parameters()) grads.push_back(p.grad());
    std::vector<torch::Tensor> flat{
        torch::cat({Flat(grads), torch::tensor({static_cast<float>(loss.rgb), static_cast<float>(loss.depth),
                                                static_cast<float>(loss.occupancy), static_cast<float>(loss.solid)})})};
    group_->allreduce(flat)->wait();
    flat[0].div_(ranks_);
    Unflat(flat[0], grads);
    const int64_t n = flat[0].numel();
    loss = {flat[0][n - 4].item<double>(), flat[0][n - 3].item<double>(), flat[0][n - 2].item<double>(),
            flat[0][n - 1].item<double>()};
  }

  // For each voxel centre, the index of the encoder cell it projects into
  // (cells = (S/2)^2), or `cells` (a zero column) when out of view.
  torch::Tensor Unprojection(const Camera& camera) const {
    const Camera c = Resized(camera, o_.image);
    const int half = o_.image / 2;
    std::vector<int64_t> index(centres_.size());
    for (size_t i = 0; i < centres_.size(); ++i) {
      const Eigen::Vector3d p = c.Project(centres_[i]);
      const int u = static_cast<int>(std::floor(p.x() / 2)), v = static_cast<int>(std::floor(p.y() / 2));
      index[i] = p.z() > 0 && u >= 0 && v >= 0 && u < half && v < half ? v * half + u : half * half;
    }
    return torch::tensor(index, torch::kInt64);
  }

  // The ray through the centre of each cell of the target's (S/2)^2 grid,
  // sampled ray_samples times between the nearest and farthest depth of the
  // grid's box in this camera.
  RaySamples Rays(const Camera& camera) const {
    const Camera c = Resized(camera, o_.image);
    const int half = o_.image / 2, k = o_.ray_samples;
    const int gx = o_.grid_xy, gy = o_.grid_xy, gz = o_.grid_z;
    const int64_t voxels = static_cast<int64_t>(centres_.size()), cells = static_cast<int64_t>(half) * half;
    double near = std::numeric_limits<double>::infinity(), far = 0;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p(corner & 1 ? o_.hi.x() : o_.lo.x(), corner & 2 ? o_.hi.y() : o_.lo.y(),
                              corner & 4 ? o_.hi.z() : o_.lo.z());
      const double d = (c.X_WC.inverse() * p).z();
      near = std::min(near, d);
      far = std::max(far, d);
    }
    near = std::max(near, 0.05);
    std::vector<double> depths(static_cast<size_t>(k));
    for (int s = 0; s < k; ++s) depths[static_cast<size_t>(s)] = near + (far - near) * (s + 0.5) / k;
    std::vector<int64_t> index(static_cast<size_t>(cells * k));
    std::vector<float> inside(index.size()), exit(static_cast<size_t>(cells)), hits(static_cast<size_t>(cells));
    std::vector<double> ground(static_cast<size_t>(cells));
    const double layer_top = o_.lo.z() + (o_.hi.z() - o_.lo.z()) / o_.grid_z;
    const Eigen::Vector3d size = o_.hi - o_.lo, origin = c.X_WC.translation();
    size_t i = 0;
    for (int v = 0; v < half; ++v)
      for (int u = 0; u < half; ++u) {
        const Eigen::Vector3d d_C(((u + 0.5) * 2 - c.cx) / c.fx, ((v + 0.5) * 2 - c.cy) / c.fy, 1);
        // Where the ray (origin + depth * dir) enters and leaves the box.
        const Eigen::Vector3d dir = c.X_WC.linear() * d_C;
        double enter = 0, leave = std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3; ++a) {
          if (std::abs(dir[a]) < 1e-12) {
            if (origin[a] < o_.lo[a] || origin[a] > o_.hi[a]) leave = -1;
            continue;
          }
          const double t1 = (o_.lo[a] - origin[a]) / dir[a], t2 = (o_.hi[a] - origin[a]) / dir[a];
          enter = std::max(enter, std::min(t1, t2));
          leave = std::min(leave, std::max(t1, t2));
        }
        const size_t cell = static_cast<size_t>(v) * half + u;
        hits[cell] = leave > enter ? 1 : 0;
        ground[cell] = dir.z() < 0 ? (layer_top - origin.z()) / dir.z() : std::numeric_limits<double>::infinity();
        exit[cell] = leave > enter ? static_cast<float>(leave) : 0;
        for (int s = 0; s < k; ++s, ++i) {
          const Eigen::Vector3d q = (c.X_WC * (d_C * depths[static_cast<size_t>(s)]) - o_.lo).cwiseQuotient(size);
          const int x = static_cast<int>(std::floor(q.x() * gx)), y = static_cast<int>(std::floor(q.y() * gy)),
                    z = static_cast<int>(std::floor(q.z() * gz));
          const bool in = x >= 0 && y >= 0 && z >= 0 && x < gx && y < gy && z < gz;
          index[i] = in ? (static_cast<int64_t>(z) * gy + y) * gx + x : voxels;
          inside[i] = in ? 1 : 0;
        }
      }
    return {torch::tensor(index, torch::kInt64), torch::tensor(inside).reshape({cells, 1, k}),
            torch::tensor(depths, torch::kFloat32), torch::tensor(exit), torch::tensor(hits), std::move(ground)};
  }

  // A view as the encoder's input: 3 (or 4, with depth / 10 m) x S x S.
  torch::Tensor Input(const GrnnView& view) const {
    torch::Tensor rgb = ImageTensor(view.rgb, o_.image);
    if (!o_.depth_input) return rgb;
    torch::Tensor depth = torch::from_blob(const_cast<float*>(view.depth.pixels.data()),
                                           {1, 1, view.depth.height, view.depth.width}, torch::kFloat32)
                              .div(10);
    depth = F::interpolate(depth, F::InterpolateFuncOptions()
                                      .size(std::vector<int64_t>{o_.image, o_.image})
                                      .mode(torch::kNearest));
    return torch::cat({rgb, depth}, 1);
  }

  // Each scene's views encoded, unprojected, averaged and refined: B x C x
  // D x H x W. The views and scenes go through each layer together.
  torch::Tensor Lift(const std::vector<std::span<const GrnnView>>& scenes) {
    const int half = o_.image / 2, c = o_.channels;
    const int64_t cells = static_cast<int64_t>(half) * half, voxels = static_cast<int64_t>(centres_.size());
    std::vector<torch::Tensor> inputs;
    for (std::span<const GrnnView> views : scenes)
      for (const GrnnView& view : views) inputs.push_back(Input(view));
    torch::Tensor f = torch::relu(Conv(model_->enc1, torch::cat(inputs)));
    f = torch::relu(Conv(model_->enc2, f, 2));
    f = Conv(model_->enc3, f).reshape({-1, c, cells});
    f = torch::cat({f, torch::zeros({f.size(0), c, 1})}, 2);  // the zero column
    std::vector<torch::Tensor> grids;
    int64_t at = 0;
    for (std::span<const GrnnView> views : scenes) {
      torch::Tensor sum = torch::zeros({c, voxels}), squares = torch::zeros({c, voxels}), seen = torch::zeros({1, voxels});
      for (const GrnnView& view : views) {
        const torch::Tensor index = Unprojection(view.camera);
        const torch::Tensor unprojected = f[at++].index_select(1, index);
        sum = sum + unprojected;
        squares = squares + unprojected * unprojected;
        seen = seen + (index < cells).to(torch::kFloat32).unsqueeze(0);
      }
      // The views' mean and variance (where they agree, a surface is
      // likely), whether any view sees the voxel and the share that do, and
      // the mean of the ground layer below it (where an object standing
      // there meets the ground).
      const torch::Tensor n = seen.clamp_min(1), mean = sum / n;
      const torch::Tensor ground =
          mean.reshape({c, o_.grid_z, -1}).select(1, 0).unsqueeze(1).expand({c, o_.grid_z, voxels / o_.grid_z});
      grids.push_back(torch::cat({mean, (squares / n - mean * mean).clamp_min(0), (seen > 0).to(torch::kFloat32),
                                  seen / static_cast<double>(views.size()), ground.reshape({c, voxels})},
                                 0)
                          .reshape({3 * c + 2, o_.grid_z, o_.grid_xy, o_.grid_xy}));
    }
    const torch::Tensor g = torch::stack(grids);
    const torch::Tensor a = torch::relu(Conv(model_->in3, g));
    const torch::Tensor b = torch::relu(Conv(model_->mid, torch::relu(Conv(model_->down, a, 2))));
    const torch::Tensor up = torch::relu(Conv(model_->up, Doubled(b)));
    return torch::relu(Conv(model_->out3, torch::cat({a, up}, 1)));
  }

  // Each scene's features seen along `rays[k]`: RGB (B x 3 x S x S), the
  // depth of each cell (B x (S/2)^2) and each sample's opacity (B x (S/2)^2
  // x 1 x K), composited front to back by the voxels'
  // opacity (0 outside the grid); what passes the grid is seen where the ray
  // leaves it.
  std::array<torch::Tensor, 3> View(const torch::Tensor& features, const std::vector<RaySamples>& rays) {
    const int half = o_.image / 2, c = o_.channels, k = o_.ray_samples;
    const int64_t cells = static_cast<int64_t>(half) * half;
    std::vector<torch::Tensor> images, depths, alphas;
    for (size_t i = 0; i < rays.size(); ++i) {
      const RaySamples& r = rays[i];
      torch::Tensor flat = torch::cat({features[static_cast<int64_t>(i)].reshape({c, -1}), torch::zeros({c, 1})}, 1);
      const torch::Tensor along = flat.index_select(1, r.index).reshape({c, cells, k});
      const torch::Tensor alpha = Opacity(model_->alpha, along).reshape({cells, 1, k}) * r.inside;
      alphas.push_back(alpha);
      const torch::Tensor through = torch::cumprod(1 - alpha + 1e-6, 2);
      const torch::Tensor transmit = torch::cat({torch::ones({cells, 1, 1}), through.slice(2, 0, k - 1)}, 2);
      const torch::Tensor weights = (alpha * transmit).squeeze(1);  // cells x K
      depths.push_back((weights * r.depths).sum(1) + through.select(2, k - 1).squeeze(1) * r.exit);
      images.push_back((along * weights.unsqueeze(0)).sum(2).reshape({c, half, half}));
    }
    torch::Tensor image = torch::relu(Conv(model_->dec1, torch::stack(images)));
    image = torch::relu(Conv(model_->dec2, Doubled(image)));
    return {torch::sigmoid(Conv(model_->dec3, image)), torch::stack(depths), torch::stack(alphas)};
  }

  // The target's depth at each cell's centre pixel; it counts on a ray that
  // crosses the grid, and depth beyond the grid is where the ray leaves it.
  // A sample is free if it lies more than half a sample's spacing before the
  // depth (or the pixel has none), occupied within that of it unless the
  // surface is the ground; samples behind a surface are not judged.
  RayTargets Targets(const GrnnView& target, const RaySamples& rays) const {
    const int half = o_.image / 2, k = o_.ray_samples;
    const int64_t cells = static_cast<int64_t>(half) * half;
    const ImageDepth& image = target.depth;
    if (image.pixels.empty())
      return {torch::zeros({cells}), torch::zeros({cells}), torch::zeros({cells, 1, k}), torch::zeros({cells, 1, k})};
    std::vector<float> depth(static_cast<size_t>(cells)), counted(depth.size());
    std::vector<float> occupied(depth.size() * k), judged(occupied.size());
    const float* exit = rays.exit.data_ptr<float>();
    const float* hits = rays.hits.data_ptr<float>();
    const float* inside = rays.inside.data_ptr<float>();
    const float* samples = rays.depths.data_ptr<float>();
    const float band = (samples[1] - samples[0]) / 2;
    for (int v = 0; v < half; ++v)
      for (int u = 0; u < half; ++u) {
        const int x = std::min(image.width - 1, static_cast<int>((u + 0.5) * 2 * image.width / o_.image));
        const int y = std::min(image.height - 1, static_cast<int>((v + 0.5) * 2 * image.height / o_.image));
        const float d = image.pixels[static_cast<size_t>(y) * image.width + x];
        const size_t cell = static_cast<size_t>(v) * half + u;
        counted[cell] = d > 0 && hits[cell] > 0 ? 1 : 0;
        depth[cell] = counted[cell] > 0 ? std::min(d, exit[cell]) : 0;
        const bool ground = d >= rays.ground[cell];
        for (int s = 0; s < k; ++s) {
          const size_t i = cell * k + s;
          const bool free = d <= 0 || samples[s] < d - band, surface = !free && samples[s] <= d + band && !ground;
          judged[i] = inside[i] > 0 && (free || surface) ? 1 : 0;
          occupied[i] = surface ? 1 : 0;
        }
      }
    return {torch::tensor(depth), torch::tensor(counted), torch::tensor(occupied).reshape({cells, 1, k}),
            torch::tensor(judged).reshape({cells, 1, k})};
  }

  // The batch's losses: mean RGB L1, mean depth L1 (metres, where it
  // counts), the opacity's cross-entropy against the judged samples (the
  // mean of the occupied ones' and the free ones', as surfaces are thin),
  // and every voxel's against the examples' solids (unweighted, so that
  // 0.5 stays the likelier side).
  std::array<torch::Tensor, 4> BatchLoss(std::span<const GrnnExample> batch) {
    std::vector<std::span<const GrnnView>> scenes;
    std::vector<RaySamples> rays;
    std::vector<torch::Tensor> rgb, depth, counted, occupied, judged;
    for (const GrnnExample& e : batch) {
      scenes.push_back(e.inputs);
      rays.push_back(Rays(e.target.camera));
      rgb.push_back(ImageTensor(e.target.rgb, o_.image)[0]);
      RayTargets t = Targets(e.target, rays.back());
      depth.push_back(t.depth);
      counted.push_back(t.counted);
      occupied.push_back(t.occupied);
      judged.push_back(t.judged);
    }
    const torch::Tensor features = Lift(scenes);
    const auto [image, seen_depth, alpha] = View(features, rays);
    // Each example's mean, then the batch's: a group's mean over its ranks
    // is then the mean over its whole batch.
    const torch::Tensor c = torch::stack(counted), y = torch::stack(occupied).flatten(1), j = torch::stack(judged).flatten(1);
    const torch::Tensor a = alpha.flatten(1).clamp(1e-6, 1 - 1e-6);
    const torch::Tensor on = j * y, off = j * (1 - y);
    auto mean = [](const torch::Tensor& sum, const torch::Tensor& n) { return (sum / n.clamp_min(1)).mean(); };
    const torch::Tensor cross = mean(-(on * torch::log(a)).sum(1), on.sum(1)) + mean(-(off * torch::log(1 - a)).sum(1), off.sum(1));
    torch::Tensor solid = torch::zeros({});
    for (size_t i = 0; i < batch.size(); ++i) {
      const std::vector<float>& truth = batch[i].solid;
      if (truth.empty()) continue;
      const torch::Tensor p = Opacity(model_->alpha, features[static_cast<int64_t>(i)].reshape({o_.channels, -1}))
                                  .clamp(1e-6, 1 - 1e-6);
      const torch::Tensor in = torch::from_blob(const_cast<float*>(truth.data()), {p.size(0)}, torch::kFloat32);
      solid = solid - (in * torch::log(p) + (1 - in) * torch::log(1 - p)).mean();
    }
    return {(image - torch::stack(rgb)).abs().mean(), mean(((seen_depth - torch::stack(depth)).abs() * c).sum(1), c.sum(1)),
            cross / 2, solid / static_cast<double>(batch.size())};
  }

  GrnnOptions o_;
  std::shared_ptr<Model> model_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  std::vector<Eigen::Vector3d> centres_;
  int64_t steps_ = 0;
  std::string recipe_;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group_;
  int ranks_ = 1;
};

}  // namespace

StatusOr<std::unique_ptr<Grnn>> Grnn::Create(const GrnnOptions& options) {
  if (options.image < 8 || options.image % 2 || options.grid_xy % 2 || options.grid_z % 2 || options.channels < 1 ||
      options.ray_samples < 2)
    return InvalidArgument("a GRNN needs an even image side of 8 or more, even grid sides, channels and 2 ray samples");
  // c10d logs its socket retries to stderr; its failures reach the user as
  // statuses instead.
  FLAGS_minloglevel = google::GLOG_FATAL;
  try {
    return std::unique_ptr<Grnn>(std::make_unique<TorchGrnn>(options));
  } catch (const c10::Error& e) {
    return Internal(std::string("libtorch: ") + e.what_without_backtrace());
  }
}

}  // namespace els
