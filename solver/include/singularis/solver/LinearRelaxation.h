#pragma once

#include <memory>
#include <vector>

#include "singularis/solver/Contractor.h"
#include "singularis/solver/QuadraticForm.h"

class ClpSimplex;

namespace singularis::solver
{
    struct LinearRelaxationOptions
    {
        /** Simplex iterations allowed per LP (CLP's maximumIterations). An LP stopped by the
            limit, like any LP not proven optimal, leaves its bound unchanged. */
        int maxIterations = 10000;
        /** Relative slack of the rows of Λ and of the linear inequalities, which absorbs the
            rounding of their coefficients in the expansion (Sect. 3.3.1). */
        double rowTolerance = 1e-12;
        /** A bound is not re-optimised when an earlier LP solution of the same shrink already
            lies within this fraction of the width from it: the LP could gain at most that. */
        double skipTolerance = 0.05;
        /** The relaxation rows of a variable are rebuilt as soon as its width shrinks by this
            fraction (CUIK's progressive tightening, Sect. 3.3.3). */
        double rebuildRatio = 0.01;
        /** LP1/LP2 leave a variable alone once its width is ≤ minWidth (branch-and-prune: a
            fraction of σ, below which a side no longer keeps a box from being a solution box). An
            infeasible relaxation is still detected by any LP that is solved. */
        double minWidth = 0.0;
        /** After resume(), a bound whose LP in the previous pass gained less than this fraction of
            the width is left out of the next pass (it seldom moves then: 82% of such LPs gain
            nothing again on the double butterfly); it is solved again in the pass after. */
        double stallTolerance = 0.01;
        /** Shrink every variable that occurs in a row. By default a Square or Bilinear auxiliary
            that is no operand of another relation is left out: its bounds feed nothing (its
            relaxation rows depend on its operands' bounds only). */
        bool allVariables = false;
    };

    /** \brief A simplex basis: CLP's status of every column, then of every row. */
    using LPBasis = std::vector<unsigned char>;

    /** \brief Counters of the LPs solved through one workspace. */
    struct LinearRelaxationCounters
    {
        long lpsSolved = 0;      ///< LPs handed to CLP
        long iterations = 0;     ///< simplex iterations of those LPs
        long lpsFailed = 0;      ///< not proven optimal: the bound was left unchanged
        long infeasible = 0;     ///< proven infeasible (Farkas certificate checked)
        long unverified = 0;     ///< reported infeasible by CLP without a verifiable certificate
    };

    /** \brief Shrinks a box with the linear relaxation of the quadratic form (Sect. 3.3.3).

        The LP contains Λ(x) = 0, the linear inequalities, the box, the triangle relaxation of
        every p = x² (the chord and the tangents at both ends, Fig. 3.3a) and the McCormick
        tetrahedron of every b = x·y (Fig. 3.3b). LP1/LP2 minimise and maximise each variable
        that occurs in a row (original, and auxiliary when its bounds matter) with CLP, on one
        ClpSimplex model per contract() call, copied from a template and re-solved from the
        previous basis: the dual simplex after the bounds or rows change, the primal simplex
        from the kept factorization after an objective change. The next LP is always the one
        whose bound lies nearest to the last LP point, so that few pivots separate them. The rows of a variable are
        rebuilt as soon as its bounds tighten, and a bound that an earlier LP point of the call
        (nearly) attains is not re-optimised.

        Never lose a solution: the new bound is not CLP's optimum but the Neumaier–Shcherbina
        lower bound yᵀb + Σ min(r_j l_j, r_j u_j), r = c − Aᵀy, computed from CLP's dual y with
        the exact rows of the relaxation and an allowance for rounding; it is valid for any y.
        An LP that is not proven optimal leaves its bound unchanged. A box is discarded only
        when such a bound crosses the opposite one, or when a Farkas ray returned by CLP is
        verified, in floating point with the same allowance, to separate the rows from the box
        (the ray of the warm-started model, else that of a cold re-solve); an unverified
        infeasibility keeps the box. The relaxation rows themselves are loosened by a relative
        1e-12 for the rounding of their coefficients. */
    class LinearRelaxation final : public Contractor
    {
    public:
        explicit LinearRelaxation(const QuadraticForm &form, const LinearRelaxationOptions &options = {});
        ~LinearRelaxation() override;

        std::unique_ptr<ContractorWorkspace> createWorkspace() const override;

        /** Returns Contraction::Empty when the relaxation is proven infeasible. */
        Contraction contract(Box &box, ContractorWorkspace &workspace) const override;

        /** The LP counters accumulated in a workspace of this contractor. */
        static const LinearRelaxationCounters &counters(const ContractorWorkspace &workspace);

        /** Warm start: the next contract() through \e workspace starts from \e basis (the final
            basis of the parent box, say) instead of the slack basis; empty: the slack basis. The
            result is then a function of the box and the basis. */
        static void setWarmStart(ContractorWorkspace &workspace, const LPBasis &basis);

        /** The next contract() through \e workspace is another pass over the box of the last one
            (Algorithm 3.1, line 7 repeated): it starts from the final basis and skips the bounds
            that stalled (see stallTolerance). The result stays a function of the box and the
            passes before. */
        static void resume(ContractorWorkspace &workspace);

        /** The basis the last contract() through \e workspace ended with (empty if it solved no LP). */
        static const LPBasis &finalBasis(const ContractorWorkspace &workspace);

        /** Number of variables LP1/LP2 shrink (those occurring in a row, see allVariables). */
        std::size_t numShrunkVariables() const
        {
            return shrunk_.size();
        }

    private:
        /** One relaxation row of a square (3 rows) or bilinear (4 rows) auxiliary. */
        struct RelaxationRow
        {
            int row = 0;
            int type = 0;   ///< square: 0 chord, 1 tangent at lo, 2 tangent at hi; bilinear: 0–3
            int x = 0;
            int y = -1;     ///< bilinear only
            int xEntry = 0; ///< positions of the x and y coefficients in the CSR rows
            int yEntry = -1;
        };

        struct Workspace;

        /** Outcome of one LP. */
        enum class Step
        {
            Solved,     ///< optimal, the bound did not move
            Tightened,  ///< optimal, the bound moved
            Failed,     ///< not proven optimal: nothing changed
            Empty,      ///< the box holds no solution (proven)
            Doubtful    ///< CLP says infeasible, unverified: stop using this model
        };

        /** Solves min sign·x_column on the current model (dual or primal simplex) and applies the
            safe bound to \e box. */
        Step solve(int column, double sign, bool dual, Box &box, Workspace &ws) const;
        /** LP1/LP2 over the shrunk variables on the model prepared by contract(). */
        Contraction shrink(Box &box, Workspace &ws) const;
        /** Writes the relaxation rows of every auxiliary in \e list into the CSR copy and the
            CLP model, from the bounds in \e box. */
        void buildRows(const Box &box, const std::vector<int> &list, Workspace &ws) const;
        /** Neumaier–Shcherbina bound of min c_j·x_j (c_j = ±1); −∞ when nothing can be said. */
        double safeBound(int column, double sign, const Box &box, Workspace &ws) const;
        /** True when \e ray proves the rows infeasible over the box (a Farkas certificate). */
        bool verifiedInfeasible(const double *ray, const Box &box, Workspace &ws) const;
        /** After CLP reported infeasibility: verifies its ray, else re-solves a fresh copy from
            the slack basis and verifies that ray. */
        bool provenInfeasible(const Box &box, Workspace &ws) const;

        LinearRelaxationOptions options_;
        std::size_t columns_ = 0;
        std::size_t fixedRows_ = 0;  ///< rows of Λ and inequalities, then relaxation rows
        // Rows in CSR form; the values of relaxation rows are per box (copied into the workspace).
        std::vector<int> rowStart_;
        std::vector<int> rowColumn_;
        std::vector<double> rowValue_;
        std::vector<double> rowLower_;
        std::vector<double> rowUpper_;
        std::vector<RelaxationRow> relaxation_;
        std::vector<int> allRows_;                    ///< 0 … relaxation_.size() − 1
        std::vector<std::vector<int>> relaxationOf_;  ///< per column: relaxation rows using it as x or y
        std::vector<int> elementOf_;   ///< per CSR entry: position in CLP's column-ordered elements
        std::vector<int> shrunk_;      ///< columns occurring in some row
        std::unique_ptr<ClpSimplex> template_;
    };
}
