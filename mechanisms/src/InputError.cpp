#include "singularis/mechanisms/InputError.h"

namespace singularis::mechanisms
{
    namespace
    {
        std::string format(const std::string &file, int line, int column, const std::string &message)
        {
            if (line <= 0)
                return file + ": " + message;
            return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
        }
    }

    InputError::InputError(const std::string &file, int line, int column, const std::string &message)
      : std::runtime_error(format(file, line, column, message)), file_(file), line_(line), column_(column),
        message_(message)
    {
    }
}
