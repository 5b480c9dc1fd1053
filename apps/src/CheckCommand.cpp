#include <iomanip>
#include <iostream>
#include <sstream>

#include <boost/program_options.hpp>

#include "CommandLine.h"
#include "Commands.h"
#include "FileValidity.h"
#include "HexapodPlanCommand.h"
#include "PlanCommand.h"
#include "singularis/mechanisms/HexapodFile.h"
#include "singularis/mechanisms/JointFormulation.h"
#include "singularis/mechanisms/MechanismFile.h"
#include "singularis/planners/HexapodPlanning.h"
#include "singularis/planners/PlanningProblem.h"

namespace po = boost::program_options;

namespace singularis::apps
{
    namespace
    {
        std::string list(const std::vector<std::string> &names)
        {
            if (names.empty())
                return "(none)";
            std::string s;
            for (std::size_t i = 0; i < names.size(); ++i)
                s += (i ? ", " : "") + names[i];
            return s;
        }
    }

    namespace
    {
        /** The summary line of a problem file's planning section, once read whole as `singularis
            plan` reads it (an input error if bad) and its planner configured, before anything is
            printed. */
        std::string planningSummary(const planners::PlannerSettings &problem, const std::string &checked)
        {
            return "planning: ok (planner " + problem.planner + "; start and goal " + checked + ")\n";
        }

        /** The planning summary of a hexapod problem file, whose planner is configured as `plan`
            configures it (its `parameters:` checked); `manifold` becomes the size of its navigation
            manifold with the file's pose constraints. */
        std::string hexapodPlanningSummary(const mechanisms::HexapodFile &file, std::string &manifold)
        {
            const planners::HexapodPlanningProblem problem = planners::loadHexapodPlanningProblem(file);
            checkFilePlanner(file.path, problem);
            const HexapodPlanRun run = prepareHexapodPlanner(problem, problem.planner);
            const ompl::base::Constraint &c = *run.context.constraint;
            manifold = "navigation manifold: " + std::to_string(c.getCoDimension()) + " equations in " +
                       std::to_string(c.getAmbientDimension()) + " variables ((6.13) with the pose constraints), dimension " +
                       std::to_string(c.getManifoldDimension()) + "\n";
            return planningSummary(problem, "wrench-feasible");
        }

        /** The summary of a hexapod file (Sect. 6.1). */
        int checkHexapod(const std::string &path)
        {
            const mechanisms::HexapodFile file = mechanisms::loadHexapodFile(path);
            const mechanisms::Hexapod &h = file.hexapod;
            std::string manifold = "navigation manifold: 84 equations in 90 variables (6.13), dimension 6\n";
            const std::string planning = file.root["planning"] ? hexapodPlanningSummary(file, manifold) : std::string();
            const char *frames[] = {"base", "platform", "com"};
            const Eigen::IOFormat vector(6, Eigen::DontAlignCols, ", ", ", ");
            std::cout << "mechanism: " << file.name << " (hexapod, "
                      << (h.legs == mechanisms::Hexapod::Legs::Cable ? "cable" : "rigid") << " legs, " << h.units << ")\n";
            std::cout << "file: " << file.path << "\n";
            for (int i = 0; i < 6; ++i)
                std::cout << "leg " << i + 1 << ": a = (" << h.base[i].transpose().format(vector) << "), b = (" << h.platform[i].transpose().format(vector)
                          << "), length (" << h.lengthLimits[i].lo << ", " << h.lengthLimits[i].hi << "), force ("
                          << h.forceLimits[i].lo << ", " << h.forceLimits[i].hi << ")\n";
            std::cout << "wrench: center (" << h.wrench.center.transpose().format(vector) << "), frame "
                      << frames[static_cast<int>(h.wrench.frame)] << "\n";
            std::cout << manifold;
            std::cout << planning << "status: ok\n";
            return 0;
        }
    }

    int checkCommand(const std::vector<std::string> &args)
    {
        po::options_description options("singularis check FILE.yaml");
        options.add_options()("file", po::value<std::string>()->required(), "mechanism file");
        const po::variables_map vm = parseCommandLine(args, options, "file", "usage: singularis check FILE.yaml");

        if (mechanisms::isHexapodFile(vm["file"].as<std::string>()))
            return checkHexapod(vm["file"].as<std::string>());
        const std::string &path = vm["file"].as<std::string>();
        mechanisms::MechanismFile file = mechanisms::loadMechanismFile(path);
        // A problem file is read as `plan` reads it, which checks the mobility once for both.
        mechanisms::MobilityReport report;
        std::string planning;
        if (file.root["planning"])
        {
            planners::PlanningProblem problem = planners::loadPlanningProblem(path);
            checkFilePlanner(path, problem);
            preparePlanner(problem, problem.planner);  // its `parameters:` set as `plan` sets them
            planning = planningSummary(problem, "assembled");
            file = std::move(problem.file);
            report = std::move(problem.mobility);
        }
        else
        {
            report = mechanisms::checkMobility(file);
            if (file.root["validity"])
                makeFileValidity(file, {});  // built as `validity` builds them: an InputError at a bad entry
        }
        const mechanisms::Formulation &f = *file.formulation;
        const auto *joint = dynamic_cast<const mechanisms::JointFormulation *>(&f);

        std::cout << "mechanism: " << file.name << " (" << (joint ? "joint form, " : "equation form")
                  << (joint ? (joint->mechanism().planar ? "planar" : "spatial") : "") << ")\n";
        std::cout << "file: " << file.path << "\n";
        std::cout << "equations: " << report.equations << "\n";
        std::cout << "variables: " << report.variables << " (" << list(f.system().variableNames()) << ")\n";
        if (joint)
        {
            const auto &m = joint->mechanism();
            std::cout << "links: " << m.links.size() << " (ground: " << m.links[0] << "), joints: " << m.joints.size() << "\n";
            std::cout << "loops: " << f.loopCount() << "\n";
            std::cout << "mobility: " << report.mobility << " (Gruebler-Kutzbach: " << m.grueblerMobility() << ")\n";
            std::vector<std::string> actuated;
            for (const auto &j : m.joints)
                if (j.actuated)
                    actuated.push_back(j.name + " (" + mechanisms::toString(j.type) + ")");
            std::cout << "actuated joints: " << list(actuated) << "\n";
        }
        else
        {
            std::cout << "mobility: " << report.mobility << "\n";
            std::cout << "inputs: " << list(f.inputNames()) << "\n";
        }
        std::cout << "outputs: " << list(f.outputNames()) << "\n";
        std::vector<std::string> coordinates;
        for (const auto &c : f.coordinates())
            coordinates.push_back(c.name);
        std::cout << "named coordinates: " << list(coordinates) << "\n";
        std::cout << "velocity equation L: " << report.velocityRows << " x " << report.velocityCols;
        if (report.removedVelocityRows)
            std::cout << " (" << report.removedVelocityRows << " dependent rows removed)";
        std::cout << "; L_y: " << (f.hasInputs() ? "square" : "needs inputs")
                  << "; L_z: " << (f.hasOutputs() ? "square" : "needs outputs") << "\n";
        if (report.assembled)
        {
            const auto velocity = mechanisms::analyseVelocity(f, report.configuration.q);
            std::cout << std::setprecision(6) << "assembled configuration: residual " << report.configuration.residual;
            if (velocity.hasLy)
                std::cout << ", det(L_y) = " << velocity.detLy << ", sigma_min(L_y) = " << velocity.sigmaMinLy;
            if (velocity.hasLz)
                std::cout << ", det(L_z) = " << velocity.detLz << ", sigma_min(L_z) = " << velocity.sigmaMinLz;
            std::cout << "\n";
            if (report.assemblyRank < report.genericRank)
                std::cout << "note: the assembly is a singularity of the C-space: rank Phi_q is " << report.assemblyRank
                          << " there and " << report.genericRank << " at assemblies near it (the mobility is taken there)\n";
        }
        else
        {
            // Nothing checked the equations: not "ok".
            std::cout << "assembled configuration: none found from the seed and 200 random starts (mobility "
                         "counted as variables - equations)\n";
            std::cout << "status: no assembly\n";
            return 1;
        }
        std::cout << planning << "status: ok\n";
        return 0;
    }
}
