#include <cmath>
#include <iostream>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "CommandLine.h"
#include "Commands.h"
#include "OutputFile.h"
#include "singularis/mechanisms/Kinematics.h"
#include "singularis/mechanisms/MechanismFile.h"

namespace po = boost::program_options;

namespace singularis::apps
{
    int solveConfigCommand(const std::vector<std::string> &args)
    {
        const char *usage = "usage: singularis solve-config FILE.yaml --inputs name=value,... [--seed name=value,...]";
        po::options_description options("singularis solve-config");
        options.add_options()("file", po::value<std::string>()->required(), "mechanism file")(
            "inputs", po::value<std::string>()->default_value(""),
            "named coordinates to fix, name=value,... (the inputs: forward kinematics; the outputs: inverse kinematics)")(
            "seed", po::value<std::string>()->default_value(""),
            "named coordinates of a nearby configuration, name=value,... (default: the file's seed)");
        const po::variables_map vm = parseCommandLine(args, options, "file", usage);
        const mechanisms::MechanismFile file = mechanisms::loadMechanismFile(vm["file"].as<std::string>());
        std::map<std::string, double> fixed, seed;
        try  // after the file: the values may use its constants
        {
            fixed = mechanisms::parseAssignments(vm["inputs"].as<std::string>(), file.constants);
            seed = mechanisms::parseAssignments(vm["seed"].as<std::string>(), file.constants);
        }
        catch (const std::invalid_argument &e)
        {
            throw UsageError{std::string(e.what()) + "\n" + usage};
        }

        const mechanisms::MobilityReport report = mechanisms::checkMobility(file);
        const int mobility = report.mobility;
        const mechanisms::Formulation &f = *file.formulation;
        for (const auto *values : {&fixed, &seed})
            for (const auto &kv : *values)
                if (f.coordinateIndex(kv.first) < 0)
                    throw UsageError{"'" + kv.first + "' is not a named coordinate of " + file.name + "\n" + usage};
        if (seed.empty())
            seed = file.seed;
        if (seed.empty() && report.assembled)  // no seed at all: from the assembly that check reports
            for (const bool outputs : {false, true})
                for (const auto &[name, value] : f.coordinateValues(report.configuration.q, outputs))
                    seed[name] = value;

        mechanisms::Configuration c;
        try
        {
            c = mechanisms::solveConfiguration(f, fixed, seed);
        }
        catch (const std::invalid_argument &e)
        {
            throw UsageError{std::string(e.what()) + "\n" + usage};
        }
        if (!c.converged && static_cast<int>(fixed.size()) > mobility)
            throw UsageError{std::to_string(fixed.size()) + " coordinates are given in --inputs for the " +
                             std::to_string(mobility) + " degree(s) of freedom of " + file.name +
                             ", and Newton could not satisfy them all: give " + std::to_string(mobility) + " of them\n" +
                             usage};
        const mechanisms::VelocityAnalysis v = mechanisms::analyseVelocity(f, c.q);

        nlohmann::json out;
        out["converged"] = c.converged;
        out["coordinates"] = nlohmann::json::object();
        for (const auto &[name, value] : f.coordinateValues(c.q, false))
            out["coordinates"][name] = jsonNumber(value);
        out["output"] = nlohmann::json::object();
        for (const auto &[name, value] : f.coordinateValues(c.q, true))
            out["output"][name] = jsonNumber(value);
        out["variables"] = nlohmann::json::object();
        for (std::size_t i = 0; i < f.system().numVariables(); ++i)
            out["variables"][f.system().variable(static_cast<int>(i)).name] = jsonNumber(c.q[static_cast<Eigen::Index>(i)]);
        out["residual"] = jsonNumber(c.residual);
        out["det_Ly"] = v.hasLy ? jsonNumber(v.detLy) : nlohmann::json(nullptr);
        out["det_Lz"] = v.hasLz ? jsonNumber(v.detLz) : nlohmann::json(nullptr);
        out["sigma_min_Ly"] = v.hasLy ? jsonNumber(v.sigmaMinLy) : nlohmann::json(nullptr);
        out["sigma_min_Lz"] = v.hasLz ? jsonNumber(v.sigmaMinLz) : nlohmann::json(nullptr);
        std::cout << out.dump(2) << std::endl;
        if (!c.converged)
        {
            if (c.residual <= 1e-9)
                std::cerr << "singularis: Newton solved the equations only with a given angle at its value + pi "
                             "(residual "
                          << c.residual << "): the inputs are not reachable from this seed, or not at all\n";
            else
                std::cerr << "singularis: Newton did not converge (residual " << c.residual
                          << "); try another --seed or check that the inputs are reachable\n";
            return 1;
        }
        return 0;
    }
}
