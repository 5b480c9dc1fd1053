#pragma once

#include "singularis/solver/Expression.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

namespace singularis::solver
{
    /** \brief Thrown on a syntax error or unknown symbol; what() is the message alone and
        column() the 0-based offset of the offending token in the parsed text (the text
        length when the text ended too early). */
    class ExpressionError : public std::runtime_error
    {
    public:
        ExpressionError(std::size_t column, const std::string &message);

        std::size_t column() const;

    private:
        std::size_t column_;
    };

    /** \brief Resolves names: returns an Expression for a known symbol or std::nullopt.
        An empty resolver knows no symbol. */
    using SymbolResolver = std::function<std::optional<Expression>(const std::string &name)>;

    /** \brief Parses \e text into an Expression.

        Grammar: numbers (123, 1.5, .5, 1e-3, 2.5E+4; must be finite), identifiers
        [A-Za-z_][A-Za-z0-9_.]* resolved by \e resolve, the built-in constant `pi` (never passed
        to \e resolve), binary + - * /, unary + -, `^` with an integer exponent (digits, optionally
        signed, parenthesized, or itself a right-associative integer power), and the one-argument
        functions sin, cos, sqrt. `^` binds tighter than unary minus (-x^2 = -(x^2)). Implicit
        multiplication is not allowed. Throws ExpressionError. */
    Expression parseExpression(const std::string &text, const SymbolResolver &resolve);

    /** \brief Parses "lhs = rhs" into lhs - rhs, or "expr" into expr. At most one '='. */
    Expression parseEquation(const std::string &text, const SymbolResolver &resolve);
}  // namespace singularis::solver

