#include "CommandLine.h"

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
}
