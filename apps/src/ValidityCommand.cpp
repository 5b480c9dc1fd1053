#include <iostream>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "CommandLine.h"
#include "Commands.h"
#include "FileValidity.h"
#include "OutputFile.h"
#include "singularis/mechanisms/Kinematics.h"
#include "singularis/planners/PlanningProblem.h"
#include "singularis/state_spaces/FclValidityChecker.h"

namespace po = boost::program_options;

namespace singularis::apps
{
    int validityCommand(const std::vector<std::string> &args)
    {
        const char *usage = "usage: singularis validity FILE.yaml [--coords name=value,...] [--seed name=value,...]";
        po::options_description options("singularis validity");
        options.add_options()("file", po::value<std::string>()->required(), "mechanism file")(
            "coords", po::value<std::string>()->default_value(""),
            "named coordinates of the configuration, name=value,... (the rest completed by Newton)")(
            "seed", po::value<std::string>()->default_value(""), "named coordinates of a nearby configuration");
        const po::variables_map vm = parseCommandLine(args, options, "file", usage);
        // A planning problem's `fixed` slice is where its on-demand box sets are computed.
        const std::string path = vm["file"].as<std::string>();
        mechanisms::MechanismFile file = mechanisms::loadMechanismFile(path);
        std::map<std::string, double> coords, seed;
        try  // after the file: the values may use its constants
        {
            coords = mechanisms::parseAssignments(vm["coords"].as<std::string>(), file.constants);
            seed = mechanisms::parseAssignments(vm["seed"].as<std::string>(), file.constants);
        }
        catch (const std::invalid_argument &e)
        {
            throw UsageError{std::string(e.what()) + "\n" + usage};
        }
        std::vector<solver::Expression> fixed;
        if (file.root["planning"])
        {
            const planners::PlanningProblem problem = planners::loadPlanningProblem(path);
            fixed = planners::fixedEquations(problem);
            file = problem.file;
        }
        const auto &f = file.formulation;
        for (const auto *values : {&coords, &seed})
            for (const auto &kv : *values)
                if (f->coordinateIndex(kv.first) < 0)
                    throw UsageError{"'" + kv.first + "' is not a named coordinate of " + file.name + "\n" + usage};
        mechanisms::Configuration c;
        try
        {
            c = mechanisms::solveConfiguration(*f, coords, seed.empty() ? file.seed : seed);
        }
        catch (const std::invalid_argument &e)
        {
            throw UsageError{std::string(e.what()) + "\n" + usage};
        }
        if (!c.converged)
        {
            std::cerr << "validity: the configuration could not be completed by Newton (residual " << c.residual
                      << "): give more coordinates or a --seed closer to it\n";
            return 1;
        }

        const auto [constraint, checker] = makeFileValidity(file, fixed);
        const Eigen::VectorXd x = constraint->lift(c.q);

        nlohmann::json out;
        out["valid"] = checker->isValid(x);
        out["collisions"] = nlohmann::json::array();
        out["min_distance"] = nullptr;
        out["checkers"] = nlohmann::json::object();
        for (const auto &[name, part] : checker->parts())
        {
            out["checkers"][name] = part->isValid(x);
            if (const auto *fcl = dynamic_cast<const state_spaces::FclValidityChecker *>(part.get()))
            {
                const state_spaces::CollisionReport report = fcl->model().check(c.q, true);
                for (const auto &[a, b] : report.collisions)
                    out["collisions"].push_back({a, b});
                out["min_distance"] = jsonNumber(report.minDistance);
            }
        }
        out["coordinates"] = nlohmann::json::object();
        for (const bool outputs : {false, true})
            for (const auto &[name, value] : f->coordinateValues(c.q, outputs))
                out["coordinates"][name] = jsonNumber(value);
        std::cout << out.dump(2) << "\n";
        return 0;
    }
}
