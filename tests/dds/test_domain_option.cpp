// The --domain option every DDS program shares, and the domain it means: the option when given,
// else SHOWME_DOMAIN_ID, else 0; a benchmark's own default shown in its help. No participant.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <string>
#include <vector>

#include "showme/core/error.hpp"
#include "showme/dds/domain_option.hpp"
#include "showme/dds/service_runtime.hpp"

namespace showme::dds {
namespace {

// Parses `arguments` into a fresh option; the value it leaves.
int parsed(std::vector<std::string> arguments) {
  CLI::App app{"test"};
  int domain_id = kDomainFromEnvironment;
  add_domain_option(app, domain_id);
  std::vector<const char*> argv{"test"};
  for (const auto& argument : arguments) argv.push_back(argument.c_str());
  app.parse(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
  return domain_id;
}

class DomainOption : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* value = std::getenv("SHOWME_DOMAIN_ID")) saved_ = value;
    ::unsetenv("SHOWME_DOMAIN_ID");
  }
  void TearDown() override {
    if (saved_.empty()) {
      ::unsetenv("SHOWME_DOMAIN_ID");
    } else {
      ::setenv("SHOWME_DOMAIN_ID", saved_.c_str(), 1);
    }
  }
  std::string saved_;
};

TEST_F(DomainOption, TheOptionWinsThenTheEnvironmentThenZero) {
  EXPECT_EQ(parsed({"--domain", "12"}), 12);
  EXPECT_EQ(parsed({}), kDomainFromEnvironment);
  EXPECT_EQ(domain_of(kDomainFromEnvironment), 0);
  ::setenv("SHOWME_DOMAIN_ID", "17", 1);
  EXPECT_EQ(domain_of(kDomainFromEnvironment), 17);
  EXPECT_EQ(domain_of(12), 12);
  ::setenv("SHOWME_DOMAIN_ID", "233", 1);
  EXPECT_THROW((void)domain_of(kDomainFromEnvironment), InvalidInputError);
}

TEST_F(DomainOption, OutOfRangeIsAParseErrorAndTheHelpSaysWhatTheDefaultIs) {
  EXPECT_THROW((void)parsed({"--domain", "233"}), CLI::ValidationError);
  CLI::App service{"service"};
  int any = kDomainFromEnvironment;
  add_domain_option(service, any);
  EXPECT_NE(service.help().find("DDS domain id (default: SHOWME_DOMAIN_ID or 0)"), std::string::npos);

  CLI::App bench{"bench"};
  int own = 230;
  add_domain_option(bench, own, "A DDS domain of its own");
  const std::string help = bench.help();
  EXPECT_NE(help.find("A DDS domain of its own"), std::string::npos);
  EXPECT_NE(help.find("230"), std::string::npos) << help;
}

}  // namespace
}  // namespace showme::dds
