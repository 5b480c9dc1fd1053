// Linked into every test program: each test process writes its files in a scratch directory of
// its own, removed when its tests end.

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

namespace
{
    /** Creates `singularis-test-XXXXXX` under TEST_TMPDIR (else TMPDIR, else /tmp) and points both
        variables at it, so that testing::TempDir(), std::filesystem::temp_directory_path() and the
        command lines the tests run all write there; removes it with everything in it afterwards.
        Two test runs on one machine (or one run's processes, under `ctest -j`) never share a file,
        and a run leaves nothing behind in /tmp. */
    class ScratchDirectory : public testing::Environment
    {
    public:
        void SetUp() override
        {
            std::string base = "/tmp";
            for (const char *variable : {"TMPDIR", "TEST_TMPDIR"})
                if (const char *value = std::getenv(variable); value != nullptr && value[0] != '\0')
                    base = value;
            std::string pattern = (std::filesystem::path(base) / "singularis-test-XXXXXX").string();
            std::vector<char> name(pattern.begin(), pattern.end());
            name.push_back('\0');
            if (::mkdtemp(name.data()) == nullptr)
            {
                ADD_FAILURE() << "cannot create a scratch directory " << pattern << ": " << std::strerror(errno);
                return;
            }
            path_ = name.data();
            ::setenv("TEST_TMPDIR", path_.c_str(), 1);
            ::setenv("TMPDIR", path_.c_str(), 1);
        }

        void TearDown() override
        {
            if (path_.empty())
                return;
            std::error_code ignored;
            std::filesystem::remove_all(path_, ignored);
        }

    private:
        std::string path_;
    };

    [[maybe_unused]] testing::Environment *const kScratchDirectory =
        testing::AddGlobalTestEnvironment(new ScratchDirectory);
}
