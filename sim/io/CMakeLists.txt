# Files and paths: atomic outputs, CSV tables, output directories, the source tree's location.
mocaman_sim_library(mocaman_io SOURCES atomic_file.cc background_csv.cc csv_field.cc csv_row.cc csv_table.cc interrupt.cc io_error.cc output_commit.cc
                    output_dir.cc output_lock.cc paths.cc
                    LINKS Eigen3::Eigen mocaman_concurrency)
target_compile_definitions(mocaman_io PRIVATE MOCAMAN_SOURCE_DIR="${MOCAMAN_SOURCE_DIR}")
