#pragma once

#include <string>
#include <vector>

#include "Portrait.h"
#include "singularis/mechanisms/Formulation.h"
#include "singularis/solver/BoxSet.h"
#include "singularis/solver/System.h"

namespace singularis::apps
{
    /** Projects boxes of a system whose first variables are a formulation's (e.g. a singularity
        system) on named axes (Sect. 3.4).

        A name is a named coordinate of the formulation (joint angle or displacement, output,
        equation-form variable) or else a variable of the system (e.g. "lambda1"). The range of a
        coordinate over a box is conservative: the box's own range for a variable, the interval
        evaluation of the expression for a Value coordinate, for an Angle the angular extent of
        the (cosine, sine) rectangle — the whole circle when it contains the origin, otherwise
        spanned by its corners — and the whole circle for a spatial orientation angle. An angle
        range that crosses ±π is split in two pieces, so a box may project to several. */
    class PortraitProjection
    {
    public:
        /** Throws std::invalid_argument for an unknown name (listing the valid ones). The axis
            extents are the projection of the system's initial box. */
        PortraitProjection(const mechanisms::Formulation &formulation, const solver::System &system,
                           const std::vector<std::string> &names);

        const std::vector<PortraitAxis> &axes() const
        {
            return axes_;
        }

        /** Appends the projection(s) of `box` to `out`. */
        void project(const solver::Box &box, std::vector<ProjectedBox> &out) const;

    private:
        struct Axis
        {
            const mechanisms::NamedCoordinate *coordinate = nullptr;  ///< null: a system variable
            int variable = -1;
            bool periodic = false;
        };
        solver::Interval range(const Axis &axis, const solver::Box &box) const;

        std::vector<Axis> sources_;
        std::vector<PortraitAxis> axes_;
    };
}
