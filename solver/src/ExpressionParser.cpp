#include "singularis/solver/ExpressionParser.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cstdio>
#include <system_error>
#include <vector>

namespace singularis::solver
{
    ExpressionError::ExpressionError(std::size_t column, const std::string &message)
      : std::runtime_error(message), column_(column)
    {
    }

    std::size_t ExpressionError::column() const
    {
        return column_;
    }

    namespace
    {
        constexpr double pi = 3.141592653589793238462643383279502884;

        /** \brief Maximum nesting of parentheses and unary operators (bounds the recursion). */
        constexpr int maxDepth = 256;

        enum class TokenType
        {
            Number,
            Identifier,
            Plus,
            Minus,
            Star,
            Slash,
            Caret,
            LeftParenthesis,
            RightParenthesis,
            Comma,
            Equals,
            End
        };

        struct Token
        {
            TokenType type;
            std::size_t column;
            std::string text;
            double value;
        };

        bool isDigit(char c)
        {
            return c >= '0' && c <= '9';
        }

        bool isIdentifierStart(char c)
        {
            return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
        }

        bool isIdentifierChar(char c)
        {
            return isIdentifierStart(c) || isDigit(c) || c == '.';
        }

        bool isSpace(char c)
        {
            return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
        }

        /** \brief Scans a number starting at \e start; returns its end. */
        std::size_t scanNumber(const std::string &text, std::size_t start)
        {
            std::size_t i = start;
            while (i < text.size() && isDigit(text[i]))
                ++i;
            if (i < text.size() && text[i] == '.')
                ++i;
            while (i < text.size() && isDigit(text[i]))
                ++i;
            if (i < text.size() && (text[i] == 'e' || text[i] == 'E'))
            {
                ++i;
                if (i < text.size() && (text[i] == '+' || text[i] == '-'))
                    ++i;
                if (i == text.size() || !isDigit(text[i]))
                    throw ExpressionError(start, "expected digits in the exponent of the number '" +
                                                     text.substr(start, i - start) + "'");
                while (i < text.size() && isDigit(text[i]))
                    ++i;
            }
            return i;
        }

        std::vector<Token> tokenize(const std::string &text)
        {
            std::vector<Token> tokens;
            std::size_t i = 0;
            while (i < text.size())
            {
                const char c = text[i];
                const std::size_t start = i;
                if (isSpace(c))
                {
                    ++i;
                    continue;
                }
                if (isDigit(c) || (c == '.' && i + 1 < text.size() && isDigit(text[i + 1])))
                {
                    i = scanNumber(text, start);
                    double value = 0.0;
                    if (std::from_chars(text.data() + start, text.data() + i, value).ec != std::errc())
                        throw ExpressionError(start, "number out of range");
                    tokens.push_back({TokenType::Number, start, text.substr(start, i - start), value});
                    continue;
                }
                if (isIdentifierStart(c))
                {
                    while (i < text.size() && isIdentifierChar(text[i]))
                        ++i;
                    tokens.push_back({TokenType::Identifier, start, text.substr(start, i - start), 0.0});
                    continue;
                }
                TokenType type = TokenType::End;
                switch (c)
                {
                    case '+': type = TokenType::Plus; break;
                    case '-': type = TokenType::Minus; break;
                    case '*': type = TokenType::Star; break;
                    case '/': type = TokenType::Slash; break;
                    case '^': type = TokenType::Caret; break;
                    case '(': type = TokenType::LeftParenthesis; break;
                    case ')': type = TokenType::RightParenthesis; break;
                    case ',': type = TokenType::Comma; break;
                    case '=': type = TokenType::Equals; break;
                    default:
                    {
                        const auto byte = static_cast<unsigned char>(c);
                        if (byte > 0x20 && byte < 0x7f)
                            throw ExpressionError(start, std::string("unexpected character '") + c + "'");
                        char code[8];
                        std::snprintf(code, sizeof(code), "0x%02x", static_cast<unsigned>(byte));
                        throw ExpressionError(start, std::string("unexpected character (byte ") + code + ")");
                    }
                }
                tokens.push_back({type, start, std::string(1, c), 0.0});
                ++i;
            }
            tokens.push_back({TokenType::End, text.size(), std::string(), 0.0});
            return tokens;
        }

        /** \brief Recursive-descent parser over the token list of one text. */
        class Parser
        {
        public:
            Parser(const std::string &text, const SymbolResolver &resolve)
              : tokens_(tokenize(text)), resolve_(resolve)
            {
            }

            Expression parse(bool equation)
            {
                if (equation)
                {
                    const auto isEquals = [](const Token &t) { return t.type == TokenType::Equals; };
                    const auto first = std::find_if(tokens_.begin(), tokens_.end(), isEquals);
                    const auto second = first == tokens_.end() ? first : std::find_if(first + 1, tokens_.end(), isEquals);
                    if (second != tokens_.end())
                        fail(*second, "more than one '=' in an equation");
                }
                Expression result = parseSum();
                if (equation && accept(TokenType::Equals))
                    result = result - parseSum();
                const Token &t = peek();
                if (t.type == TokenType::RightParenthesis)
                    fail(t, "unbalanced parenthesis: unexpected ')'");
                if (t.type == TokenType::Equals)
                    fail(t, "'=' is only allowed in an equation");
                if (t.type != TokenType::End)
                    fail(t, operatorExpected(t, false));
                return result;
            }

        private:
            /** \brief Counts one level of recursion for its lifetime. */
            class DepthGuard
            {
            public:
                explicit DepthGuard(Parser &parser) : depth_(parser.depth_)
                {
                    if (++depth_ > maxDepth)
                        parser.fail(parser.peek(), "expression is nested too deeply");
                }
                ~DepthGuard()
                {
                    --depth_;
                }
                DepthGuard(const DepthGuard &) = delete;
                DepthGuard &operator=(const DepthGuard &) = delete;

            private:
                int &depth_;
            };

            const Token &peek() const
            {
                return tokens_[pos_];
            }

            const Token &previous() const
            {
                return tokens_[pos_ - 1];
            }

            /** \brief Consumes the current token; never moves past End. */
            const Token &advance()
            {
                const Token &t = tokens_[pos_];
                if (t.type != TokenType::End)
                    ++pos_;
                return t;
            }

            bool accept(TokenType type)
            {
                if (peek().type != type)
                    return false;
                advance();
                return true;
            }

            [[noreturn]] void fail(const Token &t, const std::string &message) const
            {
                throw ExpressionError(t.column, message);
            }

            static std::string describe(const Token &t)
            {
                return t.type == TokenType::End ? "the end of the text" : "'" + t.text + "'";
            }

            static std::string operatorExpected(const Token &t, bool insideParentheses)
            {
                const bool operand = t.type == TokenType::Number || t.type == TokenType::Identifier ||
                                     t.type == TokenType::LeftParenthesis;
                return std::string("expected an operator") + (insideParentheses ? " or ')'" : "") + " before " +
                       describe(t) + (operand ? " (implicit multiplication is not allowed)" : "");
            }

            [[noreturn]] void expectedExpression() const
            {
                const Token &t = peek();
                if (pos_ > 0)
                    fail(t, "expected an expression after '" + previous().text + "'");
                fail(t, t.type == TokenType::End ? "empty expression" : "expected an expression before " + describe(t));
            }

            /** \brief Consumes the ')' matching \e open; false if another token (not End) follows. */
            bool closeParenthesis(const Token &open)
            {
                if (accept(TokenType::RightParenthesis))
                    return true;
                if (peek().type == TokenType::End)
                    fail(peek(), "unbalanced parenthesis: expected ')' to close the '(' that is character " +
                                     std::to_string(open.column + 1) + " of the expression");
                return false;
            }

            Expression parseSum()
            {
                Expression result = parseProduct();
                while (peek().type == TokenType::Plus || peek().type == TokenType::Minus)
                {
                    const bool plus = advance().type == TokenType::Plus;
                    const Expression rhs = parseProduct();
                    result = plus ? result + rhs : result - rhs;
                }
                return result;
            }

            Expression parseProduct()
            {
                Expression result = parseUnary();
                while (peek().type == TokenType::Star || peek().type == TokenType::Slash)
                {
                    const bool times = advance().type == TokenType::Star;
                    const Expression rhs = parseUnary();
                    result = times ? result * rhs : result / rhs;
                }
                return result;
            }

            Expression parseUnary()
            {
                const DepthGuard guard(*this);
                if (accept(TokenType::Plus))
                    return parseUnary();
                if (accept(TokenType::Minus))
                    return -parseUnary();
                const Expression base = parsePrimary();
                return accept(TokenType::Caret) ? pow(base, static_cast<int>(parseExponent())) : base;
            }

            /** \brief Integer exponent: [+-] (digits | '(' exponent ')') ['^' exponent]. */
            long long parseExponent()
            {
                const DepthGuard guard(*this);
                if (accept(TokenType::Plus))
                    return parseExponent();
                if (accept(TokenType::Minus))
                    return -parseExponent();
                const long long base = parseExponentAtom();
                if (!accept(TokenType::Caret))
                    return base;
                const Token &caret = previous();
                return integerPower(base, parseExponent(), caret);
            }

            long long parseExponentAtom()
            {
                const Token &t = peek();
                if (t.type == TokenType::Number && std::all_of(t.text.begin(), t.text.end(), isDigit))
                {
                    int value = 0;
                    if (std::from_chars(t.text.data(), t.text.data() + t.text.size(), value).ec != std::errc())
                        fail(t, "exponent out of range");
                    advance();
                    return value;
                }
                if (t.type == TokenType::LeftParenthesis)
                {
                    const Token &open = advance();
                    const long long value = parseExponent();
                    if (!closeParenthesis(open))
                        fail(peek(), "exponent must be an integer");
                    return value;
                }
                if (t.type == TokenType::End)
                    fail(t, "expected an integer exponent after '" + previous().text + "'");
                fail(t, "exponent must be an integer");
            }

            /** \brief base^exponent for integers, failing at \e caret unless it is an int. */
            long long integerPower(long long base, long long exponent, const Token &caret) const
            {
                if (base == 1 || base == -1)
                    return base == -1 && exponent % 2 != 0 ? -1 : 1;
                if (exponent < 0)
                    fail(caret, "exponent must be an integer");
                if (base == 0)
                    return exponent == 0 ? 1 : 0;
                long long result = 1;
                for (long long k = 0; k < exponent; ++k)
                {
                    result *= base;
                    if (result > INT_MAX || result < -INT_MAX)
                        fail(caret, "exponent out of range");
                }
                return result;
            }

            Expression parsePrimary()
            {
                const Token &t = peek();
                if (t.type == TokenType::Number)
                    return advance().value;
                if (t.type == TokenType::LeftParenthesis)
                {
                    const Token &open = advance();
                    const Expression inner = parseSum();
                    if (!closeParenthesis(open))
                        fail(peek(), operatorExpected(peek(), true));
                    return inner;
                }
                if (t.type != TokenType::Identifier)
                    expectedExpression();

                advance();
                const std::string &name = t.text;
                const bool function = name == "sin" || name == "cos" || name == "sqrt";
                if (peek().type == TokenType::LeftParenthesis)
                {
                    if (!function)
                        fail(t, "unknown function '" + name + "'");
                    const Token &open = advance();
                    const Expression argument = parseSum();
                    if (peek().type == TokenType::Comma)
                        fail(peek(), "'" + name + "' takes exactly one argument");
                    if (!closeParenthesis(open))
                        fail(peek(), operatorExpected(peek(), true));
                    return name == "sin" ? sin(argument) : name == "cos" ? cos(argument) : sqrt(argument);
                }
                if (function)
                    fail(peek(), "expected '(' after '" + name + "'");
                if (name == "pi")
                    return pi;
                if (resolve_)
                {
                    if (std::optional<Expression> symbol = resolve_(name))
                        return *symbol;
                }
                fail(t, "unknown symbol '" + name + "'");
            }

            std::vector<Token> tokens_;
            const SymbolResolver &resolve_;
            std::size_t pos_{0};
            int depth_{0};
        };
    }  // namespace

    Expression parseExpression(const std::string &text, const SymbolResolver &resolve)
    {
        return Parser(text, resolve).parse(false);
    }

    Expression parseEquation(const std::string &text, const SymbolResolver &resolve)
    {
        return Parser(text, resolve).parse(true);
    }
}  // namespace singularis::solver
