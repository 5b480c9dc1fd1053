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
