// The --config file (docs/formats.md): a flat mapping of parameter names, read strictly.
#include <gtest/gtest.h>

#include "showme/analysis/analysis_parameters.hpp"
#include "showme/core/error.hpp"

namespace showme::analysis {
namespace {

std::string error_of(const std::string& text) {
  try {
    (void)parse_analysis_parameters(text, "config.yaml");
  } catch (const InvalidInputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(AnalysisParameters, ReadsKnownNamesAndRefusesOthersWithTheNearest) {
  const auto parameters = parse_analysis_parameters("# overrides\nquantum: 0.02\nmode: paper\n", "config.yaml");
  EXPECT_EQ(parameters.information.quantum, 0.02);
  EXPECT_EQ(parameters.mode, DetectionMode::kPaper);
  EXPECT_EQ(error_of("quantum: 0.02\nwindow_sise: 30\n"),
            "config.yaml:2: unknown key 'window_sise' (did you mean 'window_size'?)");
  EXPECT_EQ(error_of("quantum: 0.02\nquantum: 0.03\n"), "config.yaml:2: key 'quantum' is given twice");
  EXPECT_EQ(error_of("quantum: [1\n").rfind("config.yaml:", 0), 0U);
  EXPECT_EQ(error_of("- quantum\n"), "config.yaml:1: parameters must be a mapping of name: value");
  EXPECT_EQ(error_of("window_size: many\n"), "config.yaml:1: parameter 'window_size' has an unusable value");
}

}  // namespace
}  // namespace showme::analysis
