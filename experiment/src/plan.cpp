// The planner and its worker pool (plan.hpp).
#include "plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/experiment/cycle_stream.hpp"
#include "dcabot/experiment/replay.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

struct Task {
  Job job;
  bool simulate{true};
  std::size_t source{0};  ///< replay: the (group, run) slot whose stream it reads
};

/// A (group, run) slot's stream: where it is once known, or why there is none.
struct Slot {
  bool settled{false};
  std::optional<fs::path> stream;
  std::string error;
};

class Planner {
 public:
  Planner(const Design& design, const fs::path& dir, Progress& progress)
      : design_(design), dir_(dir), progress_(progress) {}

  /// The tasks of `todo`: a simulation per group and run index unless a
  /// complete folder has its stream, every other job of the slot a replay.
  std::vector<Task> plan(const std::vector<Job>& todo, bool share) {
    std::vector<Task> sims, replays;
    std::map<std::pair<std::size_t, int>, std::size_t> slot_of;
    for (const Job& job : todo) {
      if (!share) {
        sims.push_back({job, true, 0});
        continue;
      }
      const auto key = std::pair(group(job.cell), job.run);
      if (const auto it = slot_of.find(key); it != slot_of.end()) {
        replays.push_back({job, false, it->second});
        continue;
      }
      slot_of[key] = slots_.size();
      slots_.emplace_back();
      if (auto found = reusable_stream(job, todo)) {
        slots_.back() = {true, std::move(found), {}};
        replays.push_back({job, false, slot_of[key]});
      } else {
        sims.push_back({job, true, slot_of[key]});
      }
    }
    sims.insert(sims.end(), replays.begin(), replays.end());  // every stream's maker first
    return sims;
  }

  void perform(const Task& task) {
    const Cell& cell = design_.cells[task.job.cell];
    const RunModel& model = *design_.models[cell.model];
    const RunKey key = job_key(design_, task.job);
    if (task.simulate) {
      double sim_s = 0;
      const bool ok = attempt(task.job, "simulated", [&](const fs::path& run_dir) {
        RunHooks hooks;
        hooks.on_second = [&](double t_s) {
          progress_.add_sim_seconds(t_s - sim_s);
          sim_s = t_s;
        };
        return run_one(model, cell.config, key, run_dir, {}, hooks);
      });
      progress_.add_sim_seconds(cell.config.experiment.duration_s - sim_s);
      if (!slots_.empty())
        settle(task.source, ok ? std::optional(dir_ / job_folder(design_, task.job) / kStreamFile)
                               : std::nullopt);
      return;
    }
    const std::optional<fs::path> stream = wait_for(task.source);
    attempt(task.job, "replayed", [&](const fs::path& run_dir) {
      if (!stream)
        throw std::runtime_error(fmt::format(
            "run {} of this world was not simulated (its simulation failed)", task.job.run));
      const StreamHeader header = CycleStreamReader(*stream).header();
      return replay_stream(model, cell.config, *stream,
                           replay_seeds(cell.config, header, std::nullopt), run_dir);
    });
    progress_.add_sim_seconds(cell.config.experiment.duration_s);
  }

  std::vector<RunFailure> failures() const { return failures_; }

 private:
  std::size_t group(std::size_t cell) {
    const auto [it, added] = groups_.emplace(design_.cells[cell].world, groups_.size());
    return it->second;
  }

  /// The stream of a complete folder of the job's group and run that is not to be redone.
  std::optional<fs::path> reusable_stream(const Job& job, const std::vector<Job>& todo) {
    for (std::size_t c = 0; c < design_.cells.size(); ++c) {
      const Job other{c, job.run};
      if (design_.cells[c].world != design_.cells[job.cell].world ||
          std::find(todo.begin(), todo.end(), other) != todo.end())
        continue;
      const fs::path folder = dir_ / job_folder(design_, other);
      if (run_complete(folder, config::to_yaml(design_.cells[c].config)))
        return folder / kStreamFile;
    }
    return std::nullopt;
  }

  void settle(std::size_t slot, std::optional<fs::path> stream) {
    {
      std::lock_guard lock(mutex_);
      slots_[slot].settled = true;
      slots_[slot].stream = std::move(stream);
    }
    settled_.notify_all();
  }

  /// Waits for the slot's simulation, which a worker has taken already (simulations come first).
  std::optional<fs::path> wait_for(std::size_t slot) {
    std::unique_lock lock(mutex_);
    settled_.wait(lock, [&] { return slots_[slot].settled; });
    return slots_[slot].stream;
  }

  bool attempt(const Job& job, const char* how,
               const std::function<RunSummary(const fs::path&)>& make) {
    const fs::path folder = job_folder(design_, job);
    const fs::path run_dir = dir_ / folder;
    const auto start = std::chrono::steady_clock::now();
    try {
      fs::remove_all(run_dir);
      const RunSummary s = make(run_dir);
      const double wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress_.run_finished(fmt::format(
          "{} done ({}): {} presentations, {} antigen types, {} collisions, final FP {} FN {} "
          "({:.2f} s)",
          folder.generic_string(), how, s.presentations, s.antigen_types, s.collisions,
          analysis::rate_text(s.final_fp_rate, 3), analysis::rate_text(s.final_fn_rate, 3),
          wall_s));
      return true;
    } catch (const std::exception& e) {
      std::error_code ec;
      fs::create_directories(run_dir, ec);
      try {
        if (!fs::exists(run_dir / kErrorFile))  // run_one wrote a fuller one
          write_file_atomic(run_dir / kErrorFile, std::string(e.what()) + "\n");
      } catch (...) {  // the failure is still reported below
      }
      progress_.run_finished(fmt::format("{} FAILED: {}", folder.generic_string(), e.what()));
      std::lock_guard lock(mutex_);
      failures_.push_back({job_key(design_, job), folder, e.what()});
      return false;
    }
  }

  const Design& design_;
  const fs::path& dir_;
  Progress& progress_;
  std::map<std::string, std::size_t> groups_;
  std::vector<Slot> slots_;
  std::mutex mutex_;
  std::condition_variable settled_;
  std::vector<RunFailure> failures_;
};

}  // namespace

PlanResult run_plan(const Design& design, const std::vector<Job>& todo, const fs::path& dir,
                    int jobs, Progress& progress) {
  const bool share =
      design.cells.empty() || design.cells[0].config.sweep.pairing != config::Pairing::independent;
  Planner planner(design, dir, progress);
  const std::vector<Task> tasks = planner.plan(todo, share);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < tasks.size(); i = next++) planner.perform(tasks[i]);
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::min<int>(jobs, static_cast<int>(tasks.size())); ++j)
    pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  PlanResult result{planner.failures(), 0, 0};
  for (const Task& t : tasks) (t.simulate ? result.simulated : result.replayed)++;
  std::sort(result.failures.begin(), result.failures.end(),
            [](const RunFailure& a, const RunFailure& b) { return a.folder < b.folder; });
  return result;
}

}  // namespace dcabot::experiment
