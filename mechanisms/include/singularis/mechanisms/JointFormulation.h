#pragma once

#include <array>

#include <Eigen/Geometry>

#include "singularis/mechanisms/Formulation.h"
#include "singularis/mechanisms/Mechanism.h"

namespace singularis::mechanisms
{
    /** Automatic formulation of a joint-form mechanism (book Sect. 3.2).

        Variables: one rotation per group of links whose relative rotation is fixed by prismatic
        joints — (c, s) with c² + s² = 1 in the plane (3.23), the nine entries of R with
        (3.8)–(3.11) in space — the prismatic displacements, and one auxiliary per joint limit
        (4.13)–(4.14). Link origins r_j are eliminated: they are written along a spanning tree of
        the link–joint graph, and each chord closes one independent loop with the sum of the
        joint constraints (3.1), (3.3), (3.5), (3.7) around it (2 or 3 equations). Rotational
        joint constraints are kept independent: a spatial revolute gives two equations
        (R_a e_k)·(R_b d_b) = 0 for the two unit vectors e_k ⊥ d_a, a universal gives (3.6).

        The velocity equation is built from unit twists, Table 3.1 and (3.30): one twist-loop
        equation (3.12) per chord and the output twist (3.13) (or the velocity of the output point)
        along the tree path to the output link. */
    class JointFormulation final : public Formulation
    {
    public:
        explicit JointFormulation(Mechanism mechanism);

        Eigen::VectorXd initialGuess(const std::map<std::string, double> &coordinates) const override;
        std::vector<std::pair<std::string, solver::Interval>> generatorCoordinates() const override;
        int loopCount() const override
        {
            return static_cast<int>(chords_.size());
        }
        bool isJointForm() const override
        {
            return true;
        }
        const Mechanism &mechanism() const
        {
            return mechanism_;
        }

        /** Pose (r_j, R_j) of a link's frame in F_1 at configuration q. */
        Eigen::Isometry3d linkPose(int link, const Eigen::Ref<const Eigen::VectorXd> &q) const;

        /** The chords of the spanning tree: each closes one independent loop. */
        std::vector<int> chordJoints() const
        {
            return chords_;
        }

    private:
        using Vec = std::array<solver::Expression, 3>;
        using Mat = std::array<Vec, 3>;  ///< row-major

        struct TreeEdge
        {
            int joint;
            int parent;
            int child;
        };

        void buildTree();
        void buildRotations();
        void buildPositions();
        void buildConstraints();
        void buildLimits();
        void buildCoordinates();
        void buildVelocityEquation();

        Vec rotate(int link, const Eigen::Vector3d &v) const;
        Vec jointOffset(int joint) const;  ///< R_first (p_i + d_i·axis): P_i relative to the first link's origin
        Vec jointPoint(int joint) const;   ///< P_i in F_1 as seen from the first link
        /** Unit twists of a joint in F_1: 3-vectors (v_x, v_y, ω) planar, 6-vectors (v_O; ω) spatial. */
        std::vector<std::vector<solver::Expression>> jointTwists(int joint) const;

        Mechanism mechanism_;
        std::vector<TreeEdge> tree_;           ///< in BFS order from the ground
        std::vector<int> chords_;              ///< joints closing independent loops
        std::vector<int> parentEdge_;          ///< per link: index into tree_, -1 for the ground
        std::vector<int> rotationGroup_;       ///< per link: its rotation group (0 = ground)
        std::vector<int> groupRepresentative_; ///< per group: a link
        std::vector<Mat> groupRotation_;       ///< per group: R (constant I for the ground)
        std::vector<int> rotationVariable_;    ///< per group: index of its first variable, -1 for the ground
        std::vector<int> displacementVariable_;///< per joint: prismatic displacement variable, or -1
        std::vector<Vec> origin_;              ///< per link: r_j along the tree
        std::vector<Eigen::Matrix3d> zeroRotation_;  ///< per joint: C0 of the revolute angle reference
    };
}
