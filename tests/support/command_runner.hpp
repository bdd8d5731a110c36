// The tests run commands with core's run_command; this keeps their spelling of it.
#pragma once

#include "showme/core/command_runner.hpp"

namespace showme::testing {

using showme::CommandResult;
using showme::run_command;

}  // namespace showme::testing
