# showme_infotheory: the information measures (entropy, MI, co-information, distances, trends)
# over pose tracks (docs/algorithm.md, "Measures"). Pure computation: no DDS, no I/O.
showme_add_library(showme_infotheory
  SOURCES
    src/co_information.cpp
    src/element_measures.cpp
    src/element_window.cpp
    src/entropy.cpp
    src/gap_filler.cpp
    src/information_parameters.cpp
    src/mutual_information.cpp
    src/pair_signal_stream.cpp
    src/pair_window.cpp
    src/quantization.cpp
    src/signal_computer.cpp
    src/sliding_entropy.cpp
    src/trend.cpp
  PUBLIC_DEPENDS showme::showme_core Eigen3::Eigen)

# The measures fix their arithmetic (docs/algorithm.md, "Pose tracks and gaps"): a fused multiply-add
# would change interpolated positions and, through floor(v / q), the bins.
target_compile_options(showme_infotheory PRIVATE -ffp-contract=off)
