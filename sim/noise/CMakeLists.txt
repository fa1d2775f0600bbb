# Noise streams drawn ahead of the loop (sensor and motor noise).
mocaman_sim_library(mocaman_noise SOURCES normal_stream.cc LINKS mocaman_concurrency)
