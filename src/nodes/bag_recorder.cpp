// bag_recorder: see src/ros/bag_recorder.h. It publishes nothing; scripts/record_run.py starts
// it and then the simulation.
#include <ros/ros.h>

#include "../ros/bag_recorder.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "bag_recorder");
  ros::NodeHandle nh, pnh("~");
  catamaran_sim::ros_glue::BagRecorder recorder(nh, pnh);
  if (!recorder.init()) return recorder.failureCode();
  ros::spin();
  return recorder.failedDuringRun() ? 1 : 0;
}
