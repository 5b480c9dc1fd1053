#include <iostream>
#include <sstream>

#include <boost/algorithm/string/trim.hpp>
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "CommandLine.h"
#include "Commands.h"
#include "OutputFile.h"
#include "singularis/mechanisms/HexapodFile.h"
#include "singularis/mechanisms/MechanismFile.h"
#include "singularis/mechanisms/WrenchFeasibility.h"

namespace po = boost::program_options;

namespace singularis::apps
{
    namespace
    {
        const auto &kPose = mechanisms::kPoseCoordinateNames;

        int poseIndex(const std::string &text)
        {
            const std::string name = boost::algorithm::trim_copy(text);  // "x, z" names z
            const auto it = std::find(kPose.begin(), kPose.end(), name);
            return it == kPose.end() ? -1 : static_cast<int>(it - kPose.begin());
        }

        std::pair<double, double> range(const std::string &text, const std::map<std::string, double> &constants)
        {
            const auto colon = text.find(':');
            if (colon == std::string::npos)
                throw UsageError{"expected a range lo:hi, got '" + text + "'"};
            const auto values =
                mechanisms::parseAssignments("lo=" + text.substr(0, colon) + ",hi=" + text.substr(colon + 1), constants);
            if (!(values.at("lo") < values.at("hi")))
                throw UsageError{"expected lo < hi in '" + text + "'"};
            return {values.at("lo"), values.at("hi")};
        }
    }

    int wrenchSliceCommand(const std::vector<std::string> &args)
    {
        const char *usage = "usage: singularis wrench-slice HEXAPOD.yaml --axes A,B --range lo:hi,lo:hi "
                            "--fix name=value,... [--resolution N] --svg FILE";
        po::options_description options("singularis wrench-slice");
        options.add_options()("file", po::value<std::string>()->required(), "hexapod file")(
            "axes", po::value<std::string>()->required(), "two pose coordinates")(
            "range", po::value<std::string>()->required(), "their ranges")(
            "fix", po::value<std::string>()->default_value(""), "the other four pose coordinates")(
            "resolution", po::value<int>()->default_value(200), "cells per axis")(
            "svg", po::value<std::string>()->required(), "output");
        const po::variables_map vm = parseCommandLine(args, options, "file", usage);
        checkOutputs({vm["svg"].as<std::string>()}, {vm["file"].as<std::string>()});
        // Loaded first: the values of --range and --fix may use the file's constants.
        const mechanisms::HexapodFile file = mechanisms::loadHexapodFile(vm["file"].as<std::string>());
        std::vector<int> axes;
        std::vector<std::pair<double, double>> ranges;
        mechanisms::Vector6d pose = mechanisms::Vector6d::Zero();
        try
        {
            std::stringstream a(vm["axes"].as<std::string>()), r(vm["range"].as<std::string>());
            for (std::string item; std::getline(a, item, ',');)
                axes.push_back(poseIndex(item));
            for (std::string item; std::getline(r, item, ',');)
                ranges.push_back(range(item, file.constants));
            if (axes.size() != 2 || ranges.size() != 2 || axes[0] < 0 || axes[1] < 0 || axes[0] == axes[1])
                throw UsageError{"--axes needs two different pose coordinates (x, y, z, phi, theta, sigma) and --range two ranges"};
            std::vector<bool> given(6, false);
            given[axes[0]] = given[axes[1]] = true;
            const std::string fix = vm["fix"].as<std::string>();
            for (const auto &[name, value] : fix.empty() ? std::map<std::string, double>{} : mechanisms::parseAssignments(fix, file.constants))
            {
                const int k = poseIndex(name);
                if (k < 0 || given[k])
                    throw UsageError{"--fix: '" + name + "' is not one of the four other pose coordinates"};
                pose[k] = value;
                given[k] = true;
            }
            std::string missing;
            for (int k = 0; k < 6; ++k)
                if (!given[k])
                    missing += (missing.empty() ? "" : ", ") + kPose[static_cast<std::size_t>(k)];
            if (!missing.empty())
                throw UsageError{"--fix must give the four pose coordinates that are not --axes (missing: " + missing + ")"};
            if (vm["resolution"].as<int>() < 2 || vm["resolution"].as<int>() > 2000)
                throw UsageError{"--resolution must be between 2 and 2000"};
        }
        catch (const std::invalid_argument &e)
        {
            throw UsageError{std::string(e.what()) + "\n" + usage};
        }
        catch (const UsageError &e)
        {
            throw UsageError{e.message + "\n" + usage};
        }

        const int N = vm["resolution"].as<int>();
        std::vector<mechanisms::WrenchFeasibilityClass> cls(N * N);
        std::vector<double> det(N * N);
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i)
            {
                pose[axes[0]] = ranges[0].first + (i + 0.5) * (ranges[0].second - ranges[0].first) / N;
                pose[axes[1]] = ranges[1].first + (j + 0.5) * (ranges[1].second - ranges[1].first) / N;
                cls[j * N + i] = mechanisms::classifyPose(file.hexapod, pose, det[j * N + i]);
            }

        // Fig. 6.7: green feasible, orange lengths out of range, blue forces out of range, red
        // det J = 0 (a sign change between neighbouring cells). Rows are run-length encoded.
        const double cell = 700.0 / N;
        const char *colours[] = {"#41ab5d", "#fd8d3c", "#6baed6"};
        std::ostringstream svg;
        svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"820\" height=\"820\" viewBox=\"0 0 820 820\">\n"
            << "<rect width=\"820\" height=\"820\" fill=\"white\"/>\n<g shape-rendering=\"crispEdges\">\n";
        int counts[3] = {0, 0, 0}, singular = 0;
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N;)
            {
                int k = i;
                while (k < N && cls[j * N + k] == cls[j * N + i])
                    ++k;
                const int c = static_cast<int>(cls[j * N + i]);
                counts[c] += k - i;
                svg << "<rect x=\"" << 60 + i * cell << "\" y=\"" << 760 - (j + 1) * cell << "\" width=\"" << (k - i) * cell
                    << "\" height=\"" << cell << "\" fill=\"" << colours[c] << "\"/>\n";
                i = k;
            }
        svg << "</g>\n<g fill=\"#d62728\">\n";
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i)
                for (const auto &[di, dj] : {std::pair{1, 0}, std::pair{0, 1}})
                    if (i + di < N && j + dj < N && det[j * N + i] * det[(j + dj) * N + i + di] < 0.0)
                    {
                        ++singular;
                        svg << "<circle cx=\"" << 60 + (i + 0.5 + 0.5 * di) * cell << "\" cy=\"" << 760 - (j + 0.5 + 0.5 * dj) * cell
                            << "\" r=\"" << std::max(1.0, 0.6 * cell) << "\"/>\n";
                    }
        svg << "</g>\n<rect x=\"60\" y=\"60\" width=\"700\" height=\"700\" fill=\"none\" stroke=\"black\"/>\n"
            << "<text x=\"410\" y=\"800\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"16\">" << kPose[axes[0]]
            << " [" << ranges[0].first << ", " << ranges[0].second << "]</text>\n"
            << "<text x=\"20\" y=\"410\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"16\" "
               "transform=\"rotate(-90 20 410)\">"
            << kPose[axes[1]] << " [" << ranges[1].first << ", " << ranges[1].second << "]</text>\n"
            << "<text x=\"60\" y=\"40\" font-family=\"sans-serif\" font-size=\"16\">" << file.name
            << ": wrench-feasible (green), lengths (orange), forces (blue), det J = 0 (red)</text>\n</svg>\n";
        writeAtomically(vm["svg"].as<std::string>(), svg.str());
        const nlohmann::json summary = {{"cells", N * N},          {"feasible", counts[0]}, {"length_violated", counts[1]},
                                        {"force_violated", counts[2]}, {"det_J_sign_changes", singular}};
        std::cout << summary.dump() << "\n";
        return 0;
    }
}
