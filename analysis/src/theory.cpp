#include "dcabot/analysis/theory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "csv.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/units.hpp"
#include "dcabot/robot_io/antigen.hpp"

namespace dcabot::analysis {
namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

// Ray directions on one circle shared by all headings: heading h_j is ray
// j * rays_per_heading, and the field around it is D rays either side.
struct RayFan {
  int segments{12};
  int headings_per_segment{10};
  int rays_per_heading{6};
  int half_field_rays{44};
  double first_deg{1.5};  ///< angle of ray 0 = centre of the first heading step
  double step_deg{0.5};
  int rays() const { return segments * headings_per_segment * rays_per_heading; }
};

RayFan make_fan(const config::AntigenSpec& antigen, const config::AnalysisSpec& analysis,
                const TheoryOptions& options) {
  RayFan fan;
  fan.segments = robot::segment_count(antigen);
  const double segment_deg = 360.0 / fan.segments;
  fan.headings_per_segment =
      std::max(1, static_cast<int>(std::lround(segment_deg / analysis.truth_heading_step_deg)));
  const double heading_step_deg = segment_deg / fan.headings_per_segment;
  fan.rays_per_heading =
      std::max(1, static_cast<int>(std::ceil(heading_step_deg / options.ray_step_deg - 1e-9)));
  fan.step_deg = heading_step_deg / fan.rays_per_heading;
  fan.first_deg = 0.5 * heading_step_deg;
  fan.half_field_rays =
      static_cast<int>(std::floor(analysis.truth_fov_half_deg / fan.step_deg + 1e-9));
  return fan;
}

// Unit directions of the fan's rays.
std::vector<std::array<double, 2>> fan_directions(const RayFan& fan) {
  std::vector<std::array<double, 2>> dirs(static_cast<std::size_t>(fan.rays()));
  for (int i = 0; i < fan.rays(); ++i) {
    const double angle = (fan.first_deg + i * fan.step_deg) * kRadPerDeg;
    dirs[static_cast<std::size_t>(i)] = {std::cos(angle), std::sin(angle)};
  }
  return dirs;
}

// Marks the rays whose angle lies in [lo_deg, hi_deg] (any turn), widened by a
// margin far above the rounding of a ray's direction and of the hit tests.
void mark_span(const RayFan& fan, double lo_deg, double hi_deg, std::vector<char>& candidate) {
  constexpr double kMarginDeg = 1e-4;
  const int n = fan.rays();
  if (hi_deg - lo_deg >= 360.0) {
    std::fill(candidate.begin(), candidate.end(), 1);
    return;
  }
  const auto first =
      static_cast<long>(std::ceil((lo_deg - kMarginDeg - fan.first_deg) / fan.step_deg));
  const auto last =
      static_cast<long>(std::floor((hi_deg + kMarginDeg - fan.first_deg) / fan.step_deg));
  for (long i = first; i <= last; ++i) candidate[static_cast<std::size_t>((i % n + n) % n)] = 1;
}

// A ray from a point outside a convex shape can only meet it within the angle
// the shape spans from there; the rays outside every shape's angle miss.
void mark_candidates(const World2d& world, const RayFan& fan, double x_m, double y_m,
                     std::vector<char>& candidate) {
  candidate.assign(static_cast<std::size_t>(fan.rays()), 0);
  for (const Disc& disc : world.discs) {
    const double dx = disc.x_m - x_m, dy = disc.y_m - y_m, d = std::hypot(dx, dy);
    if (d <= disc.radius_m) return mark_span(fan, 0.0, 360.0, candidate);
    const double centre_deg = std::atan2(dy, dx) / kRadPerDeg;
    const double half_deg = std::asin(disc.radius_m / d) / kRadPerDeg;
    mark_span(fan, centre_deg - half_deg, centre_deg + half_deg, candidate);
  }
  for (const Rect& r : world.rects) {
    const double cx = r.x_m - x_m, cy = r.y_m - y_m;
    const double lx = -cx * r.cos_yaw - cy * r.sin_yaw, ly = cx * r.sin_yaw - cy * r.cos_yaw;
    if (std::abs(lx) <= r.half_x_m && std::abs(ly) <= r.half_y_m) {
      return mark_span(fan, 0.0, 360.0, candidate);
    }
    // Corners seen from the point, as angles from the direction of the centre:
    // the point is outside, so they lie within half a turn of it.
    double lo_deg = 0.0, hi_deg = 0.0;
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) {
        const double kx = cx + sx * r.half_x_m * r.cos_yaw - sy * r.half_y_m * r.sin_yaw;
        const double ky = cy + sx * r.half_x_m * r.sin_yaw + sy * r.half_y_m * r.cos_yaw;
        const double off_deg = std::atan2(cx * ky - cy * kx, cx * kx + cy * ky) / kRadPerDeg;
        lo_deg = std::min(lo_deg, off_deg);
        hi_deg = std::max(hi_deg, off_deg);
      }
    }
    const double centre_deg = std::atan2(cy, cx) / kRadPerDeg;
    mark_span(fan, centre_deg + lo_deg, centre_deg + hi_deg, candidate);
  }
}

// The nearest hit of every ray within range (infinite distance: none), stored
// with half_field_rays of wrap-around padding on both sides so a field is one
// contiguous slice. Rays that cannot meet any shape are not cast.
void cast_fan(const World2d& world, const RayFan& fan,
              const std::vector<std::array<double, 2>>& dirs, double x_m, double y_m,
              double range_m, std::vector<char>& candidate, std::vector<RayHit>& padded) {
  const int n = fan.rays();
  const int pad = fan.half_field_rays;
  padded.assign(static_cast<std::size_t>(n + 2 * pad), RayHit{kNoHit, false});
  mark_candidates(world, fan, x_m, y_m, candidate);
  for (int i = 0; i < n; ++i) {
    if (!candidate[static_cast<std::size_t>(i)]) continue;
    const auto& d = dirs[static_cast<std::size_t>(i)];
    if (const auto hit = cast_ray(world, x_m, y_m, d[0], d[1], range_m)) {
      padded[static_cast<std::size_t>(i + pad)] = *hit;
    }
  }
  for (int k = 0; k < pad; ++k) {
    padded[static_cast<std::size_t>(k)] =
        padded[static_cast<std::size_t>(((k - pad) % n + n) % n + pad)];
    padded[static_cast<std::size_t>(n + pad + k)] = padded[static_cast<std::size_t>(k % n + pad)];
  }
}

// Whether the nearest hit in the field around each heading is anomalous, the
// first of equal nearest hits deciding. A field starts on a multiple of
// rays_per_heading, so it is whole blocks of that many rays and a tail: each
// block's first nearest hit is found once and shared by the fields over it.
void anomalous_fields(const RayFan& fan, const std::vector<RayHit>& padded,
                      std::vector<const RayHit*>& block_nearest, std::vector<char>& out) {
  const auto block = static_cast<std::size_t>(fan.rays_per_heading);
  const std::size_t field = static_cast<std::size_t>(2 * fan.half_field_rays) + 1;
  const std::size_t whole = field / block, tail = field % block;
  block_nearest.resize(padded.size() / block);
  for (std::size_t b = 0; b < block_nearest.size(); ++b) {
    const RayHit* nearest = &padded[b * block];
    for (std::size_t i = b * block + 1; i < (b + 1) * block; ++i) {
      if (padded[i].distance_m < nearest->distance_m) nearest = &padded[i];
    }
    block_nearest[b] = nearest;
  }
  out.resize(static_cast<std::size_t>(fan.segments * fan.headings_per_segment));
  for (std::size_t j = 0; j < out.size(); ++j) {
    const RayHit* nearest = &padded[j * block];
    for (std::size_t b = j; b < j + whole; ++b) {
      if (block_nearest[b]->distance_m < nearest->distance_m) nearest = block_nearest[b];
    }
    for (std::size_t i = (j + whole) * block; i < (j + whole) * block + tail; ++i) {
      if (padded[i].distance_m < nearest->distance_m) nearest = &padded[i];
    }
    out[j] = nearest->anomalous ? 1 : 0;
  }
}

}  // namespace

const TheoreticalEntry* TheoreticalModel::find(std::uint64_t antigen) const {
  const auto it =
      std::lower_bound(entries.begin(), entries.end(), antigen,
                       [](const TheoreticalEntry& e, std::uint64_t a) { return e.antigen < a; });
  return it != entries.end() && it->antigen == antigen ? &*it : nullptr;
}

std::vector<TheoreticalEntry> theory_for_square(const World2d& world, int square_x, int square_y,
                                                const config::AntigenSpec& antigen,
                                                const config::AnalysisSpec& analysis,
                                                const TheoryOptions& options) {
  const RayFan fan = make_fan(antigen, analysis, options);
  const double square_m = antigen.square_mm / 1000.0;
  const int grid =
      std::max(1, static_cast<int>(std::lround(antigen.square_mm / analysis.truth_grid_mm)));
  const double range_m = analysis.truth_range_mm / 1000.0;
  std::vector<int> hits(static_cast<std::size_t>(fan.segments), 0);
  int positions = 0;
  const auto dirs = fan_directions(fan);
  std::vector<RayHit> ray_hits;
  std::vector<char> candidate;
  std::vector<const RayHit*> block_nearest;
  std::vector<char> anomalous;
  for (int ix = 0; ix < grid; ++ix) {
    for (int iy = 0; iy < grid; ++iy) {
      const double x_m = (square_x + (ix + 0.5) / grid) * square_m;
      const double y_m = (square_y + (iy + 0.5) / grid) * square_m;
      if (blocked(world, x_m, y_m, options.clearance_m)) continue;
      ++positions;
      cast_fan(nearby(world, x_m, y_m, range_m), fan, dirs, x_m, y_m, range_m, candidate, ray_hits);
      anomalous_fields(fan, ray_hits, block_nearest, anomalous);
      for (std::size_t j = 0; j < anomalous.size(); ++j) {
        if (anomalous[j]) ++hits[j / static_cast<std::size_t>(fan.headings_per_segment)];
      }
    }
  }
  std::vector<TheoreticalEntry> out;
  if (positions == 0) return out;
  const int poses = positions * fan.headings_per_segment;
  for (int s = 0; s < fan.segments; ++s) {
    TheoreticalEntry e;
    e.antigen = robot::encode_antigen({square_x, square_y, s});
    e.square_x = square_x;
    e.square_y = square_y;
    e.segment = s;
    e.poses = poses;
    e.mcav = static_cast<double>(hits[static_cast<std::size_t>(s)]) / poses;
    e.anomalous = e.mcav > analysis.mcav_threshold ? 1 : 0;
    out.push_back(e);
  }
  return out;
}

TheoreticalModel compute_theory(const config::ScenarioSpec& scenario,
                                const config::AntigenSpec& antigen,
                                const config::AnalysisSpec& analysis,
                                const TheoryOptions& options) {
  // The bound the loader checks holds wherever the model is built (truth --scenario too).
  if (const auto problem = config::theory_problem(scenario, antigen, analysis))
    throw InputError(problem->key + ": " + problem->reason);
  const World2d world = make_world(scenario);
  const double square_m = antigen.square_mm / 1000.0;
  // Squares overlapping the bounds; a tiny tolerance keeps 3.0 / 0.3 from adding a column.
  const int x0 = static_cast<int>(std::floor(scenario.min_x_m / square_m + 1e-9));
  const int y0 = static_cast<int>(std::floor(scenario.min_y_m / square_m + 1e-9));
  const int x1 = static_cast<int>(std::ceil(scenario.max_x_m / square_m - 1e-9));
  const int y1 = static_cast<int>(std::ceil(scenario.max_y_m / square_m - 1e-9));
  TheoreticalModel table;
  for (int sx = x0; sx < x1; ++sx) {
    for (int sy = y0; sy < y1; ++sy) {
      for (const auto& e : theory_for_square(world, sx, sy, antigen, analysis, options)) {
        table.entries.push_back(e);
      }
    }
  }
  std::sort(
      table.entries.begin(), table.entries.end(),
      [](const TheoreticalEntry& a, const TheoreticalEntry& b) { return a.antigen < b.antigen; });
  return table;
}

std::string theory_csv(const TheoreticalModel& table) {
  std::string out = "antigen,square_x,square_y,segment,mcav,class\n";
  for (const auto& e : table.entries) {
    out += std::to_string(e.antigen) + ',' + std::to_string(e.square_x) + ',' +
           std::to_string(e.square_y) + ',' + std::to_string(e.segment) + ',' +
           format_fixed(e.mcav, 6) + ',' + std::to_string(e.anomalous) + '\n';
  }
  return out;
}

TheoreticalModel parse_theory_csv(std::string_view text, const std::string& name) {
  csv::Reader reader(text, name, "antigen,square_x,square_y,segment,mcav,class");
  TheoreticalModel table;
  while (reader.next()) {
    TheoreticalEntry e;
    e.antigen = reader.unsigned_int(0);
    e.square_x = static_cast<int>(reader.signed_int(1));
    e.square_y = static_cast<int>(reader.signed_int(2));
    e.segment = static_cast<int>(reader.unsigned_int(3));
    e.mcav = reader.number(4);
    e.anomalous = static_cast<int>(reader.unsigned_int(5));
    if (robot::encode_antigen({e.square_x, e.square_y, e.segment}) != e.antigen) {
      reader.fail("antigen " + std::to_string(e.antigen) +
                  " does not match its square and segment");
    }
    if (e.anomalous > 1) reader.fail("column 6: class must be 0 or 1");
    if (!table.entries.empty() && table.entries.back().antigen >= e.antigen) {
      reader.fail("rows must be sorted by antigen, without repeats");
    }
    table.entries.push_back(e);
  }
  return table;
}

TheoreticalModel read_theory_csv(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file.string() + ": no such file");
  return parse_theory_csv(read_file(file), file.string());
}

}  // namespace dcabot::analysis
