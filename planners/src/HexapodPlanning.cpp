#include "singularis/planners/HexapodPlanning.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include <Eigen/QR>
#include <ompl/base/ConstrainedSpaceInformation.h>

#include "singularis/mechanisms/InputError.h"
#include "singularis/mechanisms/WrenchFeasibility.h"
#include "singularis/mechanisms/YamlReader.h"
#include "singularis/planners/HexapodCosts.h"

namespace singularis::planners
{
    namespace
    {
        const std::vector<std::string> kPoseNames(mechanisms::kPoseCoordinateNames.begin(),
                                                  mechanisms::kPoseCoordinateNames.end());

        /** name → value of a start, goal or seed map, names among `names`. */
        std::map<int, double> values(const mechanisms::YamlReader &in, const YAML::Node &node,
                                     const std::vector<std::string> &names, const std::string &what)
        {
            in.map(node, "'" + what + "' (coordinate: value)");
            std::map<int, double> out;
            for (const auto &kv : node)
            {
                const std::string name = in.string(kv.first, "a coordinate name");
                const auto it = std::find(names.begin(), names.end(), name);
                if (it == names.end())
                    in.fail(kv.first, "'" + what + "' names '" + name + "', which is not one of " + mechanisms::joinNames(names));
                if (out.count(static_cast<int>(it - names.begin())))
                    in.fail(kv.first, "'" + name + "' is given twice in '" + what + "'");
                out[static_cast<int>(it - names.begin())] = in.number(kv.second, "the value of '" + name + "'");
            }
            return out;
        }

        /** The rank at u = (pose, ω) of the Jacobian of the pose constraints (6.14)–(6.15). */
        int poseConstraintRank(const HexapodPlanningProblem &p, const Eigen::VectorXd &u)
        {
            const int n = static_cast<int>(u.size());
            const int m = static_cast<int>(p.pose.fixed.size() + p.pose.equations.size());
            Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
            int r = 0;
            for (const auto &fixed : p.pose.fixed)
                J(r++, fixed.first) = 1.0;
            for (const solver::Expression &e : p.pose.equations)
            {
                for (int c = 0; c < n; ++c)
                    J(r, c) = e.derivative(c).evaluate(u.data());
                ++r;
            }
            return m == 0 ? 0 : static_cast<int>(Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(J).rank());
        }

        /** The pose constraints (6.14)–(6.15) must be independent at u (the start, the goal or
            the centre of D, named by `what`): M's dimension is 6 + k less their number. Fails at
            `where` (the pose equations, else 'fixed') otherwise. */
        void requireIndependentPoseConstraints(const mechanisms::YamlReader &in, const YAML::Node &where,
                                               const HexapodPlanningProblem &p, const Eigen::VectorXd &u,
                                               const std::string &what)
        {
            const int m = static_cast<int>(p.pose.fixed.size() + p.pose.equations.size());
            const int rank = poseConstraintRank(p, u);
            if (rank < m)
                in.fail(where, "the pose constraints ('fixed' and 'pose_equations') are not independent: " +
                                   std::to_string(m) + " equations of rank " + std::to_string(rank) +
                                   " at the " + what + ": some repeat or contradict others; remove them");
        }

        /** Newton on (6.14), (6.15) and the given coordinates for u = (pose, ω), from `seed`; the
            pose constraints must be independent there (checked at `constraints`). */
        Eigen::VectorXd completePose(const mechanisms::YamlReader &in, const YAML::Node &node, const YAML::Node &constraints,
                                     const HexapodPlanningProblem &p, const std::map<int, double> &given,
                                     Eigen::VectorXd u, const std::string &what)
        {
            const int n = static_cast<int>(u.size());
            std::vector<solver::Expression> rows;
            for (const auto &[index, value] : p.pose.fixed)
            {
                if (given.count(index))
                    in.fail(node, "'" + kPoseNames[index] + "' is both in '" + what + "' and in 'fixed'");
                rows.push_back(solver::Expression::variable(index) - value);
            }
            rows.insert(rows.end(), p.pose.equations.begin(), p.pose.equations.end());
            for (const auto &[index, value] : given)
                rows.push_back(solver::Expression::variable(index) - value);
            const int m = static_cast<int>(rows.size());
            if (m < n)
                in.fail(node, "the " + what + " does not determine the pose: give " + std::to_string(n - m) +
                                  " more of " + mechanisms::joinNames(p.coordinateNames()));
            const Eigen::VectorXd seed = u;
            Eigen::VectorXd F(m);
            Eigen::MatrixXd J(m, n);
            for (int iteration = 0; iteration < 50; ++iteration)
            {
                for (int r = 0; r < m; ++r)
                {
                    F[r] = rows[r].evaluate(u.data());
                    for (int c = 0; c < n; ++c)
                        J(r, c) = rows[r].derivative(c).evaluate(u.data());
                }
                const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
                if (F.lpNorm<Eigen::Infinity>() < 1e-12)
                {
                    if (qr.rank() < n)
                        break;
                    requireIndependentPoseConstraints(in, constraints, p, u, what);
                    return u;
                }
                u -= qr.solve(F);
                if (!u.allFinite())
                    break;
            }
            if (u.allFinite())
                requireIndependentPoseConstraints(in, constraints, p, u, what);
            for (std::size_t k = 0; k < p.pose.equations.size(); ++k)
                if (!std::isfinite(p.pose.equations[k].evaluate(seed.data())))
                    in.fail(constraints.IsSequence() && constraints.size() == p.pose.equations.size() ? constraints[k]
                                                                                                      : constraints,
                            "pose equation " + std::to_string(k + 1) + " is not finite at the " + what +
                                "'s seed (a division by zero, or the square root of a negative number?)");
            in.fail(node, "the " + what + " pose could not be completed from the pose constraints by Newton: give other "
                          "coordinates or a '" + what + "_seed' closer to it");
        }

        /** OMPL 1.5 also passes the delta of its constrained spaces to
            setStateValidityCheckingResolution(), a fraction of the extent that must stay below 1:
            lengths in mm need the cap (the atlas planners refine with their own delta). */
        constexpr double kOmplDeltaCap = 0.5;

        /** The name of variable i of the formulation (6.13) (WrenchFeasibleConstraint's blocks). */
        std::string variableName(int i, const HexapodPlanningProblem &p)
        {
            using C = state_spaces::WrenchFeasibleConstraint;
            if (i < C::kDvec)
                return "the pose coordinate " + kPoseNames[i];
            if (i >= C::kOmega)
                return "the pose parameter " + p.pose.parameterNames[static_cast<std::size_t>(i - C::kOmega)];
            const std::pair<int, const char *> blocks[] = {{C::kT, "the slack t_i of (6.12), leg "},
                                                           {C::kS, "the slack s_i of (6.11), leg "},
                                                           {C::kV, "the vector v_i of (6.5), leg "},
                                                           {C::kF0, "the force f0_i of (6.4), leg "},
                                                           {C::kG, "the slack g_i of (6.10), leg "},
                                                           {C::kD, "the length d_i of (6.2), leg "},
                                                           {C::kDvec, "the leg vector dvec_i of (6.1), leg "}};
            for (const auto &[start, name] : blocks)
                if (i >= start)
                {
                    const int width = start == C::kV ? 6 : start == C::kDvec ? 3 : 1;
                    return name + std::to_string((i - start) / width + 1);
                }
            return "variable " + std::to_string(i);
        }

        /** OMPL's constrained spaces take the delta of their walks as a fraction of the ambient
            extent too (ConstrainedStateSpace::setDelta), which must exceed machine precision:
            a margin far below its limits (the slacks of (6.10)–(6.12) range up to the inverse of
            the margins) or a huge range would make OMPL throw a message that names no key. The
            widest variable range is reported at the key that sets it. */
        void checkAmbientExtent(const mechanisms::YamlReader &in, const YAML::Node &planning,
                                const state_spaces::WrenchFeasibleConstraint &probe, const HexapodPlanningProblem &p)
        {
            using C = state_spaces::WrenchFeasibleConstraint;
            const auto space = probe.createAmbientSpace();
            const double extent = space->getMaximumExtent(), delta = std::min(p.delta, kOmplDeltaCap);
            if (delta / extent > 1e-12)
                return;
            const ompl::base::RealVectorBounds &bounds = space->getBounds();
            int widest = 0;
            for (int i = 1; i < static_cast<int>(bounds.low.size()); ++i)
                if (bounds.high[i] - bounds.low[i] > bounds.high[widest] - bounds.low[widest])
                    widest = i;
            std::string key, advice = "the hexapod's limits are too far apart in scale";
            if (widest < C::kDvec)
                key = "domain", advice = "give a narrower 'domain'";
            else if (widest >= C::kG && widest < C::kF0)
                key = "length_margin", advice = "give a larger 'length_margin'";
            else if (widest >= C::kS && widest < C::kOmega)
                key = "force_margin", advice = "give a larger 'force_margin'";
            else if (widest >= C::kOmega)
                key = "pose_parameters", advice = "give narrower 'pose_parameters'";
            std::ostringstream message;
            message << variableName(widest, p) << " ranges over "
                    << bounds.high[widest] - bounds.low[widest] << ": the ambient space would span " << extent
                    << ", over 1e12 times the planners' step delta (" << delta << "); " << advice;
            in.fail(!key.empty() && planning[key] ? planning[key] : planning, message.str());
        }
    }

    HexapodPlanningProblem::HexapodPlanningProblem()
    {
        radius = 10.0;
        epsilon = 5.0;
        delta = 5.0;
    }

    std::vector<std::string> HexapodPlanningProblem::coordinateNames() const
    {
        std::vector<std::string> names = kPoseNames;
        names.insert(names.end(), pose.parameterNames.begin(), pose.parameterNames.end());
        return names;
    }

    HexapodPlanningProblem loadHexapodPlanningProblem(const std::string &path)
    {
        return loadHexapodPlanningProblem(mechanisms::loadHexapodFile(path));
    }

    HexapodPlanningProblem loadHexapodPlanningProblem(mechanisms::HexapodFile file)
    {
        HexapodPlanningProblem p;
        p.file = std::move(file);
        const std::string &path = p.file.path;
        const mechanisms::Hexapod &h = p.file.hexapod;
        mechanisms::YamlReader in(path);
        in.readConstants(p.file.root["constants"]);
        const YAML::Node planning = in.require(p.file.root, "planning", "a planning problem");
        in.map(planning, "'planning'");
        in.checkKeys(planning,
                     {"start", "goal", "start_seed", "goal_seed", "fixed", "pose_parameters", "pose_equations", "domain",
                      "length_margin", "force_margin", "cost", "planner", "time_limit", "r", "epsilon", "alpha", "delta",
                      "max_charts", "full_atlas", "space", "parameters", "plot"},
                     "'planning' of a hexapod");

        // The domain: pose ranges (default: the reach of the legs, φ ∈ [0, π] as in Sect. 6.4.1).
        double reach = 0.0;
        for (int i = 0; i < 6; ++i)
            reach = std::max(reach, h.lengthLimits[i].hi + h.platform[i].norm());
        for (int c = 0; c < 3; ++c)
        {
            double lo = h.base[0][c], hi = h.base[0][c];
            for (int i = 1; i < 6; ++i)
            {
                lo = std::min(lo, h.base[i][c]);
                hi = std::max(hi, h.base[i][c]);
            }
            p.domain.pose[c] = {lo - reach, hi + reach};
        }
        p.domain.pose[3] = {0.0, M_PI};
        p.domain.pose[4] = {-M_PI, M_PI};
        p.domain.pose[5] = {-M_PI, M_PI};
        if (const YAML::Node n = planning["domain"])
        {
            in.map(n, "'domain' (pose coordinate: [lo, hi])");
            in.checkKeys(n, kPoseNames, "'domain'");
            for (int c = 0; c < 6; ++c)
                if (n[kPoseNames[c]])
                    p.domain.pose[c] = in.range(n[kPoseNames[c]], "the range of '" + kPoseNames[c] + "'");
        }
        double shortest = 1e300, narrowest = 1e300;
        for (int i = 0; i < 6; ++i)
        {
            shortest = std::min(shortest, h.lengthLimits[i].width());
            narrowest = std::min(narrowest, h.forceLimits[i].width());
        }
        p.domain.lengthMargin = 0.01 * shortest;
        p.domain.forceMargin = 0.01 * narrowest;
        if (const YAML::Node n = planning["length_margin"])
        {
            p.domain.lengthMargin = readPositive(in, n, "'length_margin'");
            if (!(2.0 * p.domain.lengthMargin < shortest))
                in.fail(n, "expected 'length_margin' below half the narrowest length range");
        }
        if (const YAML::Node n = planning["force_margin"])
        {
            p.domain.forceMargin = readPositive(in, n, "'force_margin'");
            if (!(2.0 * p.domain.forceMargin < narrowest))
                in.fail(n, "expected 'force_margin' below half the narrowest force range");
        }

        // (6.14) and (6.15).
        if (const YAML::Node n = planning["fixed"])
            for (const auto &[index, value] : values(in, n, kPoseNames, "fixed"))
                p.pose.fixed.emplace_back(index, value);
        std::map<std::string, int> variables;
        for (int c = 0; c < 6; ++c)
            variables[kPoseNames[c]] = c;
        if (const YAML::Node n = planning["pose_parameters"])
        {
            in.map(n, "'pose_parameters' (name: [lo, hi])");
            for (const auto &kv : n)
            {
                const std::string name = in.identifier(kv.first, "a pose parameter name");
                if (variables.count(name) || in.constants().count(name))
                    in.fail(kv.first, "'" + name + "' is already a pose coordinate, a constant or a pose parameter");
                variables[name] = 6 + static_cast<int>(p.pose.parameterNames.size());
                p.pose.parameterNames.push_back(name);
                p.pose.parameterRanges.push_back(in.range(kv.second, "the range of '" + name + "'"));
            }
        }
        const YAML::Node equations = planning["pose_equations"];
        if (equations)
        {
            in.sequence(equations, "'pose_equations'");
            for (std::size_t i = 0; i < equations.size(); ++i)
            {
                const std::string text = in.string(equations[i], "a pose equation \"lhs = rhs\"");
                p.pose.equations.push_back(
                    in.expression(equations[i], text, variables, "pose equation " + std::to_string(i + 1), true));
                if (p.pose.equations.back().isConstant())
                    in.fail(equations[i], "pose equation " + std::to_string(i + 1) +
                                              " names no pose coordinate or pose parameter");
            }
        }
        const int k = static_cast<int>(p.pose.parameterNames.size());
        const int rows = static_cast<int>(p.pose.fixed.size() + p.pose.equations.size());
        Eigen::VectorXd mid(6 + k);  // the centre of D
        for (int c = 0; c < 6; ++c)
            mid[c] = p.domain.pose[c].mid();
        for (int j = 0; j < k; ++j)
            mid[6 + j] = p.pose.parameterRanges[j].mid();
        if (rows > 6 + k - 1)
        {
            // As many constraints as unknowns: no motion, unless some are redundant (their rank at
            // the centre of D, a generic point, tells whether).
            const YAML::Node where = equations ? equations : planning["fixed"];
            if (poseConstraintRank(p, mid) < 6 + k)
                requireIndependentPoseConstraints(in, where, p, mid, "centre of the domain");
            in.fail(where, "the pose constraints leave no motion: " + std::to_string(rows) + " equations in " +
                               std::to_string(6 + k) + " pose coordinates and parameters");
        }

        const YAML::Node costNode = planning["cost"];
        if (costNode && costNode.IsMap())
        {
            in.checkKeys(costNode, {"sphere_arc"}, "'cost'");
            const YAML::Node arc = in.require(costNode, "sphere_arc", "'cost'");
            in.map(arc, "'sphere_arc' ({center: [x, y, z], radius: r_s})");
            in.checkKeys(arc, {"center", "radius"}, "'sphere_arc'");
            p.cost = HexapodCost::SphereArc;
            p.sphereCentre = in.vector(in.require(arc, "center", "'sphere_arc'"), 3, "the sphere centre r_c");
            p.sphereRadius = readPositive(in, in.require(arc, "radius", "'sphere_arc'"), "the sphere radius r_s");
        }
        else if (costNode)
        {
            const std::string cost = in.string(costNode, "'cost'");
            if (cost == "euclidean")
                p.cost = HexapodCost::Euclidean;
            else if (cost == "so3_geodesic")
                p.cost = HexapodCost::So3Geodesic;
            else
                in.fail(costNode, "unknown cost '" + cost +
                                      "' (expected euclidean, so3_geodesic or {sphere_arc: {center: [x, y, z], radius: r}})");
        }

        readPlannerSettings(in, planning, p);
        const std::vector<std::string> names = p.coordinateNames();
        auto index = [&names](const std::string &name) {
            return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
        };
        if (const YAML::Node n = planning["plot"])
        {
            for (const std::string &name :
                 readPlot(in, n, "coordinate", [&](const std::string &c) { return index(c) < static_cast<int>(names.size()); },
                          "one of " + mechanisms::joinNames(names)))
                p.plot.push_back(index(name));
        }
        else
        {
            for (int j = 0; j < k && p.plot.size() < 2; ++j)
                p.plot.push_back(6 + j);
            for (int c = 0; c < 6 && p.plot.size() < 2; ++c)
                if (std::none_of(p.pose.fixed.begin(), p.pose.fixed.end(), [c](const auto &f) { return f.first == c; }))
                    p.plot.push_back(c);
            for (int c = 0; p.plot.size() < 2; ++c)  // a one-dimensional motion: a fixed coordinate second
                if (p.plot.empty() || p.plot[0] != c)
                    p.plot.push_back(c);
        }

        // The queries: completed by (6.14)–(6.15), then lifted to M and checked against D.
        std::map<std::string, YAML::Node> nodes;
        for (const char *what : {"start", "goal"})
        {
            const YAML::Node node = nodes[what] = in.require(planning, what, "'planning'");
            Eigen::VectorXd seed = mid;
            if (const YAML::Node s = planning[std::string(what) + "_seed"])
                for (const auto &[index, value] : values(in, s, names, std::string(what) + "_seed"))
                    seed[index] = value;
            const std::map<int, double> given = values(in, node, names, what);
            for (const auto &[index, value] : given)
                seed[index] = value;
            (std::string(what) == "start" ? p.start : p.goal) =
                completePose(in, node, equations ? equations : planning["fixed"], p, given, seed, what);
        }

        // θ and σ are 2π-periodic (R depends on them through sines and cosines, Sect. 6.4): the
        // planner moves in unwrapped angles, by default over [θ_s − π, θ_s + π] (and the same for σ),
        // one turn about the start, so that a path may cross ±π and the only cut is at the start's
        // antipode; the goal is taken as its image nearest the start when that keeps the pose
        // equations and the domain.
        for (int c : {4, 5})
        {
            if (!(planning["domain"] && planning["domain"][kPoseNames[c]]))
                p.domain.pose[c] = {p.start[c] - M_PI, p.start[c] + M_PI};
            Eigen::VectorXd image = p.goal;
            image[c] = p.start[c] + mechanisms::wrapAngle(p.goal[c] - p.start[c]);
            bool keeps = image[c] >= p.domain.pose[c].lo && image[c] <= p.domain.pose[c].hi;
            for (const auto &[index, value] : p.pose.fixed)
                keeps = keeps && std::abs(image[index] - value) < 1e-12;
            for (const solver::Expression &e : p.pose.equations)
                keeps = keeps && std::abs(e.evaluate(image.data())) < 1e-9;
            if (keeps)
                p.goal = image;
        }

        const state_spaces::WrenchFeasibleConstraint probe(h, p.pose, p.domain);
        checkAmbientExtent(in, planning, probe, p);
        for (const char *what : {"start", "goal"})
        {
            const YAML::Node &node = nodes[what];
            const Eigen::VectorXd &u = std::string(what) == "start" ? p.start : p.goal;
            const auto x = probe.lift(u.head<6>(), u.tail(k));
            if (!x)
            {
                const mechanisms::WrenchFeasibilityCheck c = mechanisms::checkWrenchFeasibility(h, u.head<6>(), 0);
                std::ostringstream message;
                message << "the " << what << " pose is not wrench-feasible: "
                        << (!c.lengthsInside ? "a leg length is out of its limits" : "the legs cannot balance the wrench "
                                                                                      "ellipsoid within the force limits");
                in.fail(node, message.str());
            }
            if (const std::string violation = probe.domainViolation(*x); !violation.empty())
                in.fail(node, std::string("the ") + what + " lies outside the domain: " + violation);
        }
        return p;
    }

    HexapodPlanningContext makeHexapodPlanningContext(const HexapodPlanningProblem &problem, ConstrainedSpaceType type)
    {
        HexapodPlanningContext c;
        c.constraint = std::make_shared<state_spaces::WrenchFeasibleConstraint>(problem.file.hexapod, problem.pose,
                                                                                problem.domain);
        const int k = static_cast<int>(problem.pose.parameterNames.size());
        c.start = *c.constraint->lift(problem.start.head<6>(), problem.start.tail(k));
        c.goal = *c.constraint->lift(problem.goal.head<6>(), problem.goal.tail(k));
        c.constraint->project(c.start);
        c.constraint->project(c.goal);

        c.setup = makeConstrainedSetup(c.constraint->createAmbientSpace(), c.constraint, type, problem,
                                       std::min(problem.delta, kOmplDeltaCap), c.start, c.goal);
        const std::shared_ptr<const state_spaces::WrenchFeasibleConstraint> constraint = c.constraint;
        c.setup->setStateValidityChecker([constraint](const ompl::base::State *s) {
            return constraint->inDomain(*s->as<ompl::base::ConstrainedStateSpace::StateType>());
        });
        return c;
    }

    TransitionCost hexapodTransitionCost(const HexapodPlanningProblem &problem)
    {
        switch (problem.cost)
        {
            case HexapodCost::So3Geodesic:
                return &so3GeodesicCost;
            case HexapodCost::SphereArc:
                return sphereArcCost(problem.sphereCentre, problem.sphereRadius);
            case HexapodCost::Euclidean:
                break;
        }
        return [](const Eigen::VectorXd &a, const Eigen::VectorXd &b) { return (a - b).norm(); };
    }

    void configureHexapodPlanner(ompl::base::Planner &planner, const HexapodPlanningProblem &problem)
    {
        if (auto *atlas = dynamic_cast<AtlasPlanner *>(&planner))
        {
            atlas->setRadius(problem.radius);
            atlas->setEpsilon(problem.epsilon);
            atlas->setAlpha(problem.alpha);
            atlas->setDelta(problem.delta);
            atlas->setMaxCharts(problem.maxCharts);
            atlas->setFullAtlas(problem.fullAtlas);
            atlas->setTransitionCost(hexapodTransitionCost(problem));
        }
        setPlannerParameters(planner, problem.parameters, problem.file.path);
    }
}
