#pragma once

#include <vector>

#include "singularis/solver/BoxSet.h"

namespace singularis::mechanisms
{
    /** A connected component of a box approximation: boxes linked by chains of boxes that overlap
        or touch. */
    struct BoxCluster
    {
        std::vector<int> boxes;  ///< indices into the box list, ascending
        int centralBox = -1;     ///< the box whose centre is nearest the mean of the centres
        solver::Box hull;        ///< bounding box over the clustered dimensions
    };

    /** Connected components of `boxes` projected on their first `dimensions` variables (e.g. the
        configuration variables of a singularity system, so that the λ and −λ copies of a
        configuration fall together). Two boxes are linked when, in every such dimension, their
        intervals overlap or lie within `tolerance` · (1 + |endpoint|) of each other: the closed
        boxes of Algorithm 3.1 cover each connected piece of the solution set, so the boxes of one
        piece are linked. Candidate pairs come from a hash grid on the (up to) three widest-spread
        dimensions with cells at least as wide as the widest box, then a sweep inside each cell,
        so 10⁵ boxes take a fraction of a second. Clusters are ordered by their first box. */
    std::vector<BoxCluster> clusterBoxes(const std::vector<solver::SolutionBox> &boxes, int dimensions,
                                         double tolerance = 1e-9);
}
