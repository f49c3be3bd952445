#pragma once

#include <string>

#include "cli11.h"

namespace somod::cli {

// sotool's help, as a designer reads it: each command as it is called, with what it does under
// it; a command's arguments and options with a sentence each, and the command's notes after them.
class HelpFormat : public CLI::Formatter {
public:
    std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override;
};

}  // namespace somod::cli
