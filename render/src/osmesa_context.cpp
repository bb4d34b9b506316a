// OSMesa (llvmpipe) behind GlContext. OSMesa keeps process-wide state (its
// screen and a list of buffers), so creating, binding and destroying contexts
// is serialised; drawing in each thread's own current context runs in parallel.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdint>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "dcabot/render/renderer.hpp"
#include "pixels.hpp"

// Mesa 21.2+ OSMesaDestroyContext never frees the context's framebuffer
// (about 120 bytes each): not ours to fix, so LeakSanitizer is told to skip it.
// It lives here because every program that renders links this file.
#if defined(__SANITIZE_ADDRESS__)
#define DCABOT_RENDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DCABOT_RENDER_ASAN 1
#endif
#endif
#ifdef DCABOT_RENDER_ASAN
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

namespace dcabot::render {
namespace {

std::mutex& osmesa_mutex() {
  static std::mutex mutex;
  return mutex;
}

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(int width_px, int height_px)
      : width_px_(width_px),
        height_px_(height_px),
        buffer_(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 4) {
    std::lock_guard lock(osmesa_mutex());
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context_ == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
  }

  ~OsMesaContext() override {
    std::lock_guard lock(osmesa_mutex());
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
  }

  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void make_current() override {
    std::lock_guard lock(osmesa_mutex());
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_px_, height_px_)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }

  // OSMesa's buffer holds the bottom row first (GL's convention); flip it.
  void read_rgb(std::span<std::uint8_t> rgb) override {
    const auto w = static_cast<std::size_t>(width_px_), h = static_cast<std::size_t>(height_px_);
    if (rgb.size() != w * h * 3)
      throw std::invalid_argument("read_rgb: buffer size is not w x h x 3");
    glFinish();
    for (std::size_t row = 0; row < h; ++row) {
      detail::rgba_row_to_rgb(buffer_.data() + (h - 1 - row) * w * 4, rgb.data() + row * w * 3, w);
    }
  }

  int width_px() const override { return width_px_; }
  int height_px() const override { return height_px_; }

 private:
  int width_px_;
  int height_px_;
  std::vector<std::uint8_t> buffer_;  ///< RGBA8, bottom row first
  OSMesaContext context_{nullptr};
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context(int width_px, int height_px) {
  if (width_px <= 0 || height_px <= 0) {
    throw std::invalid_argument("camera image size must be positive, got " +
                                std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  return std::make_unique<OsMesaContext>(width_px, height_px);
}

}  // namespace dcabot::render
