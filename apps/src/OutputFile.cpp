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
        writeAllAtomically({{path, content}});
    }

    void writeAllAtomically(const std::vector<std::pair<std::string, std::string>> &outputs)
    {
        const auto write = [](const std::string &file, const std::string &content, std::ios::openmode mode) {
            std::ofstream out(file, mode);
            out << content;
            out.flush();
            return static_cast<bool>(out);
        };
        std::vector<std::string> temporaries;  // "" for a device or a pipe: written into, never renamed over
        const auto removeAll = [&temporaries] {
            for (const auto &t : temporaries)
            {
                std::error_code ignored;
                if (!t.empty())
                    std::filesystem::remove(t, ignored);
            }
        };
        for (const auto &[path, content] : outputs)
        {
            std::error_code status;
            const bool special = std::filesystem::exists(path, status) && !std::filesystem::is_regular_file(path, status);
            temporaries.push_back(special ? std::string() : path + ".tmp." + std::to_string(getpid()));
            if (!special && !write(temporaries.back(), content, std::ios::binary | std::ios::trunc))
            {
                removeAll();
                throw UsageError{"cannot write '" + path + "'"};
            }
        }
        // Devices first, so that a failed one leaves no regular file renamed into place.
        for (std::size_t k = 0; k < outputs.size(); ++k)
            if (temporaries[k].empty() && !write(outputs[k].first, outputs[k].second, std::ios::binary))
            {
                removeAll();
                throw UsageError{"cannot write '" + outputs[k].first + "'"};
            }
        for (std::size_t k = 0; k < outputs.size(); ++k)
        {
            if (temporaries[k].empty())
                continue;
            std::error_code error;
            std::filesystem::rename(temporaries[k], outputs[k].first, error);
            if (error)
            {
                removeAll();
                throw UsageError{"cannot write '" + outputs[k].first + "': " + error.message()};
            }
        }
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

    void createFolder(const std::string &path)
    {
        std::error_code status;
        std::filesystem::create_directories(path, status);
        if (status || !std::filesystem::is_directory(path))
            throw UsageError{"cannot create the folder '" + path + "'" + (status ? ": " + status.message() : "")};
    }

    namespace
    {
        bool sameFile(const std::string &a, const std::string &b)
        {
            std::error_code status;
            if (std::filesystem::equivalent(a, b, status))  // also through links
                return true;
            return std::filesystem::weakly_canonical(a) == std::filesystem::weakly_canonical(b);
        }
    }

    void checkOutputs(const std::vector<std::string> &paths, const std::vector<std::string> &inputs)
    {
        for (std::size_t i = 0; i < paths.size(); ++i)
        {
            for (const std::string &input : inputs)
                if (sameFile(paths[i], input))
                    throw UsageError{"the output '" + paths[i] + "' is the input file '" + input + "': it would be overwritten"};
            checkWritable(paths[i]);
            for (std::size_t j = 0; j < i; ++j)
                if (sameFile(paths[i], paths[j]))
                    throw UsageError{"the output files must differ, but '" + paths[i] + "' is given twice"};
        }
    }

    nlohmann::json jsonNumber(double v)
    {
        return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    }
}
