# vn_uav: the drone simulation every drone world links (neighborhood, city): the world
# description and its file format, Bullet physics, the quadrotor and its attitude
# controller, the headless EGL camera, the top-down map (drawn with OpenCV), and
# vn::uav::DroneEnv, the vn::Environment on top.
#
# Bullet comes in double precision (PkgConfig::BULLET, found at the top): Debian's
# bullet-float64 libraries with the BT_USE_DOUBLE_PRECISION their headers need (the plain
# libBullet*.so that find_package(Bullet) names are single precision; mixing the two
# corrupts memory).

add_library(vn_uav STATIC
  src/world.cpp src/world_file.cpp src/world_builder.cpp src/physics.cpp src/quadrotor.cpp src/flight_command.cpp
  src/attitude_controller.cpp src/egl_context.cpp src/meshes.cpp src/camera.cpp src/navigation.cpp
  src/top_down_map.cpp src/drone_env.cpp)
add_library(VizNav::uav ALIAS vn_uav)
target_include_directories(vn_uav PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vn_uav PUBLIC VizNav::plugin_api VizNav::pilots PkgConfig::BULLET
  PRIVATE PkgConfig::EGL yaml-cpp opencv_core opencv_imgproc)
# Linked into plugin .so files: position independent (the project default) and, like the
# plugins themselves, exporting nothing.
set_target_properties(vn_uav PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
