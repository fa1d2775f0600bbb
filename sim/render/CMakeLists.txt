# Offscreen rendering (OSMesa + MuJoCo's renderer) of run snapshots and H.264 encoding (FFmpeg).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
mocaman_sim_library(mocaman_render SOURCES osmesa_context.cc scene_camera.cc overlay_layout.cc scene_overlay.cc scene_renderer.cc video_encoder.cc video_recorder.cc
  LINKS mocaman_runner ${OSMESA_LIBRARY} PkgConfig::FFMPEG Threads::Threads)
target_include_directories(mocaman_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
