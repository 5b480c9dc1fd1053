// Each kind of bad input gives one InputError naming file:line:column and what was expected.
#include <gtest/gtest.h>

#include "singularis/mechanisms/InputError.h"
#include "singularis/mechanisms/MechanismFile.h"

using namespace singularis::mechanisms;

namespace
{
    struct BadFile
    {
        const char *file;
        const char *expected;  ///< a phrase of the message
        int line = 0, column = 0;  ///< where, when checked
    };

    void PrintTo(const BadFile &f, std::ostream *os)
    {
        *os << f.file;
    }

    const BadFile kBadFiles[] = {
        {"malformed.yaml", "malformed YAML"},
        {"unknown-key.yaml", "unknown key"},
        {"unknown-joint-type.yaml", "unknown joint type"},
        {"disconnected-link.yaml", "is not connected to the ground"},
        {"unknown-link.yaml", "which is not in 'links'"},
        {"wrong-vector-size.yaml", "as a list of 2 numbers"},
        {"non-finite.yaml", "finite number"},
        {"zero-axis.yaml", "non-zero vector"},
        {"empty-range.yaml", "non-empty range"},
        {"unknown-symbol.yaml", "unknown symbol"},
        {"folded-expression.yaml", "in equation 2 'x^2 + y^2 = 1 + bar': unknown symbol 'bar'", 9, 5},
        {"escaped-expression.yaml", "in equation 2 'x^2 + y^2 = 1 +   bar': unknown symbol 'bar'", 9, 5},
        {"empty-value.yaml", "expected 'equations' as a list [a, b, ...] (the value of 'equations' is empty)", 7, 1},
        {"later-constant.yaml", "unknown symbol 'L2': it is defined later, at line 7, and a constant may use only the constants above it", 6, 10},
        {"expression-syntax.yaml", "expected"},
        {"missing-name.yaml", "needs the key 'name'"},
        {"duplicate-key.yaml", "is given twice"},
        {"auxiliary-input.yaml", "cannot be auxiliary"},
        {"auxiliary-all.yaml", "at least one variable that is not auxiliary"},
        {"empty.yaml", "the file is empty"},
        {"two-documents.yaml", "a second YAML document"},
        {"unterminated-quote.yaml", "this quoted string has no closing \"", 4, 14},
        {"unterminated-quote-tagged.yaml", "this quoted string has no closing \"", 9, 20},
        {"unterminated-quote-flow.yaml", "this quoted string has no closing '", 5, 13},
        {"constant-joint-name.yaml", "constant 'A' has the name of a named coordinate", 5, 13},
    };
}

class BadInput : public ::testing::TestWithParam<BadFile>
{
};

TEST_P(BadInput, GivesOneClearErrorWithFileLineAndColumn)
{
    const std::string path = std::string(SINGULARIS_TEST_DATA_DIR) + "/bad/" + GetParam().file;
    try
    {
        const MechanismFile f = loadMechanismFile(path);
        checkMobility(f);
        FAIL() << path << " was accepted";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), path);
        EXPECT_GT(e.line(), 0) << e.what();
        EXPECT_GT(e.column(), 0) << e.what();
        if (GetParam().line > 0)
        {
            EXPECT_EQ(e.line(), GetParam().line) << e.what();
            EXPECT_EQ(e.column(), GetParam().column) << e.what();
        }
        EXPECT_NE(e.message().find(GetParam().expected), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind(path + ":" + std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": ", 0), 0u);
    }
}

INSTANTIATE_TEST_SUITE_P(Files, BadInput, ::testing::ValuesIn(kBadFiles), [](const auto &info) {
    std::string n = info.param.file;
    n = n.substr(0, n.find('.'));
    std::replace(n.begin(), n.end(), '-', '_');
    return n;
});

TEST(BadInput, MissingFileIsReported)
{
    EXPECT_THROW(loadMechanismFile("/nonexistent/mechanism.yaml"), InputError);
}
