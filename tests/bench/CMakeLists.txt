# Tests of showme_bench: the measuring pieces of the benches, with no DDS and no process.
showme_add_test(test_bench_percentile SOURCES test_percentile.cpp DEPENDS showme::showme_bench LABELS unit)
showme_add_test(test_bench_demonstration_player SOURCES test_demonstration_player.cpp DEPENDS showme::showme_bench LABELS unit)
showme_add_test(test_bench_soak_tally SOURCES test_soak_tally.cpp DEPENDS showme::showme_bench LABELS unit)
showme_add_test(test_bench_process_usage SOURCES test_process_usage.cpp DEPENDS showme::showme_bench LABELS unit)
showme_add_test(test_bench_synthetic_demonstration SOURCES test_synthetic_demonstration.cpp DEPENDS showme::showme_bench LABELS unit)
showme_add_test(test_bench_closed_loop_load SOURCES test_closed_loop_load.cpp DEPENDS showme::showme_bench LABELS unit)
