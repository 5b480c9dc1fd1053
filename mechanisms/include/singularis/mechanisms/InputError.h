#pragma once

#include <stdexcept>
#include <string>

namespace singularis::mechanisms
{
    /** Bad input in a mechanism file: what was expected, and where (1-based line and column).

        Printed by the CLI as `FILE:LINE:COLUMN: message` (exit code 2). A line of 0 means the
        whole file. */
    class InputError : public std::runtime_error
    {
    public:
        InputError(const std::string &file, int line, int column, const std::string &message);

        const std::string &file() const
        {
            return file_;
        }
        int line() const
        {
            return line_;
        }
        int column() const
        {
            return column_;
        }
        const std::string &message() const
        {
            return message_;
        }

    private:
        std::string file_;
        int line_;
        int column_;
        std::string message_;
    };
}
