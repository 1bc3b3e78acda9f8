cmake_minimum_required(VERSION 3.8)
project(semcell_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(vision_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "srv/FindTool.srv"
  "srv/Survey.srv"
  "srv/Reconstruct.srv"
  "srv/SaveMap.srv"
  "srv/LoadMap.srv"
  DEPENDENCIES std_msgs geometry_msgs vision_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
