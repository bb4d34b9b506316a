// Paired sweeps: simulate once per run index, replay the stream for the medians.
#include "paired.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/experiment/cycle_stream.hpp"
#include "dcabot/experiment/replay.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

/// Calls task(i) for i in 0..n-1 on up to `jobs` threads.
void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& task) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) task(i);
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::min<int>(jobs, static_cast<int>(n)); ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

/// The stream of a complete folder of run index `run` (any median not to be
/// redone): verify_run has checked it against its run.done.
std::optional<fs::path> reusable_stream(const config::Config& base, int run,
                                        const std::vector<RunKey>& todo, const fs::path& dir) {
  for (double m : base.experiment.medians) {
    const RunKey key{static_cast<int>(m), run};
    if (std::find(todo.begin(), todo.end(), key) != todo.end()) continue;
    const fs::path folder = dir / run_folder(key);
    if (run_complete(folder, config::to_yaml(run_config(base, key.median))))
      return folder / kStreamFile;
  }
  return std::nullopt;
}

std::string done_line(const RunKey& key, const RunSummary& s, const char* how, double wall_s) {
  return fmt::format(
      "{} done ({}): {} presentations, {} antigen types, final FP {} FN {} ({:.2f} s)",
      run_folder(key).generic_string(), how, s.presentations, s.antigen_types,
      analysis::rate_text(s.final_fp_rate, 3), analysis::rate_text(s.final_fn_rate, 3), wall_s);
}

class PairedSweep {
 public:
  PairedSweep(const RunModel& model, const fs::path& dir, Progress& progress)
      : model_(model), base_(model.config()), dir_(dir), progress_(progress) {}

  /// Runs `key` by simulation (hooks feed the progress); its stream is kept for the others.
  void simulate(const RunKey& key) {
    double sim_s = 0;
    attempt(key, "simulated", [&](const fs::path& run_dir) {
      RunHooks hooks;
      hooks.on_second = [&](double t_s) {
        progress_.add_sim_seconds(t_s - sim_s);
        sim_s = t_s;
      };
      const RunSummary s = run_one(model_, key, run_dir, {}, hooks);
      keep_stream(key.run, run_dir / kStreamFile);
      return s;
    });
    progress_.add_sim_seconds(base_.experiment.duration_s - sim_s);
  }

  void replay(const RunKey& key) {
    const std::optional<fs::path> stream = stream_of(key.run);
    attempt(key, "replayed", [&](const fs::path& run_dir) {
      if (!stream) throw std::runtime_error(fmt::format("run {} was not simulated", key.run));
      const config::Config c = run_config(base_, key.median);
      const StreamHeader header = CycleStreamReader(*stream).header();
      return replay_stream(model_, c, *stream, replay_seeds(c, header, std::nullopt), run_dir);
    });
    progress_.add_sim_seconds(base_.experiment.duration_s);
  }

  /// The stream run index `run`'s replays read (a complete folder's stream.bin).
  void keep_stream(int run, fs::path stream) {
    std::lock_guard lock(mutex_);
    streams_[run] = std::move(stream);
  }
  std::vector<RunFailure> failures() const { return failures_; }

 private:
  std::optional<fs::path> stream_of(int run) {
    std::lock_guard lock(mutex_);
    const auto it = streams_.find(run);
    return it == streams_.end() ? std::nullopt : std::optional(it->second);
  }

  void attempt(const RunKey& key, const char* how,
               const std::function<RunSummary(const fs::path&)>& make) {
    const fs::path run_dir = dir_ / run_folder(key);
    const auto start = std::chrono::steady_clock::now();
    try {
      fs::remove_all(run_dir);
      const RunSummary s = make(run_dir);
      const double wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress_.run_finished(done_line(key, s, how, wall_s));
    } catch (const std::exception& e) {
      std::error_code ec;
      fs::create_directories(run_dir, ec);
      try {
        if (!fs::exists(run_dir / kErrorFile))  // run_one wrote a fuller one
          write_file_atomic(run_dir / kErrorFile, std::string(e.what()) + "\n");
      } catch (...) {  // the failure is still reported below
      }
      progress_.run_finished(
          fmt::format("{} FAILED: {}", run_folder(key).generic_string(), e.what()));
      std::lock_guard lock(mutex_);
      failures_.push_back({key, e.what()});
    }
  }

  const RunModel& model_;
  const config::Config& base_;
  const fs::path& dir_;
  Progress& progress_;
  std::mutex mutex_;
  std::map<int, fs::path> streams_;
  std::vector<RunFailure> failures_;
};

}  // namespace

PairedResult run_paired(const RunModel& model, const std::vector<RunKey>& todo, const fs::path& dir,
                        int jobs, Progress& progress) {
  const config::Config& base = model.config();
  PairedSweep sweep(model, dir, progress);
  // Phase 1: one simulation per run index, unless a complete folder has its stream.
  std::vector<RunKey> simulate, replay;
  for (const RunKey& key : todo) {
    const bool run_seen = std::any_of(simulate.begin(), simulate.end(),
                                      [&](const RunKey& k) { return k.run == key.run; }) ||
                          std::any_of(replay.begin(), replay.end(),
                                      [&](const RunKey& k) { return k.run == key.run; });
    if (run_seen) {
      replay.push_back(key);
    } else if (auto found = reusable_stream(base, key.run, todo, dir)) {
      sweep.keep_stream(key.run, std::move(*found));
      replay.push_back(key);
    } else {
      simulate.push_back(key);
    }
  }
  parallel_for(simulate.size(), jobs, [&](std::size_t i) { sweep.simulate(simulate[i]); });
  // Phase 2: every other median classifies its run index's stream.
  parallel_for(replay.size(), jobs, [&](std::size_t i) { sweep.replay(replay[i]); });
  return {sweep.failures(), static_cast<int>(simulate.size()), static_cast<int>(replay.size())};
}

}  // namespace dcabot::experiment
