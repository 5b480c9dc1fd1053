#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace singularis::apps
{
    /** Writes `content` to PATH.tmp.PID and renames it over `path`, so that a failed or interrupted
        run never leaves a partial file. Throws UsageError naming the file when it cannot write. */
    void writeAtomically(const std::string &path, const std::string &content);

    /** Several outputs of one run, all or none: every temporary file is written first, and only
        then renamed over its path; if one cannot be written, none is left. */
    void writeAllAtomically(const std::vector<std::pair<std::string, std::string>> &outputs);

    /** Throws UsageError, before a long computation, when `path` could not be written: its folder
        is missing or not writable, or it is a folder itself. */
    void checkWritable(const std::string &path);

    /** Creates the output folder `path` (and its parents) unless it exists; throws UsageError
        "cannot create the folder ..." when it cannot. */
    void createFolder(const std::string &path);

    /** checkWritable() for each of a run's outputs, which must also be different files, and none
        of them one of the run's `inputs`. */
    void checkOutputs(const std::vector<std::string> &paths, const std::vector<std::string> &inputs);

    /** A JSON number, or null when `v` is not finite (JSON has no NaN or infinity). */
    nlohmann::json jsonNumber(double v);
}
