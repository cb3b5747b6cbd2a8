#include "vision/grnn.h"

#include <torch/torch.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>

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

struct Model : torch::nn::Module {
  Model(const GrnnOptions& o) {
    const int c = o.channels;
    enc1 = register_module("enc1", torch::nn::Conv2d(torch::nn::Conv2dOptions(3, c, 3).padding(1)));
    enc2 = register_module("enc2", torch::nn::Conv2d(torch::nn::Conv2dOptions(c, c, 3).stride(2).padding(1)));
    enc3 = register_module("enc3", torch::nn::Conv2d(torch::nn::Conv2dOptions(c, c, 3).padding(1)));
    in3 = register_module("in3", torch::nn::Conv3d(torch::nn::Conv3dOptions(c + 1, c, 3).padding(1)));
    down = register_module("down", torch::nn::Conv3d(torch::nn::Conv3dOptions(c, 2 * c, 3).stride(2).padding(1)));
    mid = register_module("mid", torch::nn::Conv3d(torch::nn::Conv3dOptions(2 * c, 2 * c, 3).padding(1)));
    up = register_module("up", torch::nn::ConvTranspose3d(torch::nn::ConvTranspose3dOptions(2 * c, c, 2).stride(2)));
    out3 = register_module("out3", torch::nn::Conv3d(torch::nn::Conv3dOptions(2 * c, c, 3).padding(1)));
    alpha = register_module("alpha", torch::nn::Conv1d(torch::nn::Conv1dOptions(c, 1, 1)));
    dec1 = register_module("dec1", torch::nn::Conv2d(torch::nn::Conv2dOptions(c, c, 3).padding(1)));
    dec2 = register_module("dec2", torch::nn::ConvTranspose2d(torch::nn::ConvTranspose2dOptions(c, c, 2).stride(2)));
    dec3 = register_module("dec3", torch::nn::Conv2d(torch::nn::Conv2dOptions(c, 3, 3).padding(1)));
  }
  torch::nn::Conv2d enc1{nullptr}, enc2{nullptr}, enc3{nullptr}, dec1{nullptr}, dec3{nullptr};
  torch::nn::ConvTranspose2d dec2{nullptr};
  torch::nn::Conv3d in3{nullptr}, down{nullptr}, mid{nullptr}, out3{nullptr};
  torch::nn::ConvTranspose3d up{nullptr};
  torch::nn::Conv1d alpha{nullptr};
};

class TorchGrnn final : public Grnn {
 public:
  explicit TorchGrnn(const GrnnOptions& o) : o_(o) {
    torch::manual_seed(o.seed);
    torch::set_num_threads(o.threads);
    model_ = std::make_shared<Model>(o);
    optimizer_ = std::make_unique<torch::optim::Adam>(model_->parameters(), torch::optim::AdamOptions(o.learning_rate));
    const int gx = o.grid_xy, gy = o.grid_xy, gz = o.grid_z;
    centres_.resize(static_cast<size_t>(gx) * gy * gz);
    const Eigen::Vector3d step = (o.hi - o.lo).cwiseQuotient(Eigen::Vector3d(gx, gy, gz));
    size_t i = 0;
    for (int z = 0; z < gz; ++z)
      for (int y = 0; y < gy; ++y)
        for (int x = 0; x < gx; ++x)
          centres_[i++] = o.lo + step.cwiseProduct(Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5));
  }

  StatusOr<double> Train(std::span<const GrnnExample> batch) override {
    model_->train();
    optimizer_->zero_grad();
    torch::Tensor loss = BatchLoss(batch);
    loss.backward();
    optimizer_->step();
    return loss.item<double>();
  }

  StatusOr<double> Loss(std::span<const GrnnExample> examples) override {
    torch::NoGradGuard no_grad;
    model_->eval();
    double sum = 0;
    for (const GrnnExample& e : examples) sum += BatchLoss(std::span(&e, 1)).item<double>();
    return examples.empty() ? 0 : sum / static_cast<double>(examples.size());
  }

  StatusOr<ImageRgb8> Predict(const GrnnExample& example) override {
    torch::NoGradGuard no_grad;
    model_->eval();
    torch::Tensor rgb = Forward(std::span(&example, 1))[0];  // 3 x S x S
    rgb = rgb.clamp(0, 1).mul(255).round().to(torch::kUInt8).permute({1, 2, 0}).contiguous();
    ImageRgb8 image(o_.image, o_.image, 3);
    std::copy(rgb.data_ptr<uint8_t>(), rgb.data_ptr<uint8_t>() + image.pixels.size(), image.pixels.begin());
    return image;
  }

  Status Save(const std::string& path) override {
    const std::string temp = path + ".partial";
    try {
      torch::serialize::OutputArchive archive;
      model_->save(archive);
      archive.save_to(temp);
    } catch (const c10::Error& e) {
      std::remove(temp.c_str());
      return IoError(path + ": cannot save the GRNN: " + e.what_without_backtrace());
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
    try {
      torch::serialize::InputArchive archive;
      archive.load_from(path);
      loaded->load(archive);
    } catch (const c10::Error& e) {
      return Corrupt(path + ": not a GRNN's weights: " + e.what_without_backtrace());
    }
    const auto want = model_->named_parameters(), got = loaded->named_parameters();
    for (const auto& p : want)
      if (!got.contains(p.key()) || got[p.key()].sizes() != p.value().sizes())
        return Corrupt(path + ": its " + p.key() + " does not fit these options (another image, grid or channels)");
    model_ = loaded;
    optimizer_ = std::make_unique<torch::optim::Adam>(model_->parameters(), torch::optim::AdamOptions(o_.learning_rate));
    return Status::Ok();
  }

  int64_t Parameters() const override {
    int64_t n = 0;
    for (const torch::Tensor& p : model_->parameters()) n += p.numel();
    return n;
  }

 private:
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

  // For each cell of the target's (S/2)^2 grid, ray_samples voxel indices
  // front to back (G, a zero column, outside the grid).
  torch::Tensor Rays(const Camera& camera) const {
    const Camera c = Resized(camera, o_.image);
    const int half = o_.image / 2, k = o_.ray_samples;
    const int gx = o_.grid_xy, gy = o_.grid_xy, gz = o_.grid_z;
    const int64_t voxels = static_cast<int64_t>(centres_.size());
    // Depths spanning the grid's box in this camera.
    double near = std::numeric_limits<double>::infinity(), far = 0;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p(corner & 1 ? o_.hi.x() : o_.lo.x(), corner & 2 ? o_.hi.y() : o_.lo.y(),
                              corner & 4 ? o_.hi.z() : o_.lo.z());
      const double d = (c.X_WC.inverse() * p).z();
      near = std::min(near, d);
      far = std::max(far, d);
    }
    near = std::max(near, 0.05);
    std::vector<int64_t> index(static_cast<size_t>(half) * half * k);
    const Eigen::Vector3d size = o_.hi - o_.lo;
    size_t i = 0;
    for (int v = 0; v < half; ++v)
      for (int u = 0; u < half; ++u) {
        const Eigen::Vector3d d_C(((u + 0.5) * 2 - c.cx) / c.fx, ((v + 0.5) * 2 - c.cy) / c.fy, 1);
        for (int s = 0; s < k; ++s) {
          const double depth = near + (far - near) * (s + 0.5) / k;
          const Eigen::Vector3d q = (c.X_WC * (d_C * depth) - o_.lo).cwiseQuotient(size);
          const int x = static_cast<int>(std::floor(q.x() * gx)), y = static_cast<int>(std::floor(q.y() * gy)),
                    z = static_cast<int>(std::floor(q.z() * gz));
          const bool in = x >= 0 && y >= 0 && z >= 0 && x < gx && y < gy && z < gz;
          index[i++] = in ? (static_cast<int64_t>(z) * gy + y) * gx + x : voxels;
        }
      }
    return torch::tensor(index, torch::kInt64);
  }

  // The predicted targets, B x 3 x S x S.
  torch::Tensor Forward(std::span<const GrnnExample> batch) {
    const int s = o_.image, half = s / 2, c = o_.channels;
    const int64_t cells = static_cast<int64_t>(half) * half;
    std::vector<torch::Tensor> grids;
    for (const GrnnExample& e : batch) {
      torch::Tensor sum = torch::zeros({c, static_cast<int64_t>(centres_.size())});
      torch::Tensor seen = torch::zeros({1, static_cast<int64_t>(centres_.size())});
      for (const GrnnView& view : e.inputs) {
        torch::Tensor f = ImageTensor(view.rgb, s);
        f = torch::relu(model_->enc1(f));
        f = torch::relu(model_->enc2(f));
        f = model_->enc3(f).reshape({c, cells});                           // C x cells
        f = torch::cat({f, torch::zeros({c, 1})}, 1);                       // the zero column
        const torch::Tensor index = Unprojection(view.camera);
        sum = sum + f.index_select(1, index);
        seen = seen + (index < cells).to(torch::kFloat32).unsqueeze(0);
      }
      torch::Tensor mean = sum / seen.clamp_min(1);
      grids.push_back(torch::cat({mean, (seen > 0).to(torch::kFloat32)}, 0)
                          .reshape({c + 1, o_.grid_z, o_.grid_xy, o_.grid_xy}));
    }
    torch::Tensor g = torch::stack(grids);                                  // B x (C+1) x D x H x W
    torch::Tensor a = torch::relu(model_->in3(g));
    torch::Tensor b = torch::relu(model_->mid(torch::relu(model_->down(a))));
    torch::Tensor features = torch::relu(model_->out3(torch::cat({a, model_->up(b)}, 1)));  // B x C x D x H x W
    std::vector<torch::Tensor> images;
    for (size_t k = 0; k < batch.size(); ++k) {
      torch::Tensor flat = features[static_cast<int64_t>(k)].reshape({c, -1});
      flat = torch::cat({flat, torch::zeros({c, 1})}, 1);
      const torch::Tensor along = flat.index_select(1, Rays(batch[k].target.camera)).reshape({c, cells, o_.ray_samples});
      // Front-to-back compositing of the samples by a learned opacity.
      torch::Tensor alpha = torch::sigmoid(model_->alpha(along.permute({1, 0, 2})));  // cells x 1 x K
      torch::Tensor transmit = torch::cumprod(1 - alpha + 1e-6, 2);
      transmit = torch::cat({torch::ones({cells, 1, 1}), transmit.slice(2, 0, o_.ray_samples - 1)}, 2);
      torch::Tensor weights = (alpha * transmit).squeeze(1);                          // cells x K
      torch::Tensor image = (along * weights.unsqueeze(0)).sum(2).reshape({1, c, half, half});
      image = torch::relu(model_->dec1(image));
      image = torch::relu(model_->dec2(image));
      images.push_back(torch::sigmoid(model_->dec3(image))[0]);
    }
    return torch::stack(images);
  }

  torch::Tensor BatchLoss(std::span<const GrnnExample> batch) {
    std::vector<torch::Tensor> targets;
    for (const GrnnExample& e : batch) targets.push_back(ImageTensor(e.target.rgb, o_.image)[0]);
    return (Forward(batch) - torch::stack(targets)).abs().mean();
  }

  GrnnOptions o_;
  std::shared_ptr<Model> model_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  std::vector<Eigen::Vector3d> centres_;
};

}  // namespace

StatusOr<std::unique_ptr<Grnn>> Grnn::Create(const GrnnOptions& options) {
  if (options.image < 8 || options.image % 2 || options.grid_xy % 2 || options.grid_z % 2 || options.channels < 1 ||
      options.ray_samples < 2)
    return InvalidArgument("a GRNN needs an even image side of 8 or more, even grid sides, channels and 2 ray samples");
  try {
    return std::unique_ptr<Grnn>(std::make_unique<TorchGrnn>(options));
  } catch (const c10::Error& e) {
    return Internal(std::string("libtorch: ") + e.what_without_backtrace());
  }
}

}  // namespace els
