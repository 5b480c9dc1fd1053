#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "singularis/mechanisms/HexapodFile.h"
#include "singularis/mechanisms/MechanismFile.h"

namespace singularis::test
{
    inline std::string modelPath(const std::string &name)
    {
        return std::string(SINGULARIS_MODELS_DIR) + "/" + name + ".yaml";
    }

    inline mechanisms::MechanismFile loadModel(const std::string &name)
    {
        return mechanisms::loadMechanismFile(modelPath(name));
    }

    /** Every bundled mechanism model, by file stem (hexapod files, a kind of their own, are not
        listed: tests/mechanisms/HexapodTest.cpp reads them). */
    inline std::vector<std::string> bundledModels()
    {
        std::vector<std::string> names;
        for (const auto &entry : std::filesystem::directory_iterator(SINGULARIS_MODELS_DIR))
            if (entry.path().extension() == ".yaml" && !mechanisms::isHexapodFile(entry.path().string()))
                names.push_back(entry.path().stem().string());
        std::sort(names.begin(), names.end());
        return names;
    }
}
