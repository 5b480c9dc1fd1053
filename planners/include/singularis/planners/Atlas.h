#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/QR>
#include <ompl/base/Constraint.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorBounds.h>

#include "singularis/planners/Chart.h"
#include "singularis/solver/DenseLu.h"

namespace singularis::planners
{
    /** Parameters of Henderson's continuation (Sect. 5.3). */
    struct AtlasParameters
    {
        double radius = 0.25;        ///< r: radius of the balls B_i, first step of an expansion (5.9)
        double epsilon = 0.25;       ///< ε of (5.10): largest distance from T_{x_i}M to a new centre
        double alpha = M_PI / 8.0;   ///< largest angle between neighbouring tangent spaces (5.11)
        unsigned maxCharts = 1000000;
        /** Bytes the charts may hold (memoryBytes()) before expansion stops as at maxCharts; 0: no
            bound. A 6-D chart's domain keeps thousands of vertices. */
        std::size_t maxMemory = 0;
        int maxHalvings = 10;        ///< α ← α/2 at most this often before a vertex is blocked
        unsigned newtonIterations = 30;
        /** Threads that cut the neighbours' domains when a chart is inserted. The cuts of
            different domains are independent, so the atlas is the same for any number. */
        unsigned threads = 1;
    };

    /** Henderson's multiple-hypersphere atlas of M = {x : F(x) = 0} (Sect. 5.3).

        Charts (Chart) are created at points of M, each with its tangent basis from a QR
        decomposition of F_xᵀ; a new chart is coordinated with every chart whose centre is within
        2r (a k-d tree over the centres), both domains being cut by the hyperplane through the
        intersection of the two balls, s·c = ‖c‖²/2. Expansion (5.9) steps from a vertex of P_i
        outside B_i, projects by Newton (5.7)–(5.8) and accepts the new centre by (5.10)–(5.11),
        halving the step otherwise. Charts whose centre is outside the domain D are closed.
        Two charts are neighbours (an edge of the chart graph that the planners search) when the
        cut removed part of either domain; centres close in R^m but farther than 4ε from each
        other's tangent space lie on different sheets of M and are not coordinated.

        The constraint's function and Jacobian are the only access to F; the Atlas keeps scratch
        memory for Newton, so it is not thread-safe. */
    class Atlas
    {
    public:
        Atlas(ompl::base::ConstraintPtr constraint, ompl::base::RealVectorBounds domain,
              AtlasParameters parameters = {});
        ~Atlas();
        Atlas(const Atlas &) = delete;
        Atlas &operator=(const Atlas &) = delete;

        const AtlasParameters &parameters() const
        {
            return parameters_;
        }
        /** AtlasParameters::threads, which does not change the atlas. */
        void setThreads(unsigned threads)
        {
            parameters_.threads = threads;
        }
        /** AtlasParameters::maxMemory, for the charts still to come. */
        void setMaxMemory(std::size_t bytes)
        {
            parameters_.maxMemory = bytes;
        }
        /** Chart insertions whose neighbours' cuts were shared among threads. */
        std::size_t sharedCutCount() const
        {
            return sharedCuts_;
        }
        const ompl::base::Constraint &constraint() const
        {
            return *constraint_;
        }
        std::size_t chartCount() const
        {
            return charts_.size();
        }
        const Chart &chart(int i) const
        {
            return charts_[i];
        }

        /** A chart centred at x, which must lie on M, coordinated with its neighbours; -1 when
            F_x(x) is rank deficient there (no tangent space). */
        int addChart(const Eigen::Ref<const Eigen::VectorXd> &x);

        /** Expands chart i until it is closed (5.9)–(5.11). Returns false when stopped by `ptc` or
            by the chart limit before that. */
        bool expand(int i, const ompl::base::PlannerTerminationCondition &ptc);

        /** Expands every open chart, oldest first, until none is left: a full atlas of the
            components of M ∩ D holding the charts created so far. False when stopped. */
        bool expandAll(const ompl::base::PlannerTerminationCondition &ptc);

        /** The chart limit (maxCharts) or the memory bound (maxMemory) was reached. */
        bool full() const
        {
            return charts_.size() >= parameters_.maxCharts || memoryFull();
        }
        /** The charts hold at least maxMemory bytes (when that is set). */
        bool memoryFull() const
        {
            return parameters_.maxMemory > 0 && memory_ >= parameters_.maxMemory;
        }
        /** Bytes held by the charts (Chart::memoryBytes()) and their centres in the k-d tree. */
        std::size_t memoryBytes() const
        {
            return memory_;
        }

        /** ψ_i(s) (5.7): the solution of F(x) = 0, Φ_iᵀ(x − x_i − Φ_i s) = 0 from the tangent
            point, by the chord variant of (5.8) (F_x frozen at x_i, factorised once per chart)
            and Newton proper once the chord iteration stalls; a chord step that raised the
            residual is taken again from where it started, with Newton's matrix there. False if
            it does not converge to the constraint's tolerance. */
        bool psi(int chart, const Eigen::Ref<const Eigen::VectorXd> &s, Eigen::Ref<Eigen::VectorXd> x) const;

        /** ψ_i(s) as above, with Newton started from `near` + Φ_i(s − ψ_i⁻¹(near)) instead of the
            tangent point: a point of M close to ψ_i(s) (the previous point of a refined segment)
            gives a start O(‖Δs‖²) from M rather than O(‖s‖²). */
        bool psi(int chart, const Eigen::Ref<const Eigen::VectorXd> &s, const Eigen::Ref<const Eigen::VectorXd> &near,
                 Eigen::Ref<Eigen::VectorXd> x) const;

        /** The chart whose domain covers x (5.12): ψ_k⁻¹(x) ∈ P_k, with x close to T_{x_k}M;
            -1 if none does. */
        int owningChart(const Eigen::Ref<const Eigen::VectorXd> &x) const;

        /** x ∈ D. */
        bool inDomain(const Eigen::Ref<const Eigen::VectorXd> &x) const;

        /** Points of M along the segment from `from` to `to` (both on M): the ambient segment is
            mapped to chart `owner`'s parameters and through ψ, and bisected until consecutive
            points are at most `delta` apart. Appends the points after `from`, ending with `to`
            itself when F(to) is within the constraint's tolerance (it is on M: it solves the
            chart equations of its own parameters), else with its projection; false if a
            projection fails or `ptc` stops it (a tiny delta makes a long refinement). */
        bool refineSegment(int owner, const Eigen::Ref<const Eigen::VectorXd> &from,
                           const Eigen::Ref<const Eigen::VectorXd> &to, double delta,
                           std::vector<Eigen::VectorXd> &points,
                           const ompl::base::PlannerTerminationCondition &ptc = ompl::base::plannerNonTerminatingCondition()) const;

        /** Number of charts with a blocked vertex (expansion failed there). */
        std::size_t frontierCount() const;
        /** Exterior vertices where expand() made no chart: ψ, (5.10) or (5.11) failed at every
            step r/2^k. The atlas closes there as at the border of the component, so a closed
            atlas with such vertices proves no more than "nothing found at this resolution". */
        std::size_t failedExpansionCount() const
        {
            return failedExpansions_;
        }

    private:
        class CentreIndex;

        bool tangentBasis(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::MatrixXd &basis) const;
        /** An orthonormal basis of T_xM from the neighbouring chart's Φ_i: the columns of Z with
            [F_x(x); Φ_iᵀ] Z = [0; I] span the null space of F_x, orthonormalised. One LU of the
            Newton matrix (5.8) instead of a QR of F_xᵀ; false if that matrix is singular. */
        bool tangentBasis(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::MatrixXd &parent,
                          Eigen::MatrixXd &basis) const;
        /** LU of the Newton matrix (5.8) [F_x(x); Φᵀ] into `lu`; false if F_x(x) is not finite. */
        bool factoriseNewtonMatrix(const Eigen::Ref<const Eigen::VectorXd> &x, const Eigen::MatrixXd &basis,
                                   solver::DenseLu &lu) const;
        /** Newton (5.7)–(5.8) from x towards ψ_i(s), with tangentPoint_ = x_i + Φ_i s set. */
        bool project(int chart, const Eigen::Ref<const Eigen::VectorXd> &s, Eigen::Ref<Eigen::VectorXd> x) const;
        /** A candidate neighbour i of a new chart j: the hyperplanes that would cut each domain. */
        struct Coordination
        {
            int chart = -1;
            Eigen::VectorXd ca, cb;  ///< x_j in chart i's parameters, x_i in chart j's
            bool cutA = false, cutB = false;
            std::size_t memory = 0;  ///< chart i's memoryBytes() before the cuts
        };
        int insertChart(const Eigen::VectorXd &x, Eigen::MatrixXd basis);
        /** False when charts i and j cannot be neighbours (too far apart in both charts, or on
            different sheets of M); otherwise their parameters in `c`. */
        bool facing(int i, int j, Coordination &c) const;
        /** Cuts the new chart j's domain by each coordination in order, and the neighbours'
            domains, shared with parameters_.threads − 1 more threads when they are large. */
        void cutDomains(int j);
        std::vector<int> nearCharts(const Eigen::Ref<const Eigen::VectorXd> &x, double radius) const;
        /** Appends ψ_owner of from + t·direction for t in (t0, t1], halving the interval until
            consecutive points are at most `delta` apart; x0 is the point at t0 and Newton starts
            from `near`. `end`, if given, is the point at t1 (on M), not projected again. */
        bool refineInterval(int owner, const Eigen::VectorXd &from, const Eigen::VectorXd &direction,
                            double t0, const Eigen::VectorXd &x0, const Eigen::VectorXd &near, double t1,
                            double delta, int depth, std::vector<Eigen::VectorXd> &points,
                            const Eigen::VectorXd *end) const;

        ompl::base::ConstraintPtr constraint_;
        ompl::base::RealVectorBounds domain_;
        AtlasParameters parameters_;
        int ambient_;
        int manifold_;
        std::vector<Chart> charts_;
        std::unique_ptr<CentreIndex> index_;
        std::size_t nextOpen_ = 0;  ///< expandAll(): charts before it are closed

        // Newton scratch (5.8).
        mutable Eigen::VectorXd newtonRhs_;
        mutable Eigen::VectorXd newtonStep_;
        mutable Eigen::VectorXd tangentPoint_;
        mutable Eigen::VectorXd chartStep_;  ///< psi() scratch in R^n
        mutable Eigen::VectorXd stepStart_, stepStartRhs_;  ///< project(): x and its residual before the last step
        mutable Eigen::MatrixXd jacobian_;
        mutable solver::DenseLu lu_;
        mutable solver::DenseLu chordLu_;  ///< [F_x(x_i); Φ_iᵀ] of chordChart_
        mutable int chordChart_ = -1;
        mutable Eigen::HouseholderQR<Eigen::MatrixXd> qr_;
        mutable Eigen::HouseholderQR<Eigen::MatrixXd> thinQr_;  ///< of Z, m×n
        Polytope::Workspace cutWorkspace_;
        std::vector<Polytope::Workspace> helperWorkspaces_;  ///< of cutDomains()'s other threads
        std::vector<Coordination> coordinations_;  ///< insertChart(): the first coordinationCount_ face the new chart
        std::size_t coordinationCount_ = 0;
        std::size_t sharedCuts_ = 0;
        std::size_t memory_ = 0;  ///< memoryBytes()
        std::size_t failedExpansions_ = 0;  ///< failedExpansionCount()
        std::vector<int> near_;
    };
}
