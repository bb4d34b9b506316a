#pragma once
// Offscreen rendering of a Scene through a pinhole camera. The GL context is
// behind GlContext so an EGL-surfaceless backend can replace OSMesa.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "dcabot/render/scene.hpp"

namespace dcabot::render {

/// An offscreen GL context with a colour buffer of the given size.
class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  /// Finishes drawing and writes the colour buffer into `rgb` as RGB8, top row
  /// first; `rgb` holds exactly width_px * height_px * 3 bytes.
  virtual void read_rgb(std::span<std::uint8_t> rgb) = 0;
  virtual int width_px() const = 0;
  virtual int height_px() const = 0;
};

/// OSMesa (llvmpipe) context. llvmpipe's rasteriser threads are a process-wide
/// setting, LP_NUM_THREADS, read when the first context is made: dcabot's main
/// sets it (from sim.render_threads); the library never does.
std::unique_ptr<GlContext> make_osmesa_context(int width_px, int height_px);

/// Pixel (column, row from the top, continuous) where a world point projects,
/// or nothing if it is behind the camera or outside the image.
struct Pixel {
  double u{0}, v{0};
};
std::optional<Pixel> project(const CameraModel& model, const CameraPose& pose, double x_m,
                             double y_m, double z_m);

class Renderer {
 public:
  Renderer(const Scene& scene, const CameraModel& model,
           std::unique_ptr<GlContext> context = nullptr);  ///< nullptr: OSMesa
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Image render(const CameraPose& pose);
  /// The same into the caller's buffer (width_px * height_px * 3 bytes), with no copy between.
  void render(const CameraPose& pose, std::span<std::uint8_t> rgb);
  /// Draws `scene` from the next frame on (the same light and floor: objects moved).
  void set_scene(const Scene& scene);
  /// Boxes drawn beside the scene from the next frame on, for things that move
  /// every frame (other robots): a small mesh of their own, so the scene's is
  /// not rebuilt. None by default; with none, frames are the scene's alone.
  void set_moving_boxes(const std::vector<Box>& boxes);
  const CameraModel& model() const;
  /// Triangles the last frame sent to GL (fewer inside a scene's enclosure).
  int triangles_drawn() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dcabot::render
