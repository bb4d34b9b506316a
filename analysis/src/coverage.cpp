#include "dcabot/analysis/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <vector>

#include "dcabot/common/units.hpp"

namespace dcabot::analysis {
namespace {

constexpr double kMaxCells = 1e8;

struct Pose {
  double x_m{0}, y_m{0}, heading_rad{0};
};

}  // namespace

// Free and visited flags of the cells of the arena bounds, row-major from (min_x, min_y).
class AreaTracker::Raster {
 public:
  Raster(const World2d& world, double cell_m)
      : x0_(world.min_x_m), y0_(world.min_y_m), cell_(cell_m) {
    const double nx = std::ceil((world.max_x_m - world.min_x_m) / cell_m - 1e-9);
    const double ny = std::ceil((world.max_y_m - world.min_y_m) / cell_m - 1e-9);
    if (!(nx * ny <= kMaxCells)) {
      throw std::invalid_argument("coverage raster of " + std::to_string(nx) + " x " +
                                  std::to_string(ny) + " cells is too large");
    }
    nx_ = static_cast<std::size_t>(std::max(0.0, nx));
    ny_ = static_cast<std::size_t>(std::max(0.0, ny));
    free_.assign(nx_ * ny_, 0);
    visited_.assign(nx_ * ny_, 0);
    for (std::size_t j = 0; j < ny_; ++j) {
      for (std::size_t i = 0; i < nx_; ++i) free_[j * nx_ + i] = !blocked(world, cx(i), cy(j));
    }
  }

  double cell_m() const { return cell_; }
  double cx(std::size_t i) const { return x0_ + (static_cast<double>(i) + 0.5) * cell_; }
  double cy(std::size_t j) const { return y0_ + (static_cast<double>(j) + 0.5) * cell_; }

  // Indices [first, last] of the cells whose centres lie in [lo, hi] along one axis.
  bool centre_range(double lo, double hi, double origin, std::size_t count, std::size_t& first,
                    std::size_t& last) const {
    const double a = std::ceil((lo - origin) / cell_ - 0.5);
    const double b = std::floor((hi - origin) / cell_ - 0.5);
    if (count == 0 || b < 0 || a > static_cast<double>(count - 1) || a > b) return false;
    first = static_cast<std::size_t>(std::max(0.0, a));
    last = static_cast<std::size_t>(std::min(static_cast<double>(count - 1), b));
    return true;
  }

  void mark_centre(const Pose& p) {
    const double i = std::floor((p.x_m - x0_) / cell_);
    const double j = std::floor((p.y_m - y0_) / cell_);
    if (i < 0 || j < 0 || i >= static_cast<double>(nx_) || j >= static_cast<double>(ny_)) return;
    visited_[static_cast<std::size_t>(j) * nx_ + static_cast<std::size_t>(i)] = 1;
  }

  // Cells whose centres lie in the rectangle [rear, front] x [-half_w, half_w] of the pose frame.
  void mark_body(const Pose& p, double rear_m, double front_m, double half_w_m) {
    const double c = std::cos(p.heading_rad), s = std::sin(p.heading_rad);
    double lo_x = p.x_m, hi_x = p.x_m, lo_y = p.y_m, hi_y = p.y_m;
    for (double a : {rear_m, front_m}) {
      for (double b : {-half_w_m, half_w_m}) {
        lo_x = std::min(lo_x, p.x_m + c * a - s * b);
        hi_x = std::max(hi_x, p.x_m + c * a - s * b);
        lo_y = std::min(lo_y, p.y_m + s * a + c * b);
        hi_y = std::max(hi_y, p.y_m + s * a + c * b);
      }
    }
    std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0;
    if (!centre_range(lo_x, hi_x, x0_, nx_, i0, i1) || !centre_range(lo_y, hi_y, y0_, ny_, j0, j1))
      return;
    for (std::size_t j = j0; j <= j1; ++j) {
      for (std::size_t i = i0; i <= i1; ++i) {
        const double dx = cx(i) - p.x_m, dy = cy(j) - p.y_m;
        const double a = dx * c + dy * s, b = -dx * s + dy * c;
        if (a >= rear_m && a <= front_m && std::abs(b) <= half_w_m) visited_[j * nx_ + i] = 1;
      }
    }
  }

  AreaCoverage result() const {
    AreaCoverage out;
    out.cell_m = cell_;
    for (std::size_t k = 0; k < free_.size(); ++k) {
      out.free_cells += free_[k];
      out.visited_cells += free_[k] & visited_[k];
    }
    return out;
  }

 private:
  double x0_, y0_, cell_;
  std::size_t nx_{0}, ny_{0};
  std::vector<unsigned char> free_, visited_;
};

std::optional<double> AreaCoverage::fraction() const {
  if (free_cells == 0) return std::nullopt;
  return static_cast<double>(visited_cells) / static_cast<double>(free_cells);
}

AreaTracker::AreaTracker(const World2d& world, const config::BodySpec& body,
                         const AreaCoverageOptions& options)
    : rear_m_(body.front_m - body.length_m),
      front_m_(body.front_m),
      half_w_m_(0.5 * body.width_m),
      whole_body_(options.footprint == Footprint::body) {
  if (!(options.cell_m > 0)) throw std::invalid_argument("coverage cell_m must be positive");
  raster_ = std::make_unique<Raster>(world, options.cell_m);
  // How far a footprint point can be from the pose point: a turn of dh moves it by reach * dh.
  reach_m_ =
      whole_body_ ? std::hypot(std::max(std::abs(rear_m_), std::abs(front_m_)), half_w_m_) : 0.0;
}

AreaTracker::~AreaTracker() = default;
AreaTracker::AreaTracker(AreaTracker&&) noexcept = default;
AreaTracker& AreaTracker::operator=(AreaTracker&&) noexcept = default;

void AreaTracker::add(double x_m, double y_m, double heading_deg) {
  add_path(0, x_m, y_m, heading_deg);
}

void AreaTracker::add_path(std::size_t path, double x_m, double y_m, double heading_deg) {
  if (path >= paths_.size()) paths_.resize(path + 1);
  std::optional<TrajectoryRecord>& last = paths_[path];
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(heading_deg)) return;
  auto mark = [&](const Pose& p) {
    if (whole_body_) {
      raster_->mark_body(p, rear_m_, front_m_, half_w_m_);
    } else {
      raster_->mark_centre(p);
    }
  };
  if (!last) {
    mark({x_m, y_m, heading_deg * kRadPerDeg});
  } else {
    const double dx = x_m - last->true_x_m, dy = y_m - last->true_y_m;
    const double dh_rad = std::remainder(heading_deg - last->true_heading_deg, 360.0) * kRadPerDeg;
    const double moved_m = std::hypot(dx, dy) + std::abs(dh_rad) * reach_m_;
    const double steps = std::max(1.0, std::ceil(moved_m / (0.5 * raster_->cell_m())));
    for (double k = 1; k <= steps; ++k) {
      const double f = k / steps;
      mark({last->true_x_m + f * dx, last->true_y_m + f * dy,
            last->true_heading_deg * kRadPerDeg + f * dh_rad});
    }
  }
  last = TrajectoryRecord{0, x_m, y_m, heading_deg, 0, 0, 0};
}

AreaCoverage AreaTracker::result() const { return raster_->result(); }

AreaCoverage area_coverage(const World2d& world, const config::BodySpec& body,
                           std::span<const TrajectoryRecord> trajectory,
                           const AreaCoverageOptions& options) {
  AreaTracker tracker(world, body, options);
  for (const auto& r : trajectory) tracker.add(r.true_x_m, r.true_y_m, r.true_heading_deg);
  return tracker.result();
}

std::optional<double> AntigenCoverage::fraction_presented() const {
  if (model_types == 0) return std::nullopt;
  return static_cast<double>(presented_types) / static_cast<double>(model_types);
}

std::optional<double> AntigenCoverage::fraction_anomalous_presented() const {
  if (anomalous_types == 0) return std::nullopt;
  return static_cast<double>(presented_anomalous) / static_cast<double>(anomalous_types);
}

AntigenCoverage antigen_coverage(std::span<const PresentationRecord> presentations,
                                 AntigenSource source, const TheoreticalModel& theory) {
  std::unordered_set<std::uint64_t> presented;
  for (const auto& p : presentations) {
    presented.insert(source == AntigenSource::robot ? p.antigen : p.true_antigen);
  }
  const std::vector<std::uint64_t> types(presented.begin(), presented.end());
  return antigen_coverage(types, theory);
}

AntigenCoverage antigen_coverage(std::span<const std::uint64_t> presented_types,
                                 const TheoreticalModel& theory) {
  const std::unordered_set<std::uint64_t> presented(presented_types.begin(), presented_types.end());
  AntigenCoverage out;
  out.model_types = theory.entries.size();
  for (const auto& e : theory.entries) {
    const bool seen = presented.count(e.antigen) > 0;
    out.presented_types += seen ? 1 : 0;
    out.anomalous_types += e.anomalous == 1 ? 1 : 0;
    out.presented_anomalous += seen && e.anomalous == 1 ? 1 : 0;
  }
  for (std::uint64_t id : presented) out.outside_types += theory.find(id) == nullptr ? 1 : 0;
  return out;
}

}  // namespace dcabot::analysis
