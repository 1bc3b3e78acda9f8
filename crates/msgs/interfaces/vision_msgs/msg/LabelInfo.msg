# Class ids to names for a vision pipeline (published latched, like CameraInfo).
std_msgs/Header header
vision_msgs/VisionClass[] class_map
float32 threshold
