#pragma once
// The largest 8-connected region of a binary mask, by runs: each row's
// horizontal runs of set pixels are joined (union-find) with the runs of the
// row above that touch them, diagonals included. The same regions and pixel
// counts as cv::connectedComponentsWithStats(..., 8, ...), at the cost of one
// pass over the box and a few operations per run.
#include <vector>

#include <opencv2/core.hpp>

namespace dcabot::robot::detail {

class LargestRegion {
 public:
  /// Pixels of the largest 8-connected region of the non-zero pixels of
  /// `mask` (CV_8U) inside `box`; 0 if there are none. Reuses its buffer.
  int operator()(const cv::Mat& mask, const cv::Rect& box);

 private:
  struct Run {
    int x0, x1;  ///< first and last column
    int parent;  ///< union-find link; a root's own index
    int area;    ///< pixels of the region, valid at its root
  };
  int root(int run);
  void join(int a, int b);

  std::vector<Run> runs_;
};

}  // namespace dcabot::robot::detail
