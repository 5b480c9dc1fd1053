#pragma once

#include <map>
#include <memory>
#include <string>

#include <yaml-cpp/yaml.h>

#include "singularis/mechanisms/Formulation.h"
#include "singularis/mechanisms/Kinematics.h"

namespace singularis::mechanisms
{
    /** A mechanism file (docs/yaml-format.md) read and formulated. */
    struct MechanismFile
    {
        std::string path;
        std::string name;
        std::string description;
        std::map<std::string, double> seed;        ///< `seed:` named coordinates (may be empty)
        std::map<std::string, double> constants;   ///< `constants:`, also for the CLI's name=value options
        std::shared_ptr<Formulation> formulation;  ///< Φ and L, equation or joint form
        YAML::Node root;                           ///< the whole document, for task sections
        int mobilityLine = 0;                      ///< where a mobility problem is reported
        int mobilityColumn = 0;
    };

    /** Reads, validates and formulates a mechanism file. Throws InputError (FILE:LINE:COLUMN: what
        was expected) on any bad input: malformed YAML, unknown keys, joint types or links, links
        not connected to the ground, wrong vector sizes, non-finite numbers, zero axes, empty ranges,
        unknown symbols or syntax errors in expressions. */
    MechanismFile loadMechanismFile(const std::string &path);

    /** Runs the mobility check (analyseMobility) from the file's seed and throws InputError when
        the mechanism is not non-redundant (n = dim C = number of inputs = number of outputs). */
    MobilityReport checkMobility(const MechanismFile &file);

    /** Throws InputError when Φ's equations are not independent at the assembly of `report`
        (an overconstrained linkage such as a spherical four-bar in spatial joints): the
        planners' manifolds and the singularity solver need a Jacobian of full row rank.
        `who` names what needs it. */
    void requireIndependentEquations(const MechanismFile &file, const MobilityReport &report, const std::string &who);

    /** Parses `name=value,name=value` (values may be expressions of `pi` and of `constants`, a
        file's); throws std::invalid_argument with what was expected. */
    std::map<std::string, double> parseAssignments(const std::string &text,
                                                   const std::map<std::string, double> &constants = {});
}
