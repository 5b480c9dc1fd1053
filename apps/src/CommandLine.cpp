#include "CommandLine.h"

#include <limits>

#include "Commands.h"

namespace po = boost::program_options;

namespace singularis::apps
{
    po::variables_map parseCommandLine(const std::vector<std::string> &args, const po::options_description &options,
                                       const char *positional, const std::string &usage)
    {
        po::positional_options_description p;
        if (positional != nullptr)
            p.add(positional, 1);
        po::variables_map vm;
        try
        {
            po::store(po::command_line_parser(args).options(options).positional(p).run(), vm);
            po::notify(vm);
        }
        catch (const po::required_option &e)
        {
            // The positional argument is an option only inside program_options: not "--file".
            if (positional != nullptr && e.get_option_name() == std::string("--") + positional)
                throw UsageError{std::string("missing the ") + positional + " argument\n" + usage};
            throw UsageError{std::string(e.what()) + "\n" + usage};
        }
        catch (const po::error &e)
        {
            throw UsageError{std::string(e.what()) + "\n" + usage};
        }
        return vm;
    }

    unsigned positiveInteger(const po::variables_map &vm, const std::string &name, const std::string &usage)
    {
        const long long v = vm[name].as<long long>();
        if (v < 1 || v > static_cast<long long>(std::numeric_limits<unsigned>::max()))
            throw UsageError{"--" + name + " must be an integer from 1 to " + std::to_string(std::numeric_limits<unsigned>::max()) +
                             ", not " + std::to_string(v) + "\n" + usage};
        return static_cast<unsigned>(v);
    }
}
