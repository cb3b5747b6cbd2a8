#include "vision/image_io.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <strings.h>

#include "lang/base/file.h"

namespace els {
namespace {

// Views of our buffers as cv::Mat (no copy).
cv::Mat View(const ImageRgb8& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.pixels.data()));
}

Status Write(const cv::Mat& mat, const std::string& path, const char* format = ".png") {
  try {
    std::vector<uchar> bytes;
    if (!cv::imencode(format, mat, bytes)) return Internal(InFile(path, std::string(format + 1) + " encoding failed"));
    return WriteFile(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  } catch (const cv::Exception& e) {
    return Internal(InFile(path, std::string(format + 1) + " encoding failed: " + e.what()));
  }
}

bool IsExr(const std::string& path) {
  return path.size() >= 4 && strcasecmp(path.c_str() + path.size() - 4, ".exr") == 0;
}

// OpenCV decodes and encodes EXR only when this is set.
void EnableExr() { setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0); }

StatusOr<cv::Mat> Read(const std::string& path, int flags, ImageExtent expected, const std::string& expected_from) {
  ELS_ASSIGN_OR_RETURN(bytes, ReadFile(path));
  ELS_RETURN_IF_ERROR(CheckImageHeader(bytes, path, expected, expected_from).status());
  cv::Mat mat;
  try {
    mat = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, bytes.data()), flags);
  } catch (const cv::Exception& e) {
    return Corrupt(InFile(path, std::string("not a readable image: ") + e.what()));
  }
  if (mat.empty()) return Corrupt(InFile(path, "not a readable image (corrupt or not PNG/JPEG/EXR)"));
  return mat;
}

std::string Describe(const cv::Mat& m) {
  const int depth = m.depth();
  const char* bits = depth == CV_8U ? "8-bit" : depth == CV_16U ? "16-bit" : depth == CV_32F ? "32-bit float" : "other";
  return std::string(bits) + " with " + std::to_string(m.channels()) + " channel" + (m.channels() == 1 ? "" : "s");
}

}  // namespace

Status WriteRgbPng(const ImageRgb8& image, const std::string& path) {
  cv::Mat bgr;
  cv::cvtColor(View(image), bgr, cv::COLOR_RGB2BGR);
  return Write(bgr, path);
}

Status WriteDepthPng(const ImageDepth& depth_m, const std::string& path, double depth_scale) {
  cv::Mat out(depth_m.height, depth_m.width, CV_16UC1);
  for (int y = 0; y < depth_m.height; ++y) {
    uint16_t* row = out.ptr<uint16_t>(y);
    for (int x = 0; x < depth_m.width; ++x) {
      const double v = std::round(depth_m.at(x, y) * depth_scale);
      row[x] = (v > 0 && v <= 65535) ? static_cast<uint16_t>(v) : 0;
    }
  }
  return Write(out, path);
}

Status WriteMaskPng(const ImageMask& mask, const std::string& path) {
  return Write(cv::Mat(mask.height, mask.width, CV_8UC1, const_cast<uint8_t*>(mask.pixels.data())), path);
}

StatusOr<std::string> EncodeRgbPng(const ImageRgb8& image) {
  cv::Mat bgr;
  cv::cvtColor(View(image), bgr, cv::COLOR_RGB2BGR);
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", bgr, bytes)) return Internal("PNG encoding failed");
  return std::string(bytes.begin(), bytes.end());
}

StatusOr<ImageRgb8> ReadRgbPng(const std::string& path, ImageExtent expected, const std::string& expected_from) {
  ELS_ASSIGN_OR_RETURN(mat, Read(path, cv::IMREAD_COLOR, expected, expected_from));
  ImageRgb8 image(mat.cols, mat.rows, 3);
  cv::Mat rgb(mat.rows, mat.cols, CV_8UC3, image.pixels.data());
  cv::cvtColor(mat, rgb, cv::COLOR_BGR2RGB);
  return image;
}

Status WriteDepthExr(const ImageDepth& depth_m, const std::string& path) {
  EnableExr();
  cv::Mat mat(depth_m.height, depth_m.width, CV_32FC1, const_cast<float*>(depth_m.pixels.data()));
  return Write(mat, path, ".exr");
}

StatusOr<ImageDepth> ReadDepth(const std::string& path, double depth_scale, ImageExtent expected,
                               const std::string& expected_from) {
  if (IsExr(path)) {
    EnableExr();
    ELS_ASSIGN_OR_RETURN(mat, Read(path, cv::IMREAD_UNCHANGED, expected, expected_from));
    if (mat.depth() != CV_32F || mat.channels() != 1)
      return Corrupt(InFile(path, "EXR depth must be one 32-bit float channel, got " + Describe(mat)));
    ImageDepth depth(mat.cols, mat.rows, 1);
    std::memcpy(depth.pixels.data(), mat.data, depth.pixels.size() * sizeof(float));
    return depth;
  }
  ELS_ASSIGN_OR_RETURN(mat, Read(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR, expected, expected_from));
  if (mat.depth() != CV_16U || mat.channels() != 1)
    return Corrupt(InFile(path, "depth must be a 16-bit single-channel image, got " + Describe(mat)));
  ImageDepth depth(mat.cols, mat.rows, 1);
  for (int y = 0; y < mat.rows; ++y)
    for (int x = 0; x < mat.cols; ++x)
      depth.at(x, y) = static_cast<float>(mat.at<uint16_t>(y, x) / depth_scale);
  return depth;
}

StatusOr<ImageMask> ReadMaskPng(const std::string& path, ImageExtent expected, const std::string& expected_from) {
  ELS_ASSIGN_OR_RETURN(mat, Read(path, cv::IMREAD_UNCHANGED, expected, expected_from));
  if (mat.depth() != CV_8U || mat.channels() != 1)
    return Corrupt(InFile(path, "mask must be an 8-bit single-channel image, got " + Describe(mat)));
  ImageMask mask(mat.cols, mat.rows, 1);
  std::memcpy(mask.pixels.data(), mat.data, mask.pixels.size());
  return mask;
}

}  // namespace els
