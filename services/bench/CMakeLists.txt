# showme_bench: what the `showme bench` commands measure with, apart from their options and
# printing: percentiles, latency windows, resident-memory sampling, load senders and synthetic
# demonstrations. No DDS: the benches hand it their endpoints as functions.
showme_add_library(showme_bench
  SOURCES
    src/demonstration_player.cpp
    src/latency_window.cpp
    src/percentile.cpp
    src/process_usage.cpp
    src/service_process.cpp
    src/soak_tally.cpp
    src/synthetic_demonstration.cpp
  # fmt and threads are public: the load sender is a template in its header.
  PUBLIC_DEPENDS showme::showme_core showme::showme_infotheory Eigen3::Eigen fmt::fmt Threads::Threads
  PRIVATE_DEPENDS showme::showme_dataset)
