// The planner and its worker pool (plan.hpp).
#include "plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string_view>
#include <thread>

#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/pool/process_pool.hpp"
#include "dcabot/pool/progress.hpp"
#include "dcabot/record/run_done_file.hpp"
#include "dcabot/replay/replay.hpp"
#include "dcabot/run/fleet_run.hpp"
#include "dcabot/stream/cycle_stream.hpp"
#include "dcabot/tools/run_identity.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

struct Task {
  Job job;
  bool simulate{true};
  fs::path source;  ///< replay: the folder whose stream it reads
};

/// The tasks of `todo`, simulations first: one per group and run index unless
/// a complete folder of the group has that run's stream; the rest replays.
std::vector<Task> plan_tasks(const Design& design, const std::vector<Job>& todo,
                             const fs::path& dir) {
  const bool share = design.cells[0].config.sweep.pairing != config::Pairing::independent;
  std::vector<Task> sims, replays;
  std::map<std::pair<std::string, int>, fs::path> stream_of;  // (world, run) -> folder
  // Looked up once, not per job: a design of many cells must not cost cells x jobs.
  std::map<std::string_view, std::vector<std::size_t>> cells_of_world;
  if (share)
    for (std::size_t c = 0; c < design.cells.size(); ++c)
      cells_of_world[design.cells[c].world].push_back(c);
  std::set<std::pair<std::size_t, int>> to_do;
  for (const Job& job : todo) to_do.emplace(job.cell, job.run);
  for (const Job& job : todo) {
    if (!share) {
      sims.push_back({job, true, {}});
      continue;
    }
    const auto key = std::pair(design.cells[job.cell].world, job.run);
    if (const auto it = stream_of.find(key); it != stream_of.end()) {
      replays.push_back({job, false, it->second});
      continue;
    }
    for (const std::size_t c : cells_of_world.at(key.first)) {  // a complete folder to reuse?
      const Job other{c, job.run};
      if (to_do.count({c, job.run})) continue;
      const fs::path folder = dir / job_folder(design, other);
      if (run_complete(folder, config::to_yaml(design.cells[c].config)) &&
          run_identity_problem(folder, design.cells[c].config, job_key(design, other)).empty()) {
        stream_of[key] = folder;
        break;
      }
    }
    if (const auto it = stream_of.find(key); it != stream_of.end()) {
      replays.push_back({job, false, it->second});
    } else {
      stream_of[key] = dir / job_folder(design, job);
      sims.push_back({job, true, {}});
    }
  }
  sims.insert(sims.end(), replays.begin(), replays.end());
  return sims;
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

RunSummary replay_task(const Design& design, const Cell& cell, const RunModel& model,
                       const Task& task, const fs::path& run_dir) {
  if (!fs::exists(task.source / kRunDoneFile))
    throw std::runtime_error(
        fmt::format("{}: this world's run {} was not simulated (its "
                    "simulation failed)",
                    task.source.string(), task.job.run));
  if (is_fleet(cell.config)) {  // the world and paths as the source run recorded them
    RunSeeds seeds = run_seeds(cell.config, job_key(design, task.job));
    const DoneSeeds recorded = read_run_done(task.source / kRunDoneFile).seeds;
    seeds.world = recorded.world;
    seeds.behaviour = recorded.behaviour;
    return replay_fleet_stream(model, cell.config, task.source, seeds, run_dir);
  }
  const fs::path stream = task.source / kStreamFile;
  const StreamHeader header = CycleStreamReader(stream).header();
  return replay_stream(model, cell.config, stream, replay_seeds(cell.config, header, std::nullopt),
                       run_dir);
}

/// One task, in a thread or a worker process: its line and simulated seconds
/// go to `report`; a failure leaves error.txt and throws.
void perform(const Design& design, const Task& task, const fs::path& dir, TaskReport& report) {
  const Cell& cell = design.cells[task.job.cell];
  const RunModel& model = *design.models[cell.model];
  const fs::path folder = job_folder(design, task.job);
  const fs::path run_dir = dir / folder;
  const double duration_s = cell.config.experiment.duration_s;
  const auto start = std::chrono::steady_clock::now();
  double sim_s = 0;
  try {  // jobs_to_do checked the folder holds only the run's files: run_one clears those
    RunHooks hooks;
    hooks.on_second = [&](double t_s) {
      report.add_sim_seconds(t_s - sim_s);
      sim_s = t_s;
    };
    const RunSummary s =
        task.simulate ? run_one(model, cell.config, job_key(design, task.job), run_dir, {}, hooks)
                      : replay_task(design, cell, model, task, run_dir);
    report.add_sim_seconds(duration_s - sim_s);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.run_finished(fmt::format(
        "{} done ({}): {} presentations, {} antigen types, {} collisions, final FP {} FN {} "
        "({:.2f} s)",
        folder.generic_string(), task.simulate ? "simulated" : "replayed", s.presentations,
        s.antigen_types, s.collisions, analysis::rate_text(s.final_fp_rate, 3),
        analysis::rate_text(s.final_fn_rate, 3), wall_s));
  } catch (const std::exception& e) {
    report.add_sim_seconds(duration_s - sim_s);
    write_error_note(run_dir, e.what());
    report.run_finished(fmt::format("{} FAILED: {}", folder.generic_string(), e.what()));
    throw;
  }
}

/// A phase's tasks on threads; failures by index.
std::vector<TaskFailure> run_threads(std::size_t n, int jobs,
                                     const std::function<void(std::size_t)>& task) {
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::vector<TaskFailure> failures;
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        task(i);
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex);
        failures.push_back({i, e.what()});
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::min<int>(jobs, static_cast<int>(n)); ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  return failures;
}

}  // namespace

PlanResult run_plan(const Design& design, const std::vector<Job>& todo, const fs::path& dir,
                    int jobs, Workers workers, const ProgressSpec& spec) {
  PlanResult result;
  if (todo.empty()) return result;
  const std::vector<Task> tasks = plan_tasks(design, todo, dir);
  const auto sims = static_cast<std::size_t>(
      std::count_if(tasks.begin(), tasks.end(), [](const Task& t) { return t.simulate; }));
  result.simulated = static_cast<int>(sims);
  result.replayed = static_cast<int>(tasks.size() - sims);
  // Phases: [0, sims) simulations, [sims, n) replays; the replays need every stream.
  const std::pair<std::size_t, std::size_t> phases[] = {{0, sims}, {sims, tasks.size()}};
  const bool processes = workers == Workers::processes && jobs > 1;
  std::vector<std::optional<ProcessPool>> pools(2);  // forked before Progress starts its thread
  for (int p = 0; p < 2; ++p) {
    const auto [begin, end] = phases[p];
    if (processes && end - begin > 1)
      pools[p].emplace(std::min<int>(jobs, static_cast<int>(end - begin)),
                       [&, begin = begin](std::size_t i, TaskReport& report) {
                         perform(design, tasks[begin + i], dir, report);
                       });
  }
  std::ostream null_stream(nullptr);
  Progress progress(spec.out ? *spec.out : null_stream, spec.bar, static_cast<int>(tasks.size()),
                    design.cells[0].config.experiment.duration_s);
  std::vector<std::size_t> failed;
  for (int p = 0; p < 2; ++p) {
    const auto [begin, end] = phases[p];
    const std::vector<TaskFailure> failures =
        pools[p] ? pools[p]->run(end - begin, progress)
                 : run_threads(end - begin, jobs, [&, begin = begin](std::size_t i) {
                     perform(design, tasks[begin + i], dir, progress);
                   });
    for (const TaskFailure& f : failures) {
      const Task& task = tasks[begin + f.index];
      const fs::path folder = job_folder(design, task.job);
      if (!fs::exists(dir / folder / kErrorFile)) {  // its worker died before it could write one
        progress.run_finished(fmt::format("{} FAILED: {}", folder.generic_string(), f.what));
        write_error_note(dir / folder, f.what);
      }
      result.failures.push_back({job_key(design, task.job), folder, f.what});
    }
  }
  std::sort(result.failures.begin(), result.failures.end(),
            [](const RunFailure& a, const RunFailure& b) {
              return std::tuple(a.key.median, a.key.run, a.folder) <
                     std::tuple(b.key.median, b.key.run, b.folder);
            });
  return result;
}

}  // namespace dcabot::experiment
