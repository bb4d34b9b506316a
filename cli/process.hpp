#pragma once
// Process-wide settings, made by main and the command line only (never by
// library code): OpenCV's threads, the allocator, llvmpipe's threads and the
// one SIGINT/SIGTERM handler (common/stop.hpp).
#include "dcabot/config/spec.hpp"

namespace dcabot::cli {

/// Before any command runs: one OpenCV thread (runs go in parallel, not
/// pixels), the allocator's thresholds, and the stop handler.
void set_process_defaults();

/// What a loaded configuration asks of the process: LP_NUM_THREADS from
/// sim.render_threads unless the environment sets it. llvmpipe reads it when
/// the first context is made, so the first configuration loaded decides.
void apply_process_settings(const config::Config& config);

}  // namespace dcabot::cli
