// The sweep: the run list, its shards, a pool of workers, resume and refusal
// to mix configurations; the sweep-level results come from merge().
#include "dcabot/experiment/sweep.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/experiment/model.hpp"
#include "paired.hpp"
#include "process_pool.hpp"
#include "progress.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  auto number = [&](std::string_view part, int& out) {
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return ec == std::errc() && ptr == part.data() + part.size();
  };
  if (slash == std::string::npos || !number(std::string_view(text).substr(0, slash), s.index) ||
      !number(std::string_view(text).substr(slash + 1), s.count) || s.count < 1 || s.index < 0 ||
      s.index >= s.count)
    throw InputError(fmt::format("--shard {}: expected I/N with 0 <= I < N", text));
  return s;
}

std::vector<RunKey> run_list(const config::Config& config) {
  std::vector<int> medians;
  for (double m : config.experiment.medians) medians.push_back(static_cast<int>(m));
  std::sort(medians.begin(), medians.end());
  std::vector<RunKey> runs;
  for (int m : medians)
    for (int r = 0; r < config.experiment.runs_per_median; ++r) runs.push_back({m, r});
  return runs;
}

std::vector<RunKey> shard_runs(const std::vector<RunKey>& runs, const Shard& shard) {
  std::vector<RunKey> out;
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(shard.count)) == shard.index)
      out.push_back(runs[k]);
  return out;
}

namespace {

std::string key_name(const RunKey& key) { return run_folder(key).generic_string(); }

/// Runs whose folder is complete are skipped; one whose files are not those
/// its run.done lists is redone (and said so); a folder holding another
/// configuration's complete run is refused unless forced.
std::vector<RunKey> runs_to_do(const config::Config& base, const std::vector<RunKey>& runs,
                               const fs::path& dir, bool force, int& skipped, std::ostream& log) {
  std::vector<RunKey> todo;
  for (const RunKey& key : runs) {
    const fs::path run_dir = dir / run_folder(key);
    if (fs::exists(run_dir / kRunDoneFile)) {
      if (const RunCheck check = verify_run(run_dir); !check) {
        log << fmt::format("sweep: {}: {}: redoing the run\n", key_name(key), check.problem);
      } else if (read_file(run_dir / "config.yaml") ==
                 config::to_yaml(run_config(base, key.median))) {
        ++skipped;
        continue;
      } else if (!force) {
        throw InputError(fmt::format(
            "{}: holds a complete run made with a different configuration; use another --out, "
            "or --force to replace it",
            (run_dir / "config.yaml").string()));
      }
    }
    todo.push_back(key);
  }
  return todo;
}

void check_sweep_config(const fs::path& dir, const std::string& yaml, bool force) {
  const fs::path file = dir / "config.yaml";
  if (!force && fs::is_regular_file(file) && read_file(file) != yaml)
    throw InputError(fmt::format(
        "{}: this folder holds results of a different configuration; use another --out, or "
        "--force to mix them",
        file.string()));
}

std::string run_line(const RunKey& key, const RunSummary& s, double wall_s, double sim_s) {
  return fmt::format(
      "{} done: {} presentations, {} antigen types, {} collisions, final FP {} FN {} "
      "({:.1f} s, {:.0f}x real time)",
      key_name(key), s.presentations, s.antigen_types, s.collisions,
      analysis::rate_text(s.final_fp_rate, 3), analysis::rate_text(s.final_fn_rate, 3), wall_s,
      sim_s / wall_s);
}

/// error.txt of a run that failed before run_one could write a fuller one.
void write_error_note(const fs::path& run_dir, const std::string& what) {
  std::error_code ec;
  fs::create_directories(run_dir, ec);
  try {
    if (!fs::exists(run_dir / kErrorFile)) write_file_atomic(run_dir / kErrorFile, what + "\n");
  } catch (...) {  // the failure is still reported by the caller
  }
}

/// One run of an independent sweep, in a thread or a worker process: its line
/// and simulated seconds go to `report`; a failure leaves error.txt and throws.
void sweep_one(const RunModel& model, const RunKey& key, const fs::path& run_dir,
               TaskReport& report) {
  const double duration_s = model.config().experiment.duration_s;
  const auto start = std::chrono::steady_clock::now();
  double sim_s = 0;
  try {
    fs::remove_all(run_dir);
    RunHooks hooks;
    hooks.on_second = [&](double t_s) {
      report.add_sim_seconds(t_s - sim_s);
      sim_s = t_s;
    };
    const RunSummary summary = run_one(model, key, run_dir, {}, hooks);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.run_finished(run_line(key, summary, wall_s, duration_s));
  } catch (const std::exception& e) {
    report.add_sim_seconds(duration_s - sim_s);
    write_error_note(run_dir, e.what());
    report.run_finished(fmt::format("{} FAILED: {}", key_name(key), e.what()));
    throw;
  }
}

}  // namespace

/// The configuration a sweep folder records: the base with the first median,
/// so merge() can rebuild it from any run folder's config.yaml.
config::Config sweep_base(const config::Config& config) {
  const auto runs = run_list(config);
  return run_config(config, runs.empty() ? 0 : runs.front().median);
}

SweepResult sweep(const config::Config& input, const SweepOptions& options) {
  const RunModel model(sweep_base(input));  // before any folder: a bad input leaves none
  const config::Config& base = model.config();
  SweepResult result;
  result.dir = options.out.empty() ? fs::path(base.experiment.output) : options.out;
  std::ostream& log = options.log ? *options.log : std::cerr;
  const std::string base_yaml = config::to_yaml(base);
  check_sweep_config(result.dir, base_yaml, options.force);
  fs::create_directories(result.dir);

  std::vector<RunKey> runs = run_list(base);
  if (options.shard) runs = shard_runs(runs, *options.shard);
  const std::vector<RunKey> todo =
      runs_to_do(base, runs, result.dir, options.force, result.skipped, log);
  const int jobs = std::max(
      1, options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency()));
  const bool bar =
      options.progress == ProgressStyle::bar || (options.progress == ProgressStyle::automatic &&
                                                 options.log == nullptr && isatty(STDERR_FILENO));
  log << fmt::format("sweep: {} runs ({} complete already, {} to do), {} at a time, into {}\n",
                     runs.size(), result.skipped, todo.size(), jobs, result.dir.string());

  const bool processes = base.sweep.pairing != config::Pairing::paired && jobs > 1 &&
                         todo.size() > 1 && options.workers == Workers::processes;
  std::optional<ProcessPool> pool;  // forked before Progress starts its thread
  if (processes) {
    pool.emplace(std::min<int>(jobs, static_cast<int>(todo.size())),
                 [&](std::size_t i, TaskReport& report) {
                   sweep_one(model, todo[i], result.dir / run_folder(todo[i]), report);
                 });
  }
  {
    std::ostream null_stream(nullptr);
    Progress progress(options.progress == ProgressStyle::quiet ? null_stream : log, bar,
                      static_cast<int>(todo.size()), base.experiment.duration_s);
    if (base.sweep.pairing == config::Pairing::paired) {
      // One simulation per run index, every median replayed on its stream (paired.cpp).
      result.failures = run_paired(model, todo, result.dir, jobs, progress).failures;
    } else if (pool) {
      for (const TaskFailure& f : pool->run(todo.size(), progress)) {
        const fs::path run_dir = result.dir / run_folder(todo[f.index]);
        if (!fs::exists(run_dir / kErrorFile)) {  // its worker died before it could write one
          progress.run_finished(fmt::format("{} FAILED: {}", key_name(todo[f.index]), f.what));
          write_error_note(run_dir, f.what);
        }
        result.failures.push_back({todo[f.index], f.what});
      }
    } else {
      std::atomic<std::size_t> next{0};
      std::mutex failures_mutex;
      auto worker = [&] {
        for (std::size_t i = next++; i < todo.size(); i = next++) {
          try {
            sweep_one(model, todo[i], result.dir / run_folder(todo[i]), progress);
          } catch (const std::exception& e) {
            std::lock_guard lock(failures_mutex);
            result.failures.push_back({todo[i], e.what()});
          }
        }
      };
      std::vector<std::thread> threads;
      for (int j = 1; j < std::min<int>(jobs, static_cast<int>(todo.size())); ++j)
        threads.emplace_back(worker);
      worker();
      for (auto& t : threads) t.join();
    }
  }
  result.ran = static_cast<int>(todo.size() - result.failures.size());
  std::sort(result.failures.begin(), result.failures.end(),
            [](const RunFailure& a, const RunFailure& b) {
              return std::pair(a.key.median, a.key.run) < std::pair(b.key.median, b.key.run);
            });
  if (!options.shard) merge(result.dir, options.figures, log, &model);
  return result;
}

}  // namespace dcabot::experiment
