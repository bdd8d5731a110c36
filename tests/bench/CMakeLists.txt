# Tests of showme_bench: the measuring pieces of the benches, with no DDS and no process.
showme_add_test(test_bench_percentile SOURCES test_percentile.cpp DEPENDS showme::showme_bench LABELS unit)
