#include "PortraitProjection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "singularis/solver/IntervalEvaluation.h"

namespace singularis::apps
{
    namespace
    {
        using solver::Interval;

        const Interval kCircle{-M_PI, M_PI};

        /** Angular extent of {atan2(s, c) : c ∈ C, s ∈ S} as [lo, hi] around the centre's angle
            (so lo < −π or hi > π when it crosses the cut). A rectangle that misses the origin
            spans less than π, and its extreme directions are corners. */
        Interval angleRange(const Interval &C, const Interval &S)
        {
            if (!(C.lo <= C.hi && S.lo <= S.hi) || (C.contains(0.0) && S.contains(0.0)))
                return kCircle;
            const double ref = std::atan2(S.mid(), C.mid());
            double lo = 0.0, hi = 0.0;
            for (const double c : {C.lo, C.hi})
                for (const double s : {S.lo, S.hi})
                {
                    const double d = std::remainder(std::atan2(s, c) - ref, 2 * M_PI);
                    lo = std::min(lo, d);
                    hi = std::max(hi, d);
                }
            return {ref + lo, ref + hi};
        }
    }

    PortraitProjection::PortraitProjection(const mechanisms::Formulation &formulation, const solver::System &system,
                                           const std::vector<std::string> &names)
    {
        for (const std::string &name : names)
        {
            Axis axis;
            const int c = formulation.coordinateIndex(name);
            if (c >= 0)
            {
                axis.coordinate = &formulation.coordinates()[c];
                axis.periodic = axis.coordinate->type != mechanisms::NamedCoordinate::Type::Value;
            }
            else
                axis.variable = system.variableIndex(name);
            if (c < 0 && axis.variable < 0)
            {
                std::string coordinates, variables;
                for (const auto &coordinate : formulation.coordinates())
                    coordinates += (coordinates.empty() ? "" : ", ") + coordinate.name;
                for (std::size_t i = 0; i < system.numVariables(); ++i)
                    variables += (variables.empty() ? "" : ", ") + system.variable(static_cast<int>(i)).name;
                throw std::invalid_argument("'" + name + "' is neither a named coordinate nor a variable; valid names: "
                                            "the named coordinates " + coordinates + ", or the variables " + variables);
            }
            sources_.push_back(axis);
        }
        solver::Box initial;
        for (const auto &v : system.variables())
            initial.push_back(v.range);
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            Interval r = sources_[i].periodic ? kCircle : range(sources_[i], initial);
            if (!std::isfinite(r.lo) || !std::isfinite(r.hi))
                r = {-1.0, 1.0};
            if (!(r.hi > r.lo))
                r = {r.lo - 0.5, r.lo + 0.5};
            axes_.push_back({names[i], r});
        }
    }

    Interval PortraitProjection::range(const Axis &axis, const solver::Box &box) const
    {
        if (!axis.coordinate)
            return box[axis.variable];
        switch (axis.coordinate->type)
        {
            case mechanisms::NamedCoordinate::Type::Value:
                return solver::evaluateInterval(axis.coordinate->value, box);
            case mechanisms::NamedCoordinate::Type::Angle:
                return angleRange(solver::evaluateInterval(axis.coordinate->cosine, box),
                                  solver::evaluateInterval(axis.coordinate->sine, box));
            case mechanisms::NamedCoordinate::Type::Orientation:
                return kCircle;
        }
        return kCircle;
    }

    void PortraitProjection::project(const solver::Box &box, std::vector<ProjectedBox> &out) const
    {
        // Every periodic axis whose range crosses ±π doubles the pieces.
        std::vector<ProjectedBox> pieces(1);
        for (const Axis &axis : sources_)
        {
            const Interval r = range(axis, box);
            std::vector<Interval> parts;
            if (axis.periodic && r.hi - r.lo >= 2 * M_PI)
                parts = {kCircle};
            else if (axis.periodic && r.hi > M_PI)
                parts = {{r.lo, M_PI}, {-M_PI, r.hi - 2 * M_PI}};
            else if (axis.periodic && r.lo < -M_PI)
                parts = {{r.lo + 2 * M_PI, M_PI}, {-M_PI, r.hi}};
            else
                parts = {r};
            std::vector<ProjectedBox> next;
            for (const ProjectedBox &p : pieces)
                for (const Interval &part : parts)
                {
                    next.push_back(p);
                    next.back().push_back(part);
                }
            pieces = std::move(next);
        }
        out.insert(out.end(), pieces.begin(), pieces.end());
    }
}
