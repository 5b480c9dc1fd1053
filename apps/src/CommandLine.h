#pragma once

#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace singularis::apps
{
    /** Parses a subcommand's arguments with Boost.Program_options: the options, and `positional`
        (when not null) as the name of the one positional argument (the input file). A parse error
        becomes a UsageError carrying the message and `usage`. */
    boost::program_options::variables_map parseCommandLine(const std::vector<std::string> &args,
                                                           const boost::program_options::options_description &options,
                                                           const char *positional, const std::string &usage);
}
