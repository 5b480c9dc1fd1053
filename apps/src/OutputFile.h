#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace singularis::apps
{
    /** Writes `content` to PATH.tmp.PID and renames it over `path`, so that a failed or interrupted
        run never leaves a partial file. Throws UsageError naming the file when it cannot write. */
    void writeAtomically(const std::string &path, const std::string &content);

    /** A JSON number, or null when `v` is not finite (JSON has no NaN or infinity). */
    nlohmann::json jsonNumber(double v);
}
