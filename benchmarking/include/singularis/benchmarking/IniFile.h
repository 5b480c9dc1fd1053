#pragma once

#include <string>
#include <vector>

namespace singularis::benchmarking
{
    /** One `key = value` line of a configuration file, in its section, with where it was written. */
    struct ConfigEntry
    {
        std::string section;
        std::string key;
        std::string value;  ///< "" for a bare `key=` line
        int line = 0;
        int column = 0;
    };

    /** Reads an INI file in the dialect of OMPL.app's benchmark configs: `[section]` headers,
        `key = value` lines (the value may be empty, keys may repeat: `[planner]` lists planner
        instances by bare `rrtconnect=` lines), whole-line comments starting with `#` or `;`.
        Entries are returned in file order. Throws mechanisms::InputError at the line for an
        unreadable file, a line that is neither, an empty key or an entry before any section. */
    std::vector<ConfigEntry> readIniFile(const std::string &path);
}
