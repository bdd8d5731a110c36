# showme_bench: what the `showme bench` commands measure with, apart from their options and
# printing: percentiles, latency windows, resident-memory sampling, load senders and synthetic
# demonstrations. No DDS: the benches hand it their endpoints as functions.
showme_add_library(showme_bench
  SOURCES
    src/percentile.cpp
  PUBLIC_DEPENDS showme::showme_core)
