// A frame of a recorded sequence is named for the sequence folder's last component, also when
// the folder is given with a trailing slash (`orfield render --sequence …/00/` titles "seq 00").
#include "orfield/observe/sequence_frame.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "orfield/io/kitti_sequence.hpp"

namespace orfield::observe {
namespace {

namespace fs = std::filesystem;

class SequenceFrameTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("orfield_sequence_frame_" + std::to_string(::getpid()));
    seq_ = root_ / "sequences" / "07";
    fs::create_directories(seq_);
    const io::KittiCalib calib = io::kittiOdometryCalib();
    std::vector<core::Pose3> lidar;
    for (int i = 0; i < 3; ++i) {
      core::Pose3 p = core::Pose3::Identity();
      p.translation() << 1.0 * i, 0.0, 0.0;
      lidar.push_back(p);
    }
    std::ofstream(seq_ / "calib.txt") << io::formatCalib(calib);
    std::ofstream(seq_ / "poses.txt") << io::formatPoses(io::lidarToCameraPoses(lidar, calib.tr));
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_, seq_;
};

TEST_F(SequenceFrameTest, TheFrameIsNamedForTheFolderWithOrWithoutATrailingSlash) {
  for (const std::string& dir : {seq_.string(), seq_.string() + "/"}) {
    auto seq = io::KittiSequence::open(dir);
    ASSERT_TRUE(seq.hasValue()) << seq.status().message();
    auto frame = loadSequenceFrame(*seq, 1, {});
    ASSERT_TRUE(frame.hasValue()) << frame.status().message();
    EXPECT_EQ(frame->sequence, "07") << dir;
    EXPECT_EQ(frame->index, 1);
  }
}

}  // namespace
}  // namespace orfield::observe
