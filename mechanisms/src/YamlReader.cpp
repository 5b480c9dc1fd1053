#include "singularis/mechanisms/YamlReader.h"

#include <algorithm>
#include <cctype>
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

        /** Where the quoted scalar opened at text[open] closes, or npos. */
        std::size_t closingQuote(const std::string &text, std::size_t open)
        {
            const char quote = text[open];
            for (std::size_t k = open + 1; k < text.size(); ++k)
            {
                if (quote == '"' && text[k] == '\\')
                    ++k;  // an escape: \" does not close
                else if (text[k] == quote && quote == '\'' && k + 1 < text.size() && text[k + 1] == '\'')
                    ++k;  // '' is a quote inside '...'
                else if (text[k] == quote)
                    return k;
            }
            return std::string::npos;
        }

        std::size_t skipTagsAndAnchors(const std::string &text, std::size_t k)
        {
            while (k < text.size() && (text[k] == '!' || text[k] == '&'))
            {
                while (k < text.size() && !std::isspace(static_cast<unsigned char>(text[k])))
                    ++k;
                while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k])))
                    ++k;
            }
            return k;
        }

        /** The error of a quote at text[open] that does not close; `bom`: the length of a byte order
            mark the text starts with, not counted in line 1's columns. */
        [[noreturn]] void failUnterminated(const std::string &path, const std::string &text, std::size_t bom,
                                           std::size_t open)
        {
            const std::size_t lineBegin = text.rfind('\n', open) + 1;  // npos + 1 = 0
            const auto line = std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(open), '\n');
            const std::size_t column = open - lineBegin + 1 - (line == 0 ? bom : 0);
            throw InputError(path, static_cast<int>(line) + 1, static_cast<int>(column),
                             std::string("malformed YAML: this quoted string has no closing ") + text[open] +
                                 " (it would run to the end of the file)");
        }

        /** yaml-cpp 0.7 takes a quoted scalar whose closing quote is missing to run to the end of
            the file, swallowing the keys after it: such a scalar is found in the text (a quote at
            its mark, after any tag or anchor, with no closing one) and reported where it opens.
            `offset` is that of yaml-cpp's positions in the text (3 after a UTF-8 byte order mark). */
        void rejectUnterminatedQuotes(const std::string &path, const std::string &text, std::size_t offset,
                                      const YAML::Node &node)
        {
            if (node.IsMap())
                for (const auto &kv : node)
                {
                    rejectUnterminatedQuotes(path, text, offset, kv.first);
                    rejectUnterminatedQuotes(path, text, offset, kv.second);
                }
            else if (node.IsSequence())
                for (const auto &item : node)
                    rejectUnterminatedQuotes(path, text, offset, item);
            if (!node.IsScalar() || node.Mark().is_null())
                return;
            const std::size_t open = skipTagsAndAnchors(text, offset + static_cast<std::size_t>(node.Mark().pos));
            if (open < text.size() && (text[open] == '"' || text[open] == '\'') && closingQuote(text, open) == std::string::npos)
                failUnterminated(path, text, offset, open);
        }

        /** The first quoted scalar with no closing quote, by a light scan of the text (comments
            and block scalars skipped; a quote opens a scalar only where one may start), or npos.
            Only for placing yaml-cpp's errors, which such a quote sends to the end of the file. */
        std::size_t unterminatedQuote(const std::string &text)
        {
            const std::size_t n = text.size();
            const auto opens = [](char previous) { return std::string("\n:-[{,?").find(previous) != std::string::npos; };
            char previous = '\n';  // the last significant character; '\n' at the start of a line
            bool lineStart = true;
            int lineIndent = 0, blockIndent = -1;  // a block scalar: the lines indented more belong to it
            for (std::size_t k = 0; k < n; ++k)
            {
                const char c = text[k];
                const std::size_t lineEnd = std::min(text.find('\n', k), n);  // (lines are short; an error path)
                if (c == '\n')
                {
                    previous = '\n';
                    lineStart = true;
                    continue;
                }
                if (lineStart)
                {
                    const std::size_t first = std::min(text.find_first_not_of(" \t", k), n);
                    const int indent = static_cast<int>(first - k);
                    lineStart = false;
                    if (blockIndent >= 0 && (first >= lineEnd || indent > blockIndent))
                    {
                        k = lineEnd - 1;  // a line of the block scalar (or blank)
                        continue;
                    }
                    blockIndent = -1;
                    lineIndent = indent;
                    k = first - 1;
                    continue;
                }
                if (c == ' ' || c == '\t' || c == '\r')
                    continue;
                if (c == '#' && (previous == '\n' || text[k - 1] == ' ' || text[k - 1] == '\t'))  // k > 0 unless at a line start
                {
                    k = lineEnd - 1;  // a comment
                    continue;
                }
                if (opens(previous))
                {
                    if (c == '"' || c == '\'')
                    {
                        const std::size_t close = closingQuote(text, k);
                        if (close == std::string::npos)
                            return k;
                        k = close;
                        previous = c;
                        continue;
                    }
                    if (c == '|' || c == '>')
                    {
                        blockIndent = lineIndent;
                        k = lineEnd - 1;
                        continue;
                    }
                    if (c == '!' || c == '&' || c == '*')
                    {
                        while (k + 1 < lineEnd && !std::isspace(static_cast<unsigned char>(text[k + 1])))
                            ++k;  // a tag, anchor or alias: what follows may still open a scalar
                        continue;
                    }
                }
                previous = c;
            }
            return std::string::npos;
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
        const std::size_t bom = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;  // yaml-cpp's positions start after it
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
            rejectUnterminatedQuotes(path, text, bom, documents.front());
            return documents.front();
        }
        catch (const YAML::ParserException &e)
        {
            // An unclosed quote makes yaml-cpp fail at the end of a flow collection or of the file.
            if (const std::size_t open = unterminatedQuote(text); open != std::string::npos)
                failUnterminated(path, text, bom, open);
            throw InputError(path, e.mark.line + 1, e.mark.column + 1, "malformed YAML: " + e.msg);
        }
    }

    YamlReader::YamlReader(std::string file) : file_(std::move(file))
    {
    }

    void YamlReader::fail(const YAML::Node &node, const std::string &message, int columnOffset) const
    {
        // An empty value (`key:` with nothing after it) has the mark of the next token, often on
        // the next line: point at its key instead.
        if (node.IsNull())
            for (const auto &[value, key] : emptyValues_)
                if (value.is(node))
                {
                    const YAML::Mark at = key.Mark();
                    throw InputError(file_, at.line + 1, at.column + 1, message + " (the value of '" + key.Scalar() + "' is empty)");
                }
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
            if (kv.second.IsNull())
                emptyValues_.emplace_back(kv.second, kv.first);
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
        std::map<std::string, YAML::Node>::const_iterator laterSymbol = laterConstants_.end();  // the parser's unknown symbol
        const solver::SymbolResolver resolve = [&](const std::string &symbol) -> std::optional<solver::Expression> {
            if (const auto v = variables.find(symbol); v != variables.end())
                return solver::Expression::variable(v->second);
            if (const auto c = constants_.find(symbol); c != constants_.end())
                return solver::Expression(c->second);
            if (const auto later = laterConstants_.find(symbol); later != laterConstants_.end())
                laterSymbol = later;
            return std::nullopt;
        };
        try
        {
            return equation ? solver::parseEquation(text, resolve) : solver::parseExpression(text, resolve);
        }
        catch (const solver::ExpressionError &e)
        {
            // The column inside the scalar when its text stands verbatim on its line (plain, or
            // quoted without escapes); the scalar's start otherwise (folded, multi-line, escapes).
            int offset = 0;
            const YAML::Mark mark = node.Mark();
            std::ifstream in(file_);
            std::string line;
            for (int k = 0; !mark.is_null() && k <= mark.line && std::getline(in, line); ++k)
                if (k == mark.line)
                {
                    std::size_t start = static_cast<std::size_t>(mark.column);
                    if (start < line.size() && (line[start] == '"' || line[start] == '\''))
                        ++start;
                    if (line.compare(start, text.size(), text) == 0)
                        offset = static_cast<int>(start - static_cast<std::size_t>(mark.column) + e.column());
                }
            std::string shown = text;  // one line
            std::replace_if(shown.begin(), shown.end(), [](char c) { return c == '\n' || c == '\t' || c == '\r'; }, ' ');
            shown.erase(shown.find_last_not_of(' ') + 1);
            const std::string later =
                laterSymbol == laterConstants_.end()
                    ? ""
                    : ": it is defined later, at line " + std::to_string(laterSymbol->second.Mark().line + 1) +
                          ", and a constant may use only the constants above it";
            fail(node, "in " + what + " '" + shown + "': " + e.what() + later, offset);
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
            if (kv.first.IsScalar() && !laterConstants_.count(kv.first.Scalar()))
                laterConstants_.emplace(kv.first.Scalar(), kv.first);
        for (const auto &kv : node)
        {
            const std::string name = identifier(kv.first, "a constant name");
            if (constants_.count(name))
                fail(kv.first, "constant '" + name + "' is defined twice");
            laterConstants_.erase(name);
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
