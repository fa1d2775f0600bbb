# mocaman_sim: everything that owns MuJoCo, plus the mocaman program.
add_library(mocaman_sim STATIC
  atomic_file.cc
  compare.cc
  csv_table.cc
  human.cc
  mannequin.cc
  mj_handles.cc
  model_info.cc
  output_dir.cc
  painting.cc
  paths.cc
  run.cc
  scenario.cc
  sweep.cc
  world.cc
  yaml_overrides.cc
)
target_include_directories(mocaman_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(mocaman_sim PRIVATE MOCAMAN_SOURCE_DIR="${MOCAMAN_SOURCE_DIR}")
target_link_libraries(mocaman_sim PUBLIC mocaman_controller mujoco::mujoco Threads::Threads)
target_compile_options(mocaman_sim PRIVATE ${MOCAMAN_WARNINGS})

# mocaman_render: offscreen rendering (OSMesa) and video encoding (FFmpeg's libraries).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
add_library(mocaman_render STATIC
  render/osmesa_context.cc
  render/scene_renderer.cc
  render/video_encoder.cc
  render/video_recorder.cc
)
target_include_directories(mocaman_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(mocaman_render PUBLIC mocaman_sim ${OSMESA_LIBRARY} PkgConfig::FFMPEG Threads::Threads)
target_compile_options(mocaman_render PRIVATE ${MOCAMAN_WARNINGS})

add_executable(mocaman main.cc cli_common.cc cli_model_info.cc cli_run.cc cli_compare.cc cli_sweep.cc cli_render.cc
  cli_video_options.cc cli_bench.cc bench.cc)
target_link_libraries(mocaman PRIVATE mocaman_render CLI11::CLI11)
target_compile_options(mocaman PRIVATE ${MOCAMAN_WARNINGS})
