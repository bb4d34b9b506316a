#include "process.hpp"

#include <malloc.h>

#include <opencv2/core/utility.hpp>

#include <cstdlib>
#include <string>

#include "dcabot/common/stop.hpp"

namespace dcabot::cli {

void set_process_defaults() {
  cv::setNumThreads(1);  // parallel runs, not parallel pixels
  // Every camera frame allocates and frees image-sized buffers (vision): keep
  // them in the heap instead of faulting in fresh pages each frame. With a
  // small, steady heap glibc's dynamic thresholds otherwise cost about 2 s of
  // system time per 600 s run (measured: 2.8 s against 0.2 s).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  install_stop_handler();
}

void apply_process_settings(const config::Config& config) {
  setenv("LP_NUM_THREADS", std::to_string(config.sim.render_threads).c_str(), /*overwrite=*/0);
}

}  // namespace dcabot::cli
