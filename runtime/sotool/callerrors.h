#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cli11.h"
#include "command.h"

namespace somod::cli {

// The check of an option's value, which CLI11 runs before it converts the value. `what` is how a
// message says what the option takes ("needs a positive whole number"); `accepts` must refuse an
// empty value, as a value left out is described by the same words.
CLI::Validator expects(std::string what, std::function<bool(const std::string& value)> accepts);

// Says on standard error, in sotool's words rather than CLI11's, what is wrong with a call CLI11
// refused to parse, and where to read how the call is made. Returns `unusable`.
int refuseCall(const CLI::ParseError& error, CLI::App& sotool, const std::vector<Command>& commands);

}  // namespace somod::cli
