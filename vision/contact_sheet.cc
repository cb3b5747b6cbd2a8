#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "vision/snapshot.h"

namespace els {

StatusOr<ImageRgb8> ContactSheet(const std::vector<ImageRgb8>& tiles, const std::vector<std::string>& labels) {
  if (tiles.empty()) return InvalidArgument("a contact sheet needs at least one image");
  const int n = static_cast<int>(tiles.size());
  const int w = tiles[0].width, h = tiles[0].height;
  const ImageExtent extent = SheetExtent(n, {w, h});
  const int columns = extent.width / w;
  ImageRgb8 sheet(extent.width, extent.height, 3, 255);
  cv::Mat out(sheet.height, sheet.width, CV_8UC3, sheet.pixels.data());
  for (int i = 0; i < n; ++i) {
    cv::Mat tile(h, w, CV_8UC3, const_cast<uint8_t*>(tiles[i].pixels.data()));
    cv::Mat cell = out(cv::Rect((i % columns) * w, (i / columns) * h, w, h));
    tile.copyTo(cell);
    if (i < static_cast<int>(labels.size())) {
      const double scale = std::max(0.35, h / 600.0);
      const cv::Point at(6, 6 + static_cast<int>(22 * scale));
      cv::putText(cell, labels[i], at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
      cv::putText(cell, labels[i], at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
  }
  return sheet;
}

}  // namespace els
