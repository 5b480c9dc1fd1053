#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "singularis/solver/Expression.h"
#include "singularis/solver/Interval.h"

namespace singularis::mechanisms
{
    /** "a, b, c". */
    std::string joinNames(const std::vector<std::string> &items);

    /** The YAML document at `path`; throws InputError "cannot read the file" (line 0) or
        "malformed YAML: ..." at the parser's line and column. */
    YAML::Node loadYamlFile(const std::string &path);

    /** Validating reader of one YAML document: every error it throws is an InputError naming
        file:line:column and what was expected. Scalars that stand for numbers may be literals or
        expressions of the file's `constants` and `pi`. Task sections of a mechanism file (planning,
        geometry, ...) read their keys with it too. */
    class YamlReader
    {
    public:
        explicit YamlReader(std::string file);

        [[noreturn]] void fail(const YAML::Node &node, const std::string &message, int columnOffset = 0) const;

        /** Rejects keys not in `allowed` and keys given twice. */
        void checkKeys(const YAML::Node &map, const std::vector<std::string> &allowed, const std::string &what) const;
        YAML::Node require(const YAML::Node &map, const std::string &key, const std::string &what) const;
        const YAML::Node &map(const YAML::Node &node, const std::string &what) const;
        const YAML::Node &sequence(const YAML::Node &node, const std::string &what) const;
        std::string string(const YAML::Node &node, const std::string &what) const;
        /** A name: letters, digits and '_', starting with a letter or '_'; not pi, sin, cos, sqrt
            (generated names such as `J.t` contain a dot, so they never clash with a user's). */
        std::string identifier(const YAML::Node &node, const std::string &what) const;
        bool boolean(const YAML::Node &node, const std::string &what) const;
        /** The node is YAML's positive infinity (.inf or +.inf, spelt .inf, .Inf or .INF), which
            number() rejects: for limits that may be left open. */
        bool positiveInfinity(const YAML::Node &node) const;
        /** A finite number: a literal or an expression of the constants and pi. */
        double number(const YAML::Node &node, const std::string &what) const;
        /** A positive integer. */
        long integer(const YAML::Node &node, const std::string &what) const;
        /** Parses an expression (or an equation "lhs = rhs") of the constants and the given variables. */
        solver::Expression expression(const YAML::Node &node, const std::string &text,
                                      const std::map<std::string, int> &variables, const std::string &what,
                                      bool equation = false) const;
        /** A list of `size` numbers (the rest of the 3-vector is zero). */
        Eigen::Vector3d vector(const YAML::Node &node, int size, const std::string &what) const;
        /** A non-zero vector, normalised. */
        Eigen::Vector3d axis(const YAML::Node &node, int size, const std::string &what) const;
        /** [lo, hi] with lo < hi. */
        solver::Interval range(const YAML::Node &node, const std::string &what) const;

        /** Reads a `constants:` map (each may use the constants before it; using a later one is an
            error that says so). */
        void readConstants(const YAML::Node &node);
        const std::map<std::string, double> &constants() const
        {
            return constants_;
        }
        const std::string &file() const
        {
            return file_;
        }

    private:
        std::string file_;
        std::map<std::string, double> constants_;
        /** The empty values (and their keys) of the maps checkKeys has seen: errors about them
            point at the key. */
        mutable std::vector<std::pair<YAML::Node, YAML::Node>> emptyValues_;
        /** While readConstants runs: the constants below the one being read, by name. */
        std::map<std::string, YAML::Node> laterConstants_;
    };
}
