// Runs the `singularis` command line from the end-to-end tests.
#pragma once

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace singularis::test
{
    /** Exit status, stdout and stderr of one run. */
    struct CliRun
    {
        int status;
        std::string out;
        std::string err;
    };

    /** The whole content of a file ("" when it does not exist). */
    inline std::string readText(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    /** Runs a shell command line; its stdout is `out`, its exit status `status` (−1 if it did not
        exit). */
    inline CliRun runShell(const std::string &command)
    {
        CliRun r{-1, {}, {}};
        FILE *pipe = popen(command.c_str(), "r");
        if (!pipe)
            return r;
        std::array<char, 4096> buffer{};
        while (std::fgets(buffer.data(), buffer.size(), pipe))
            r.out += buffer.data();
        const int status = pclose(pipe);
        r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return r;
    }

    /** Runs `singularis ARGUMENTS` (SINGULARIS_CLI) through the shell; stderr goes to a file of this
        process, since ctest runs the tests of one file in parallel processes. */
    inline CliRun runCli(const std::string &arguments)
    {
        const std::string errFile = testing::TempDir() + "/singularis_cli_stderr_" + std::to_string(getpid()) + ".txt";
        CliRun r = runShell(std::string(SINGULARIS_CLI) + " " + arguments + " 2>" + errFile);
        r.err = readText(errFile);
        return r;
    }
}
