#include "OutputFile.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "Commands.h"

namespace singularis::apps
{
    void writeAtomically(const std::string &path, const std::string &content)
    {
        std::error_code status;
        if (std::filesystem::exists(path, status) && !std::filesystem::is_regular_file(path, status))
        {
            // A device, a pipe or a directory is written into (or refused), never renamed over.
            std::ofstream out(path, std::ios::binary);
            out << content;
            out.flush();
            if (!out)
                throw UsageError{"cannot write '" + path + "'"};
            return;
        }
        const std::string temporary = path + ".tmp." + std::to_string(getpid());
        {
            std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
            out << content;
            out.flush();
            if (!out)
            {
                std::error_code ignored;
                std::filesystem::remove(temporary, ignored);
                throw UsageError{"cannot write '" + path + "'"};
            }
        }
        std::error_code error;
        std::filesystem::rename(temporary, path, error);
        if (error)
        {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            throw UsageError{"cannot write '" + path + "': " + error.message()};
        }
    }

    nlohmann::json jsonNumber(double v)
    {
        return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    }
}
