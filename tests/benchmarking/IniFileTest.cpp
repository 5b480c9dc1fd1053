#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "singularis/benchmarking/IniFile.h"
#include "singularis/mechanisms/InputError.h"

using singularis::benchmarking::readIniFile;

namespace
{
    std::string write(const std::string &name, const std::string &text)
    {
        const std::string path = testing::TempDir() + "/" + name + "_" + std::to_string(getpid());
        std::ofstream(path) << text;
        return path;
    }
}

TEST(IniFile, KeepsBareAndRepeatedKeysInFileOrder)
{
    const std::string path = write("ini_ok.cfg", "# comment\n[planner]\nrrtconnect=\n  rrtconnect.range = 0.5 \n\n; other\nrrtconnect=\n[benchmark] # here\nrun_count=2   # runs\n");
    const auto entries = readIniFile(path);
    ASSERT_EQ(entries.size(), 4u);
    EXPECT_EQ(entries[0].section, "planner");
    EXPECT_EQ(entries[0].key, "rrtconnect");
    EXPECT_EQ(entries[0].value, "");
    EXPECT_EQ(entries[0].line, 3);
    EXPECT_EQ(entries[1].key, "rrtconnect.range");
    EXPECT_EQ(entries[1].value, "0.5");
    EXPECT_EQ(entries[1].line, 4);
    EXPECT_EQ(entries[1].column, 3);
    EXPECT_EQ(entries[2].key, "rrtconnect");
    EXPECT_EQ(entries[2].line, 7);
    EXPECT_EQ(entries[3].section, "benchmark");
    EXPECT_EQ(entries[3].value, "2");
}

TEST(IniFile, NamesTheLineOfAMalformedEntry)
{
    for (const auto &[text, line, what] :
         {std::make_tuple("[problem]\nname = a\nworld\n", 3, "expected 'key = value'"),
          std::make_tuple("run_count = 1\n", 1, "outside any section"),
          std::make_tuple("[problem\n", 1, "section header"),
          std::make_tuple("[planner]\n = 3\n", 2, "expected a key")})
    {
        const std::string path = write("ini_bad.cfg", text);
        try
        {
            readIniFile(path);
            ADD_FAILURE() << text;
        }
        catch (const singularis::mechanisms::InputError &e)
        {
            EXPECT_EQ(e.file(), path);
            EXPECT_EQ(e.line(), line) << text;
            EXPECT_NE(e.message().find(what), std::string::npos) << e.message();
        }
    }
}
