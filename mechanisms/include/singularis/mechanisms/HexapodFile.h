#pragma once

#include <map>
#include <string>

#include <yaml-cpp/yaml.h>

#include "singularis/mechanisms/Hexapod.h"
#include "singularis/mechanisms/YamlReader.h"

namespace singularis::mechanisms
{
    /** A hexapod file (docs/yaml-format.md §9): `name`, `description`, `constants`, the `hexapod:`
        section and, for `singularis plan`, `planning:`. */
    struct HexapodFile
    {
        std::string path;
        std::string name;
        std::string description;
        Hexapod hexapod;
        std::map<std::string, double> constants;  ///< `constants:`, also for the CLI's name=value options
        YAML::Node root;  ///< the whole document, for the planning section
    };

    /** True when the YAML document at `path` has a top-level `hexapod:` key (false when it cannot
        be read or parsed: loadMechanismFile() then reports the error). */
    bool isHexapodFile(const std::string &path);

    /** Reads and validates the `hexapod:` section; every error is an InputError at the node at
        fault (FILE:LINE:COLUMN: what was expected). */
    Hexapod readHexapod(const YamlReader &in, const YAML::Node &section);

    /** Reads a hexapod file; throws InputError on any bad input. */
    HexapodFile loadHexapodFile(const std::string &path);
}
