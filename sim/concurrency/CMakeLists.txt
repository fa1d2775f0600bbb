# Hand-over between the loop and its helper threads (noise drawn ahead, files written behind).
mocaman_sim_library(mocaman_concurrency SOURCES block_ring.cc LINKS Threads::Threads)
