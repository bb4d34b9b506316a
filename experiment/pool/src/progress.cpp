#include "dcabot/pool/progress.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace dcabot::experiment {

Progress::Progress(std::ostream& out, bool bar, int runs_total, double sim_s_per_run)
    : out_(out),
      bar_(bar),
      total_(runs_total),
      sim_s_per_run_(sim_s_per_run),
      start_(std::chrono::steady_clock::now()) {
  if (bar_) thread_ = std::thread([this] { ticker(); });
}

Progress::~Progress() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    if (bar_) {
      draw_locked();
      out_ << "\n" << std::flush;
    }
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Progress::ticker() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, std::chrono::milliseconds(500));
    if (!stop_) draw_locked();
  }
}

void Progress::draw_locked() {
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double sim_s = static_cast<double>(sim_ms_.load()) / 1000.0;
  const double rate = wall_s > 0 ? sim_s / wall_s : 0;
  const double left_s = std::max(0.0, total_ * sim_s_per_run_ - sim_s);
  const double fraction = total_ * sim_s_per_run_ > 0 ? sim_s / (total_ * sim_s_per_run_) : 1;
  constexpr int kWidth = 30;
  const int filled = std::clamp(static_cast<int>(fraction * kWidth), 0, kWidth);
  const std::string eta = rate > 0 ? fmt::format("{}:{:02d}", static_cast<int>(left_s / rate) / 60,
                                                 static_cast<int>(left_s / rate) % 60)
                                   : "--:--";
  out_ << fmt::format("\r[{}{}] {}/{} runs  {:.0f}x real time  {} left ", std::string(filled, '#'),
                      std::string(kWidth - filled, '.'), done_, total_, rate, eta)
       << std::flush;
}

void Progress::run_finished(const std::string& line) {
  std::lock_guard lock(mutex_);
  ++done_;
  if (bar_) {
    out_ << "\r\033[K" << line << "\n";
    draw_locked();
  } else {
    out_ << fmt::format("[{}/{}] {}", done_, total_, line) << std::endl;
  }
}

void Progress::message(const std::string& line) {
  std::lock_guard lock(mutex_);
  out_ << (bar_ ? "\r\033[K" : "") << line << "\n" << std::flush;
  if (bar_) draw_locked();
}

}  // namespace dcabot::experiment
