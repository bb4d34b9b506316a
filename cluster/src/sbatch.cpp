#include "dcabot/cluster/sbatch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <stdexcept>

#include "dcabot/common/error.hpp"

namespace dcabot::cluster {
namespace fs = std::filesystem;

namespace {

bool all_digits(std::string_view text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// A field after the first: one or two digits, below `limit`.
bool bounded_field(std::string_view text, int limit) {
  if (!all_digits(text) || text.size() > 2) return false;
  int value = 0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value < limit;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == separator) {
      parts.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  return parts;
}

// Slurm's #SBATCH parser takes shell-style quotes but treats a backslash as an
// escape even inside them, and a line ends a directive: refuse both.
void check_path(const fs::path& path, const std::string& field) {
  const std::string text = path.string();
  if (text.empty()) throw InputError(field + ": must not be empty");
  if (!path.is_absolute()) throw InputError(field + ": must be an absolute path, got " + text);
  if (text.find_first_of("\\\n\r") != std::string::npos)
    throw InputError(field +
                     ": backslashes and line breaks cannot go into an sbatch script: " + text);
}

void check_name(const std::string& value, const std::string& field, bool allow_empty) {
  if (value.empty() && allow_empty) return;
  const bool ok = !value.empty() && std::all_of(value.begin(), value.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == ',';
  });
  if (!ok)
    throw InputError(field + ": expected letters, digits, '_', '-', '.' or ',', got '" + value +
                     "'");
}

// In --output file names '%' starts a replacement symbol; '%%' is a plain '%'.
std::string escape_percent(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '%') out += '%';
  }
  return out;
}

// The #SBATCH lines both scripts share.
std::string common_directives(const SlurmJobSpec& spec, const std::string& kind,
                              const std::string& log_name) {
  std::string out;
  out += fmt::format("#SBATCH --job-name={}-{}\n", spec.job_name, kind);
  out += "#SBATCH --ntasks=1\n";
  if (!spec.partition.empty()) out += fmt::format("#SBATCH --partition={}\n", spec.partition);
  out += fmt::format("#SBATCH --time={}\n", spec.time_limit);
  const std::string log = escape_percent(slurm_dir(spec).string()) + "/" + log_name;
  out += fmt::format("#SBATCH --output={}\n", shell_quote(log));
  return out;
}

}  // namespace

fs::path slurm_dir(const SlurmJobSpec& spec) { return spec.out_dir / "slurm"; }
fs::path sweep_script_path(const SlurmJobSpec& spec) { return slurm_dir(spec) / "sweep.sbatch"; }
fs::path merge_script_path(const SlurmJobSpec& spec) { return slurm_dir(spec) / "merge.sbatch"; }

std::string shell_quote(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') {
      out += "'\\''";  // close, an escaped quote, reopen
    } else {
      out += c;
    }
  }
  return out + "'";
}

bool is_valid_time_limit(std::string_view limit) {
  if (limit == "UNLIMITED" || limit == "INFINITE") return true;
  std::string_view clock = limit;
  const auto dash = limit.find('-');
  if (dash != std::string_view::npos) {
    if (!all_digits(limit.substr(0, dash))) return false;
    clock = limit.substr(dash + 1);
    const auto fields = split(clock, ':');  // D-H, D-H:M, D-H:M:S
    if (fields.size() > 3 || !bounded_field(fields[0], 24)) return false;
    return std::all_of(fields.begin() + 1, fields.end(),
                       [](std::string_view f) { return bounded_field(f, 60); });
  }
  const auto fields = split(clock, ':');  // M, M:S, H:M:S
  if (fields.size() > 3 || !all_digits(fields[0])) return false;
  return std::all_of(fields.begin() + 1, fields.end(),
                     [](std::string_view f) { return bounded_field(f, 60); });
}

void validate(const SlurmJobSpec& spec) {
  if (spec.tasks < 1) throw InputError(fmt::format("--tasks: must be >= 1, got {}", spec.tasks));
  if (spec.cpus_per_task < 1)
    throw InputError(fmt::format("--cpus-per-task: must be >= 1, got {}", spec.cpus_per_task));
  if (!is_valid_time_limit(spec.time_limit))
    throw InputError(
        "--time: expected minutes, M:S, H:M:S, D-H, D-H:M, D-H:M:S or UNLIMITED, got '" +
        spec.time_limit + "'");
  check_name(spec.partition, "--partition", true);
  check_name(spec.job_name, "job name", false);
  check_path(spec.config_file, "config file");
  check_path(spec.out_dir, "--out");
  check_path(spec.dcabot_exe, "dcabot executable");
}

std::string array_option(int tasks) { return fmt::format("--array=0-{}", tasks - 1); }

std::string dependency_option(std::uint64_t array_job_id) {
  return fmt::format("--dependency=afterany:{}", array_job_id);
}

std::string sweep_script(const SlurmJobSpec& spec) {
  std::string out = "#!/bin/bash\n";
  out += "# Written by `dcabot slurm`: array task I runs shard I of the sweep's runs.\n";
  out += "# Submit it, then merge.sbatch after the whole array (any end):\n";
  out += "#   sbatch --parsable sweep.sbatch            # prints ARRAY_ID\n";
  out += "#   sbatch --dependency=afterany:ARRAY_ID merge.sbatch\n";
  out += "# Re-submitting both resumes the sweep: complete runs are skipped.\n";
  out += common_directives(spec, "sweep", "sweep-%A_%a.out");
  out += fmt::format("#SBATCH {}\n", array_option(spec.tasks));
  out += fmt::format("#SBATCH --cpus-per-task={}\n", spec.cpus_per_task);
  out += "set -euo pipefail\n";
  out += fmt::format("exec {} sweep {} --shard \"${{SLURM_ARRAY_TASK_ID}}/{}\" --out {} -j {}",
                     shell_quote(spec.dcabot_exe.string()), shell_quote(spec.config_file.string()),
                     spec.tasks, shell_quote(spec.out_dir.string()), spec.cpus_per_task);
  for (const auto& override_text : spec.overrides) out += " --set " + shell_quote(override_text);
  return out + "\n";
}

std::string merge_script(const SlurmJobSpec& spec) {
  std::string out = "#!/bin/bash\n";
  out += "# Written by `dcabot slurm`: builds the sweep-level results from the run\n";
  out += "# folders once the sweep array has ended; fails, naming them, if runs are\n";
  out += "# missing or incomplete. Submit: sbatch --dependency=afterany:ARRAY_ID merge.sbatch\n";
  out += common_directives(spec, "merge", "merge-%j.out");
  out += "#SBATCH --cpus-per-task=1\n";
  out += "set -euo pipefail\n";
  out += fmt::format("exec {} merge {}\n", shell_quote(spec.dcabot_exe.string()),
                     shell_quote(spec.out_dir.string()));
  return out;
}

std::uint64_t parse_job_id(std::string_view parsable_output) {
  const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  std::string_view text = parsable_output;
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  const std::string_view id_text = text.substr(0, text.find(';'));
  const std::string_view cluster =
      id_text.size() < text.size() ? text.substr(id_text.size() + 1) : std::string_view{};
  std::uint64_t id = 0;
  const auto [end, ec] = std::from_chars(id_text.data(), id_text.data() + id_text.size(), id);
  const bool cluster_ok = std::none_of(cluster.begin(), cluster.end(), is_space) &&
                          (id_text.size() == text.size() || !cluster.empty());
  if (!all_digits(id_text) || ec != std::errc{} || end != id_text.data() + id_text.size() ||
      id == 0 || !cluster_ok)
    throw std::runtime_error("cannot read a job id from sbatch --parsable output: '" +
                             std::string(parsable_output) + "'");
  return id;
}

int sweep_run_count(const config::Config& config) { return config::study_run_count(config); }

}  // namespace dcabot::cluster
