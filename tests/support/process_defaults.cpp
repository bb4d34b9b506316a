// The process-wide settings dcabot's main makes (cli/process.cpp), made for
// every test and benchmark executable before its first test: the libraries
// never set them. llvmpipe renders in the calling thread and OpenCV runs one
// thread, so the process pool's forked workers inherit no threads they would
// wait on (a rasteriser thread does not survive fork()).
#include <opencv2/core/utility.hpp>

#include <cstdlib>

namespace {

[[maybe_unused]] const bool kProcessDefaults = [] {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  cv::setNumThreads(1);
  return true;
}();

}  // namespace
