#include "singularis/planners/PlanningProblem.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "singularis/mechanisms/Geometry.h"
#include "singularis/mechanisms/InputError.h"
#include "singularis/mechanisms/Kinematics.h"
#include "singularis/mechanisms/YamlReader.h"
#include "singularis/state_spaces/SingularityFreeConstraint.h"

namespace singularis::planners
{
    namespace
    {
        std::map<std::string, double> coordinates(const mechanisms::YamlReader &in, const YAML::Node &node,
                                                  const mechanisms::Formulation &f, const std::string &what)
        {
            in.map(node, "'" + what + "' (named coordinate: value)");
            std::map<std::string, double> values;
            for (const auto &kv : node)
            {
                const std::string name = in.string(kv.first, "a coordinate name");
                if (f.coordinateIndex(name) < 0)
                    in.fail(kv.first, "'" + what + "' names '" + name + "', which is not a named coordinate of this mechanism");
                if (values.count(name))
                    in.fail(kv.first, "'" + name + "' is given twice in '" + what + "'");
                values[name] = in.number(kv.second, "the value of '" + name + "' in '" + what + "'");
            }
            return values;
        }

        /** Newton completion of a query configuration; fails at `node` when it does not converge. */
        Eigen::VectorXd complete(const mechanisms::YamlReader &in, const YAML::Node &node, const PlanningProblem &p,
                                 const std::map<std::string, double> &given, const std::map<std::string, double> &seed,
                                 const std::string &what, int mobility)
        {
            std::map<std::string, double> fixed = given;
            for (const auto &[name, value] : p.fixed)
            {
                if (given.count(name) && std::abs(given.at(name) - value) > 1e-12 * std::max(1.0, std::abs(value)))
                {
                    std::ostringstream message;
                    message << "'" << name << "' is " << given.at(name) << " in '" << what << "' but " << value << " in 'fixed'";
                    in.fail(node, message.str());
                }
                fixed[name] = value;  // a value repeated from 'fixed' is the same constraint
            }
            mechanisms::Configuration c;
            try
            {
                c = mechanisms::solveConfiguration(*p.file.formulation, fixed, seed);
            }
            catch (const std::invalid_argument &e)
            {
                in.fail(node, std::string(e.what()));
            }
            if (!c.converged)
            {
                std::ostringstream message;
                message << "the " << what << " configuration could not be completed by Newton (residual " << c.residual
                        << "): ";
                if (static_cast<int>(fixed.size()) > mobility)
                    message << fixed.size() << " coordinates are given for " << mobility
                            << " degree(s) of freedom, and they must agree to Newton's tolerance: give " << mobility
                            << " of them";
                else
                    message << "give other coordinates or a '" << what << "_seed' closer to it";
                in.fail(node, message.str());
            }
            // The query must lie in the variable box, part of the domain D (Sect. 5.2).
            const auto &variables = p.file.formulation->system().variables();
            for (std::size_t i = 0; i < variables.size(); ++i)
            {
                const solver::Interval &range = variables[i].range;
                const double slack = 1e-9 * std::max(1.0, range.width());
                if (!(c.q[static_cast<Eigen::Index>(i)] >= range.lo - slack && c.q[static_cast<Eigen::Index>(i)] <= range.hi + slack))
                {
                    std::ostringstream message;
                    message << "the " << what << " configuration has " << variables[i].name << " = "
                            << c.q[static_cast<Eigen::Index>(i)] << ", outside its range [" << range.lo << ", " << range.hi
                            << "]";
                    in.fail(node, message.str());
                }
            }
            return c.q;
        }
    }

    std::vector<solver::Expression> fixedEquations(const PlanningProblem &problem)
    {
        return problem.file.formulation->fixingEquations(problem.fixed);
    }

    PlanningProblem loadPlanningProblem(const std::string &path, const QueryOverrides &overrides)
    {
        PlanningProblem p;
        p.file = mechanisms::loadMechanismFile(path);
        // M must be {F = 0} with F_x of full rank, for the atlas (5.8) and OMPL's constrained spaces.
        p.mobility = mechanisms::checkMobility(p.file);
        mechanisms::requireIndependentEquations(p.file, p.mobility, "the planners");
        const mechanisms::Formulation &f = *p.file.formulation;
        mechanisms::YamlReader in(path);
        in.readConstants(p.file.root["constants"]);
        const YAML::Node root = p.file.root;
        const YAML::Node planning = in.require(root, "planning", "a planning problem");
        in.map(planning, "'planning'");
        in.checkKeys(planning,
                     {"start", "goal", "start_seed", "goal_seed", "fixed", "avoid", "b_max", "planner", "time_limit", "r",
                      "epsilon", "alpha", "delta", "max_charts", "full_atlas", "collision_penalty", "space", "parameters", "plot",
                      "simplify_equations"},
                     "'planning'");

        const YAML::Node startNode = in.require(planning, "start", "'planning'");
        const YAML::Node goalNode = in.require(planning, "goal", "'planning'");
        p.start = coordinates(in, startNode, f, "start");
        p.goal = coordinates(in, goalNode, f, "goal");
        for (const auto &[list, target] : {std::make_pair(&overrides.start, &p.start), std::make_pair(&overrides.goal, &p.goal)})
            for (const CoordinateOverride &o : *list)
            {
                if (f.coordinateIndex(o.name) < 0)
                    throw mechanisms::InputError(o.file, o.line, o.column,
                                                 "'" + o.name + "' is not a named coordinate of " + path);
                (*target)[o.name] = o.value;
            }
        if (const YAML::Node n = planning["fixed"])
            p.fixed = coordinates(in, n, f, "fixed");
        const std::map<std::string, double> startSeed =
            planning["start_seed"] ? coordinates(in, planning["start_seed"], f, "start_seed") : p.file.seed;
        const std::map<std::string, double> goalSeed =
            planning["goal_seed"] ? coordinates(in, planning["goal_seed"], f, "goal_seed") : p.file.seed;

        const YAML::Node avoidNode = planning["avoid"];
        const std::string avoid = avoidNode ? in.string(avoidNode, "'avoid'") : "forward";
        if (avoid != "none")
        {
            p.avoid = state_spaces::parseAvoid(avoid);
            if (!p.avoid)
                in.fail(avoidNode, "unknown value '" + avoid + "' of 'avoid' (expected forward, inverse, both or none)");
            if ((*p.avoid != state_spaces::Avoid::Inverse && !f.hasInputs()) ||
                (*p.avoid != state_spaces::Avoid::Forward && !f.hasOutputs()))
                in.fail(avoidNode ? avoidNode : planning, "avoiding " + avoid + " singularities needs " +
                                                              (f.hasInputs() ? "outputs" : "inputs") + " in the mechanism");
            p.bMax = readPositive(in, in.require(planning, "b_max", "'planning' with avoidance"), "'b_max'");
        }
        else if (planning["b_max"])
            in.fail(planning["b_max"], "'b_max' needs avoidance ('avoid: none' plans on C)");

        readPlannerSettings(in, planning, p);
        if (const YAML::Node n = planning["simplify_equations"])
            p.simplifyEquations = in.boolean(n, "'simplify_equations'");
        if (const YAML::Node n = planning["collision_penalty"])
        {
            in.map(n, "'collision_penalty' ({weight: w, clearance: d0})");
            in.checkKeys(n, {"weight", "clearance"}, "'collision_penalty'");
            p.clearancePenalty = ClearancePenalty{readPositive(in, in.require(n, "weight", "'collision_penalty'"), "'weight'"),
                                                  readPositive(in, in.require(n, "clearance", "'collision_penalty'"), "'clearance'")};
            if (mechanisms::loadGeometry(p.file).empty())
                in.fail(n, "'collision_penalty' needs link 'geometry' or 'world: obstacles' in a joint-form mechanism");
        }
        if (const YAML::Node n = planning["plot"])
            p.plot = readPlot(in, n, "named coordinate", [&f](const std::string &name) { return f.coordinateIndex(name) >= 0; },
                              "a named coordinate of this mechanism");

        // An error of a start or goal that a benchmark config overrides is told at the override
        // (the first of them), with the place in this file.
        const auto atOverride = [&path](const std::vector<CoordinateOverride> &list, const mechanisms::InputError &e) {
            if (list.empty() || e.file() != path)
                throw;
            std::string given;
            for (const CoordinateOverride &o : list)
                given += (given.empty() ? "" : ", ") + o.name;
            throw mechanisms::InputError(list.front().file, list.front().line, list.front().column,
                                         e.message() + " (with " + given + " given here; at " + path + ":" +
                                             std::to_string(e.line()) + ":" + std::to_string(e.column()) + ")");
        };
        try
        {
            p.startConfiguration = complete(in, startNode, p, p.start, startSeed, "start", p.mobility.mobility);
        }
        catch (const mechanisms::InputError &e)
        {
            atOverride(overrides.start, e);
        }
        try
        {
            p.goalConfiguration = complete(in, goalNode, p, p.goal, goalSeed, "goal", p.mobility.mobility);
        }
        catch (const mechanisms::InputError &e)
        {
            atOverride(overrides.goal, e);
        }
        if (p.avoid)
        {
            // The query must lie in D: b_max > |b(q_s)|, |b(q_g)| (Sect. 5.2).
            const state_spaces::SingularityFreeConstraint probe(p.file.formulation, p.bMax, *p.avoid, fixedEquations(p));
            for (const auto &[node, q, what] : {std::make_tuple(startNode, p.startConfiguration, "start"),
                                                std::make_tuple(goalNode, p.goalConfiguration, "goal")})
            {
                const double b = 1.0 / probe.determinant(q);
                if (!(std::abs(b) <= p.bMax))
                {
                    std::ostringstream message;
                    message << "the " << what << " configuration has |b| = 1/|det| = " << std::abs(b) << " > b_max = "
                            << p.bMax << ": it is "
                            << (std::isfinite(b) ? "too close to a singularity; raise 'b_max'" : "singular");
                    try
                    {
                        in.fail(node, message.str());
                    }
                    catch (const mechanisms::InputError &e)
                    {
                        atOverride(std::string(what) == "start" ? overrides.start : overrides.goal, e);
                    }
                }
            }
        }
        return p;
    }
}
