# 2D pose of the box centre (pixels) and its size about that centre.
vision_msgs/Pose2D center
float64 size_x
float64 size_y
