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

    /** The value of option `name` (declared as po::value<long long>) as a count or a seed: an
        integer from 1 to 4294967295; UsageError "--NAME must be ..." otherwise. (An unsigned option
        would take "-1" for 4294967295.) */
    unsigned positiveInteger(const boost::program_options::variables_map &vm, const std::string &name,
                             const std::string &usage);
}
