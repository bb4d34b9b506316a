#include <algorithm>
#include <charconv>
#include <set>
#include <stdexcept>

#include "dcabot/analysis/plot.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "plot_data.hpp"

namespace dcabot::analysis {
namespace {

struct Figure4Data {
  std::vector<int> medians;  ///< in file order (sorted by the aggregate)
  double max_t_s{0};
  double max_rate{0};  ///< largest defined mean rate
};

std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

template <typename T>
bool parse(std::string_view text, T& value) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && ec == std::errc() && ptr == text.data() + text.size();
}

// The medians, time span and rate span of an fpfn_by_median CSV.
Figure4Data scan(const std::string& text, const std::string& name) {
  constexpr std::string_view kPrefix = "t_s,median,mean_fp_rate,mean_fn_rate";
  if (text.compare(0, kPrefix.size(), kPrefix) != 0) {
    throw InputError(located(name, 1, 0, "", "expected a header starting " + std::string(kPrefix)));
  }
  Figure4Data data;
  std::set<int> seen;
  std::size_t pos = text.find('\n');
  for (int line = 2; pos != std::string::npos && pos + 1 < text.size(); ++line) {
    const std::size_t end = text.find('\n', pos + 1);
    const auto f = fields(std::string_view(text).substr(pos + 1, end - pos - 1));
    pos = end;
    double t_s = 0;
    int median = 0;
    if (f.size() < 4 || !parse(f[0], t_s) || !parse(f[1], median)) {
      throw InputError(located(name, line, 0, "", "expected t_s,median,... numbers"));
    }
    if (seen.insert(median).second) data.medians.push_back(median);
    data.max_t_s = std::max(data.max_t_s, t_s);
    for (int column = 2; column < 4; ++column) {
      double rate = 0;
      if (parse(f[static_cast<std::size_t>(column)], rate))
        data.max_rate = std::max(data.max_rate, rate);
    }
  }
  return data;
}

std::string panel(const std::string& csv, const Figure4Data& data, int column,
                  const std::string& ylabel) {
  std::string out = "set ylabel " + gnuplot_label(ylabel) + "\nplot ";
  for (std::size_t i = 0; i < data.medians.size(); ++i) {
    const std::string m = std::to_string(data.medians[i]);
    out += (i ? ", \\\n     " : "") + plotdata::quoted(csv) + " skip 1 using 1:(column(2) == " + m +
           " ? column(" + std::to_string(column) + ") : NaN) with lines lw 2 title " +
           gnuplot_label("M" + m);
  }
  if (data.medians.empty()) out += "NaN notitle";
  return out + "\n";
}

}  // namespace

void plot_figure4(const std::filesystem::path& sweep_dir, bool truepose, const Gnuplot& gnuplot) {
  const std::string suffix = truepose ? "_truepose" : "";
  const std::string csv = "fpfn_by_median" + suffix + ".csv";
  const auto csv_path = sweep_dir / csv;
  if (!std::filesystem::is_regular_file(csv_path))
    throw InputError(csv_path.string() + ": no such file");
  const Figure4Data data = scan(read_file(csv_path), csv_path.string());
  const std::string ymax = format_fixed(std::max(0.05, 1.1 * data.max_rate), 3);
  std::string gp =
      "# Figure 4 of Oates et al. 2007: gnuplot figure4" + suffix + ".gp (data: " + csv + ")\n";
  gp += "set datafile separator ','\nset terminal pngcairo size 1200,500 font 'Sans,10'\n";
  gp += "set output 'figure4" + suffix + ".png'\n";
  gp += "set multiplot layout 1,2 title " +
        gnuplot_label(std::string("Classification error from the start to t, mean over runs per "
                                  "migration median (") +
                      (truepose ? "antigen of the true pose" : "dead-reckoned antigen") + ")") +
        "\n";
  gp += "set xlabel " + gnuplot_label("time (s)") +
        "\nset xrange [0:" + format_fixed(std::max(1.0, data.max_t_s), 3) +
        "]\nset yrange [0:" + ymax + "]\nset grid\nset key top left\n";
  gp += panel(csv, data, 3, "false-positive rate");
  gp += panel(csv, data, 4, "false-negative rate");
  gp += "unset multiplot\n";
  const auto script = sweep_dir / ("figure4" + suffix + ".gp");
  write_file_atomic(script, gp);
  run_gnuplot(script, gnuplot);
}

}  // namespace dcabot::analysis
