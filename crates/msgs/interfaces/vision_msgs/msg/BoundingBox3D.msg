# 3D pose of the box centre and its size (metres) along the box's own axes.
geometry_msgs/Pose center
geometry_msgs/Vector3 size
