#include "regions.hpp"

#include <algorithm>
#include <cstdint>

namespace dcabot::robot::detail {

int LargestRegion::root(int run) {
  while (runs_[std::size_t(run)].parent != run) {
    Run& r = runs_[std::size_t(run)];
    r.parent = runs_[std::size_t(r.parent)].parent;  // path halving
    run = r.parent;
  }
  return run;
}

void LargestRegion::join(int a, int b) {
  a = root(a);
  b = root(b);
  if (a == b) return;
  if (b < a) std::swap(a, b);
  runs_[std::size_t(b)].parent = a;
  runs_[std::size_t(a)].area += runs_[std::size_t(b)].area;
}

int LargestRegion::operator()(const cv::Mat& mask, const cv::Rect& box) {
  runs_.clear();
  int above_begin = 0, above_end = 0;  // the runs of the row above
  for (int y = box.y; y < box.y + box.height; ++y) {
    const std::uint8_t* row = mask.ptr<std::uint8_t>(y);
    const int begin = static_cast<int>(runs_.size());
    int above = above_begin;
    for (int x = box.x, end = box.x + box.width; x < end;) {
      while (x < end && row[x] == 0) ++x;
      if (x == end) break;
      const int x0 = x;
      while (x < end && row[x] != 0) ++x;
      const int x1 = x - 1;
      const int self = static_cast<int>(runs_.size());
      runs_.push_back({x0, x1, self, x1 - x0 + 1});
      // Runs above touch this one, diagonally too, when they overlap [x0 - 1, x1 + 1].
      while (above < above_end && runs_[std::size_t(above)].x1 < x0 - 1) ++above;
      for (int a = above; a < above_end && runs_[std::size_t(a)].x0 <= x1 + 1; ++a) join(a, self);
    }
    above_begin = begin;
    above_end = static_cast<int>(runs_.size());
  }
  int largest = 0;
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    if (runs_[i].parent == static_cast<int>(i)) largest = std::max(largest, runs_[i].area);
  }
  return largest;
}

}  // namespace dcabot::robot::detail
