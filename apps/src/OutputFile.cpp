#include "OutputFile.h"

#include <algorithm>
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

    void writeAllAtomically(const std::vector<std::pair<std::string, std::string>> &outputs)
    {
        std::vector<std::string> temporaries;
        const auto removeAll = [&temporaries] {
            for (const auto &t : temporaries)
            {
                std::error_code ignored;
                std::filesystem::remove(t, ignored);
            }
        };
        std::vector<std::pair<std::string, std::string>> direct;  // devices and pipes, written last
        for (const auto &[path, content] : outputs)
        {
            std::error_code status;
            if (std::filesystem::exists(path, status) && !std::filesystem::is_regular_file(path, status))
            {
                direct.emplace_back(path, content);
                continue;
            }
            const std::string temporary = path + ".tmp." + std::to_string(getpid());
            temporaries.push_back(temporary);
            std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
            out << content;
            out.flush();
            if (!out)
            {
                removeAll();
                throw UsageError{"cannot write '" + path + "'"};
            }
        }
        std::size_t next = 0;
        for (const auto &[path, content] : outputs)
        {
            if (std::any_of(direct.begin(), direct.end(), [&](const auto &d) { return d.first == path; }))
                continue;
            std::error_code error;
            std::filesystem::rename(temporaries[next++], path, error);
            if (error)
            {
                removeAll();
                throw UsageError{"cannot write '" + path + "': " + error.message()};
            }
        }
        for (const auto &[path, content] : direct)
            writeAtomically(path, content);
    }

    void checkWritable(const std::string &path)
    {
        const std::filesystem::path file(path);
        std::error_code status;
        if (std::filesystem::is_directory(file, status))
            throw UsageError{"cannot write '" + path + "': it is a folder"};
        const std::filesystem::path folder = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
        if (!std::filesystem::is_directory(folder, status) || access(folder.c_str(), W_OK) != 0)
            throw UsageError{"cannot write '" + path + "': no writable folder '" + folder.string() + "'"};
    }

    nlohmann::json jsonNumber(double v)
    {
        return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    }
}
