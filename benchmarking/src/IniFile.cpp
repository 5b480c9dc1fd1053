#include "singularis/benchmarking/IniFile.h"

#include <fstream>

#include "singularis/mechanisms/InputError.h"

namespace singularis::benchmarking
{
    namespace
    {
        /** `text` without surrounding blanks; `first` gets the index of its first character. */
        std::string trim(const std::string &text, std::size_t *first = nullptr)
        {
            const auto begin = text.find_first_not_of(" \t\r");
            if (begin == std::string::npos)
            {
                if (first)
                    *first = text.size();
                return {};
            }
            const auto end = text.find_last_not_of(" \t\r");
            if (first)
                *first = begin;
            return text.substr(begin, end - begin + 1);
        }
    }

    std::vector<ConfigEntry> readIniFile(const std::string &path)
    {
        std::ifstream in(path);
        if (!in)
            throw mechanisms::InputError(path, 0, 0, "cannot read the file");
        std::vector<ConfigEntry> entries;
        std::string section, raw;
        for (int line = 1; std::getline(in, raw); ++line)
        {
            std::size_t first = 0;
            // '#' starts a comment anywhere on a line, as in Boost's config files (OMPL.app's).
            const std::string text = trim(raw.substr(0, raw.find('#')), &first);
            const int column = static_cast<int>(first) + 1;
            if (text.empty() || text[0] == ';')
                continue;
            if (text[0] == '[')
            {
                if (text.back() != ']' || trim(text.substr(1, text.size() - 2)).empty())
                    throw mechanisms::InputError(path, line, column, "expected a section header '[name]'");
                section = trim(text.substr(1, text.size() - 2));
                continue;
            }
            const auto equals = text.find('=');
            if (equals == std::string::npos)
                throw mechanisms::InputError(path, line, column, "expected 'key = value' or a section header '[name]'");
            const std::string key = trim(text.substr(0, equals));
            if (key.empty())
                throw mechanisms::InputError(path, line, column, "expected a key before '='");
            if (section.empty())
                throw mechanisms::InputError(path, line, column, "'" + key + "' is outside any section (expected [problem], [benchmark] or [planner] first)");
            entries.push_back({section, key, trim(text.substr(equals + 1)), line, column});
        }
        return entries;
    }
}
