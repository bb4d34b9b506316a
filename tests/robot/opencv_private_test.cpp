// Robot's OpenCV is private (issue #23): every public header of robot, and so
// everything that includes controller.hpp, compiles without an OpenCV header.
// Every OpenCV header defines CV_VERSION_MAJOR (opencv2/core/version.hpp), so
// a header that pulled one in, directly or through another module's, stops
// this file from compiling. Nothing else may be included before these.
#include "dcabot/robot/behaviours.hpp"
#include "dcabot/robot/classifier.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/robot/laser_map.hpp"
#include "dcabot/robot/localiser.hpp"
#include "dcabot/robot/mcl.hpp"
#include "dcabot/robot/odometry.hpp"
#include "dcabot/robot/signals.hpp"
#include "dcabot/robot/vision.hpp"
#include "dcabot/robot/vision_model.hpp"

#ifdef CV_VERSION_MAJOR
#error "a public header of robot includes OpenCV; keep it behind the implementation files"
#endif

#include <gtest/gtest.h>

#include <type_traits>

namespace dcabot::robot {

// The vision's buffers live behind vision.cpp: a Vision is a model pointer
// and a buffers pointer, whatever OpenCV's types weigh.
TEST(RobotHeaders, VisionHoldsNoOpenCvMembers) {
  EXPECT_EQ(sizeof(Vision), sizeof(std::shared_ptr<const VisionModel>) + sizeof(void*));
  EXPECT_TRUE(std::is_nothrow_move_constructible_v<Vision>);
}

}  // namespace dcabot::robot
