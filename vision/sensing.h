// Sensing: what a view brings to the feature map, colour and depth ("load
// rgbd") or colour alone, lifted by the ground plane ("load rgb").
#pragma once

namespace els {

enum class Sensing { kRgbd, kRgb };

}  // namespace els
