// Renders a pink cylinder close up, lit as in the scene, and writes a square
// crop of its lit surface: the vision's single training image for histogram
// back-projection.
//   dcabot_make_training_image [OUT.png] [crop_px]   (default scenarios/pink_training.png 64)
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "dcabot/common/files.hpp"
#include "dcabot/media/media.hpp"
#include "dcabot/render/renderer.hpp"

namespace {

using dcabot::render::CameraModel;
using dcabot::render::CameraPose;
using dcabot::render::Cylinder;
using dcabot::render::Image;
using dcabot::render::Scene;

// The pen's light (scenario default) above the middle of a 3 m pen and the
// cylinder where cylinder B stands, so the shading matches what the robot sees.
Scene training_scene() {
  Scene scene;
  scene.floor_min_x_m = 0;
  scene.floor_min_y_m = 0;
  scene.floor_max_x_m = 3;
  scene.floor_max_y_m = 3;
  scene.light = {1.5, 1.5, 3.0, 0.35f, 0.65f};
  scene.cylinders.push_back(Cylinder{2.1, 0.9, 0.10, 0.60, {1.0f, 0.41f, 0.71f}});
  return scene;
}

cv::Mat centre_crop_bgr(const Image& image, int crop_px) {
  const cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  const cv::Rect roi((image.width_px - crop_px) / 2, (image.height_px - crop_px) / 2, crop_px,
                     crop_px);
  cv::Mat bgr;
  cv::cvtColor(rgb(roi), bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// At the robot's camera height, 0.3 m from the axis on the side that faces the
// light (the other side gets the ambient part only), looking at the axis.
CameraPose facing_lit_side(const Scene& scene, const Cylinder& cyl) {
  const double dx = scene.light.x_m - cyl.cx_m, dy = scene.light.y_m - cyl.cy_m;
  const double along_m = std::hypot(dx, dy);
  if (along_m < 1e-9) throw std::runtime_error("light straight above the cylinder");
  constexpr double kDistance_m = 0.30;
  return CameraPose{cyl.cx_m + kDistance_m * dx / along_m, cyl.cy_m + kDistance_m * dy / along_m,
                    0.30, std::atan2(-dy, -dx), 0.0};
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string out = argc > 1 ? argv[1] : "scenarios/pink_training.png";
    const int crop_px = argc > 2 ? std::atoi(argv[2]) : 64;
    const CameraModel model{320, 240, 48.0, 0.05, 20.0};
    if (crop_px <= 0 || crop_px > model.height_px / 2) {
      std::fprintf(stderr, "crop_px must be 1..%d\n", model.height_px / 2);
      return 2;
    }
    const Scene scene = training_scene();
    const Cylinder& cyl = scene.cylinders.front();
    dcabot::render::Renderer renderer(scene, model);
    // The 0.2 m diameter spans most of the 320 columns; the crop is all cylinder.
    const cv::Mat crop = centre_crop_bgr(renderer.render(facing_lit_side(scene, cyl)), crop_px);
    const std::vector<std::uint8_t> png = dcabot::media::encode_image(".png", crop);
    dcabot::write_file_atomic(
        out, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    std::printf("wrote %s (%dx%d)\n", out.c_str(), crop_px, crop_px);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
