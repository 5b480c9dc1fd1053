#include "singularis/mechanisms/YamlReader.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <vector>

#include "singularis/mechanisms/InputError.h"
#include "singularis/solver/ExpressionParser.h"

namespace singularis::mechanisms
{
    namespace
    {
        bool isIdentifier(const std::string &s)
        {
            if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_'))
                return false;
            for (char c : s)
                if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
                    return false;
            return s != "pi" && s != "sin" && s != "cos" && s != "sqrt";
        }

        /** yaml-cpp 0.7 takes a quoted scalar whose closing quote is missing to run to the end of
            the file, swallowing the keys after it: such a scalar is found in the text (a quote at
            its mark with no closing one after) and reported where it opens. */
        void rejectUnterminatedQuotes(const std::string &path, const std::string &text, const YAML::Node &node)
        {
            if (node.IsMap())
                for (const auto &kv : node)
                {
                    rejectUnterminatedQuotes(path, text, kv.first);
                    rejectUnterminatedQuotes(path, text, kv.second);
                }
            else if (node.IsSequence())
                for (const auto &item : node)
                    rejectUnterminatedQuotes(path, text, item);
            if (!node.IsScalar() || node.Mark().is_null())
                return;
            const YAML::Mark mark = node.Mark();
            const auto open = static_cast<std::size_t>(mark.pos);
            if (open >= text.size() || (text[open] != '"' && text[open] != '\''))
                return;
            const char quote = text[open];
            for (std::size_t k = open + 1; k < text.size(); ++k)
            {
                if (quote == '"' && text[k] == '\\')
                    ++k;  // an escape: \" does not close
                else if (text[k] == quote && quote == '\'' && k + 1 < text.size() && text[k + 1] == '\'')
                    ++k;  // '' is a quote inside '...'
                else if (text[k] == quote)
                    return;
            }
            throw InputError(path, mark.line + 1, mark.column + 1,
                             std::string("malformed YAML: this quoted string has no closing ") + quote +
                                 " (it would run to the end of the file)");
        }
    }

    std::string joinNames(const std::vector<std::string> &items)
    {
        std::string s;
        for (std::size_t i = 0; i < items.size(); ++i)
            s += (i ? ", " : "") + items[i];
        return s;
    }

    YAML::Node loadYamlFile(const std::string &path)
    {
        std::error_code status;
        if (std::filesystem::is_directory(path, status))
            throw InputError(path, 0, 0, "is a directory, not a YAML file");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw InputError(path, 0, 0, "cannot read the file");
        const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        try
        {
            const std::vector<YAML::Node> documents = YAML::LoadAll(text);
            if (documents.size() > 1)
            {
                const YAML::Mark mark = documents[1].Mark();
                throw InputError(path, mark.line + 1, mark.column + 1,
                                 "a second YAML document: the file must hold one");
            }
            if (documents.empty() || documents.front().IsNull())
                throw InputError(path, 1, 1, "the file is empty: expected a YAML map");
            rejectUnterminatedQuotes(path, text, documents.front());
            return documents.front();
        }
        catch (const YAML::ParserException &e)
        {
            throw InputError(path, e.mark.line + 1, e.mark.column + 1, "malformed YAML: " + e.msg);
        }
    }

    YamlReader::YamlReader(std::string file) : file_(std::move(file))
    {
    }

    void YamlReader::fail(const YAML::Node &node, const std::string &message, int columnOffset) const
    {
        const YAML::Mark mark = node.Mark();
        if (mark.is_null())
            throw InputError(file_, 0, 0, message);
        throw InputError(file_, mark.line + 1, mark.column + 1 + columnOffset, message);
    }

    void YamlReader::checkKeys(const YAML::Node &map, const std::vector<std::string> &allowed, const std::string &what) const
    {
        std::set<std::string> seen;
        for (const auto &kv : map)
        {
            const std::string key = kv.first.Scalar();
            if (!seen.insert(key).second)
                fail(kv.first, "key '" + key + "' is given twice in " + what);
            if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
                fail(kv.first, "unknown key '" + key + "' in " + what + " (expected one of: " + joinNames(allowed) + ")");
        }
    }

    YAML::Node YamlReader::require(const YAML::Node &map, const std::string &key, const std::string &what) const
    {
        const YAML::Node node = map[key];
        if (!node)
            fail(map, what + " needs the key '" + key + "'");
        return node;
    }

    const YAML::Node &YamlReader::map(const YAML::Node &node, const std::string &what) const
    {
        if (!node.IsMap())
            fail(node, "expected " + what + " as a map {key: value, ...}");
        return node;
    }

    const YAML::Node &YamlReader::sequence(const YAML::Node &node, const std::string &what) const
    {
        if (!node.IsSequence())
            fail(node, "expected " + what + " as a list [a, b, ...]");
        return node;
    }

    std::string YamlReader::string(const YAML::Node &node, const std::string &what) const
    {
        if (!node.IsScalar() || node.Scalar().empty())
            fail(node, "expected " + what + " as a non-empty string");
        return node.Scalar();
    }

    std::string YamlReader::identifier(const YAML::Node &node, const std::string &what) const
    {
        const std::string s = string(node, what);
        if (!isIdentifier(s))
            fail(node, "expected " + what + " as a name (letters, digits and '_', starting with a letter or '_'; not pi, sin, cos or sqrt), got '" + s + "'");
        return s;
    }

    bool YamlReader::boolean(const YAML::Node &node, const std::string &what) const
    {
        bool value = false;
        if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
            fail(node, "expected " + what + " as true or false");
        return value;
    }

    bool YamlReader::positiveInfinity(const YAML::Node &node) const
    {
        static const std::set<std::string> spellings = {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"};
        return node.IsScalar() && spellings.count(node.Scalar()) > 0;
    }

    double YamlReader::number(const YAML::Node &node, const std::string &what) const
    {
        if (!node.IsScalar())
            fail(node, "expected " + what + " as a number");
        const std::string text = node.Scalar();
        static const std::set<std::string> otherNonFinite = {".nan", ".NaN", ".NAN", "-.inf", "-.Inf", "-.INF", "nan",
                                                             "NaN",  "inf",  "-inf", "+inf",  "Infinity", "-Infinity"};
        if (positiveInfinity(node) || otherNonFinite.count(text))
            fail(node, "expected " + what + " as a finite number, got '" + text + "'");
        char *end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end != text.c_str() && *end == '\0')
        {
            if (!std::isfinite(v))
                fail(node, "expected " + what + " as a finite number, got '" + text + "'");
            return v;
        }
        const solver::Expression e = expression(node, text, {}, what);
        if (!e.isConstant() || !std::isfinite(e.constantValue()))
            fail(node, "expected " + what + " as a finite number, got '" + text + "'");
        return e.constantValue();
    }

    solver::Expression YamlReader::expression(const YAML::Node &node, const std::string &text,
                                  const std::map<std::string, int> &variables, const std::string &what,
                                  bool equation) const
    {
        const solver::SymbolResolver resolve = [&](const std::string &symbol) -> std::optional<solver::Expression> {
            if (const auto v = variables.find(symbol); v != variables.end())
                return solver::Expression::variable(v->second);
            if (const auto c = constants_.find(symbol); c != constants_.end())
                return solver::Expression(c->second);
            return std::nullopt;
        };
        try
        {
            return equation ? solver::parseEquation(text, resolve) : solver::parseExpression(text, resolve);
        }
        catch (const solver::ExpressionError &e)
        {
            const bool quoted = node.Tag() == "!";
            fail(node, "in " + what + " '" + text + "': " + e.what(), static_cast<int>(e.column()) + (quoted ? 1 : 0));
        }
    }

    Eigen::Vector3d YamlReader::vector(const YAML::Node &node, int size, const std::string &what) const
    {
        if (!node.IsSequence() || static_cast<int>(node.size()) != size)
            fail(node, "expected " + what + " as a list of " + std::to_string(size) + " numbers");
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        for (int i = 0; i < size; ++i)
            v[i] = number(node[i], what);
        return v;
    }

    Eigen::Vector3d YamlReader::axis(const YAML::Node &node, int size, const std::string &what) const
    {
        const Eigen::Vector3d v = vector(node, size, what);
        if (v.norm() < 1e-12)
            fail(node, "expected " + what + " as a non-zero vector");
        return v.normalized();
    }

    solver::Interval YamlReader::range(const YAML::Node &node, const std::string &what) const
    {
        if (!node.IsSequence() || node.size() != 2)
            fail(node, "expected " + what + " as a range [lo, hi]");
        const solver::Interval r{number(node[0], what), number(node[1], what)};
        if (!(r.lo < r.hi))
            fail(node, "expected " + what + " as a non-empty range [lo, hi] with lo < hi");
        return r;
    }

    void YamlReader::readConstants(const YAML::Node &node)
    {
        if (!node)
            return;
        map(node, "'constants'");
        for (const auto &kv : node)
        {
            const std::string name = identifier(kv.first, "a constant name");
            if (constants_.count(name))
                fail(kv.first, "constant '" + name + "' is defined twice");
            constants_[name] = number(kv.second, "constant '" + name + "'");
        }
    }

    long YamlReader::integer(const YAML::Node &node, const std::string &what) const
    {
        const double v = number(node, what);
        if (v < 1 || v != std::floor(v) || v > 1e15)
            fail(node, "expected " + what + " as a positive integer");
        return static_cast<long>(v);
    }
}
