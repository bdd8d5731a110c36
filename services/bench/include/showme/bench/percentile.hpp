// The nearest-rank percentile, the one definition behind every median and p95 the benches and
// the evaluation report: a value that was measured, never an interpolation between two.
#pragma once

#include <optional>
#include <vector>

namespace showme::bench {

// The smallest value with at least p % of `values` at or below it (nearest rank: the
// ceil(p / 100 * n)-th smallest, ranks below 1 taken as 1): p = 50 is the median, p = 100 the
// maximum. Nothing when `values` is empty. `p` is in [0, 100]. Integer counts convert exactly
// below 2^53, so frame counts lose nothing on the way in.
[[nodiscard]] std::optional<double> percentile(std::vector<double> values, double p);

}  // namespace showme::bench
