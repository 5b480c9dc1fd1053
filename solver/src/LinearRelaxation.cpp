#include "singularis/solver/LinearRelaxation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <ClpFactorization.hpp>
#include <ClpPrimalColumnDantzig.hpp>
#include <ClpSimplex.hpp>
#include <ClpDualRowDantzig.hpp>
#include <CoinPackedMatrix.hpp>

#include "singularis/solver/IntervalArithmetic.h"

namespace singularis::solver
{
    namespace
    {
        /** Allowance for the rounding errors of the relaxation rows and of the safe bound, relative
            to the magnitudes of the terms involved (far above n·ε for the sizes met here). */
        constexpr double kRounding = 1e-12;

        /** Row count up to which CLP's simple (CoinSimpFactorization) factorization is used. */
        constexpr std::size_t kSmallLP = 1000;

        double clpBound(double v)
        {
            return std::isinf(v) ? std::copysign(COIN_DBL_MAX, v) : v;
        }

        /** The smallest magnitude of an element of CLP's copy of the matrix: above the zero
            tolerance of its factorizations (1e-13), which would treat a smaller element of a
            basis column as 0 while the products with the matrix use it. With 1e-14 that made
            CoinSimpFactorization return NaNs, and CLP's own assertion ended the process. */
        constexpr double kElementFloor = 1e-11;

        /** CLP drops elements below its small-element threshold, which would shift the positions
            of the coefficients rewritten in place, and its factorization ignores those below its
            zero tolerance: keep them at kElementFloor from 0 (a perturbation of CLP's copy only;
            the bounds are computed from the exact rows, safeBound). */
        double clpElement(double v)
        {
            return std::abs(v) < kElementFloor ? std::copysign(kElementFloor, v) : v;
        }

        double finiteMagnitude(const Interval &x)
        {
            const double m = magnitude(x);
            return std::isfinite(m) ? m : 0.0;
        }
    }  // namespace

    struct LinearRelaxation::Workspace final : ContractorWorkspace
    {
        ClpSimplex model;
        std::vector<double> value;  ///< CSR values of this box's relaxation
        std::vector<double> rowLower;
        std::vector<double> rowUpper;
        std::vector<double> reduced;     ///< r = c − Aᵀy
        std::vector<double> reducedAbs;  ///< Σ|a y|, for the rounding allowance
        std::vector<double> builtWidth;  ///< width of each column when its rows were built
        std::vector<char> skipLower;
        std::vector<char> skipUpper;
        std::vector<char> stalledLower;  ///< the last LP of this bound gained < stallTolerance
        std::vector<char> stalledUpper;
        bool resume = false;             ///< the next contract() continues the same box
        LPBasis start;
        LPBasis final;
        LinearRelaxationCounters counters;
    };

    LinearRelaxation::LinearRelaxation(const QuadraticForm &form, const LinearRelaxationOptions &options)
        : options_(options), columns_(form.numVariables()), relaxationOf_(form.numVariables())
    {
        const Box &box = form.initialBox();
        rowStart_.push_back(0);
        const auto addFixedRow = [&](const LinearForm &f, bool equality)
        {
            double scale = 1.0 + std::abs(f.constant);
            for (std::size_t k = 0; k < f.variables.size(); ++k)
            {
                rowColumn_.push_back(f.variables[k]);
                rowValue_.push_back(f.coefficients[k]);
                scale += std::abs(f.coefficients[k]) * finiteMagnitude(box[static_cast<std::size_t>(f.variables[k])]);
            }
            rowStart_.push_back(static_cast<int>(rowColumn_.size()));
            const double tolerance = options_.rowTolerance * scale;
            rowLower_.push_back(-f.constant - tolerance);
            rowUpper_.push_back(equality ? -f.constant + tolerance : kInfinity);
        };
        for (const auto &f : form.equations())
            addFixedRow(f, true);
        for (const auto &f : form.inequalities())
            addFixedRow(f, false);
        fixedRows_ = rowLower_.size();

        const int n = static_cast<int>(form.numOriginalVariables());
        for (std::size_t k = 0; k < form.auxiliaries().size(); ++k)
        {
            const AuxiliaryVariable &aux = form.auxiliaries()[k];
            const bool square = aux.kind == AuxiliaryVariable::Kind::Square;
            if (!square && aux.kind != AuxiliaryVariable::Kind::Bilinear)
                continue;
            const int w = n + static_cast<int>(k);
            for (int type = 0; type < (square ? 3 : 4); ++type)
            {
                RelaxationRow r;
                r.row = static_cast<int>(rowLower_.size());
                r.type = type;
                r.x = aux.first;
                r.y = square ? -1 : aux.second;
                rowColumn_.push_back(w);
                rowValue_.push_back(1.0);
                r.xEntry = static_cast<int>(rowColumn_.size());
                rowColumn_.push_back(r.x);
                rowValue_.push_back(0.0);
                if (!square)
                {
                    r.yEntry = static_cast<int>(rowColumn_.size());
                    rowColumn_.push_back(r.y);
                    rowValue_.push_back(0.0);
                }
                rowStart_.push_back(static_cast<int>(rowColumn_.size()));
                rowLower_.push_back(-kInfinity);
                rowUpper_.push_back(kInfinity);
                const int index = static_cast<int>(relaxation_.size());
                relaxationOf_[static_cast<std::size_t>(r.x)].push_back(index);
                if (!square)
                    relaxationOf_[static_cast<std::size_t>(r.y)].push_back(index);
                relaxation_.push_back(r);
            }
        }

        // The template model: CLP's column-ordered copy of the rows, with placeholder values.
        const std::size_t m = rowLower_.size();
        std::vector<int> rowIndex;
        std::vector<int> columnIndex;
        std::vector<double> element;
        std::vector<char> used(columns_, 0);
        for (std::size_t r = 0; r < m; ++r)
            for (int e = rowStart_[r]; e < rowStart_[r + 1]; ++e)
            {
                rowIndex.push_back(static_cast<int>(r));
                columnIndex.push_back(rowColumn_[static_cast<std::size_t>(e)]);
                element.push_back(e < rowStart_[fixedRows_] ? rowValue_[static_cast<std::size_t>(e)] : 1.0);
                used[static_cast<std::size_t>(rowColumn_[static_cast<std::size_t>(e)])] = 1;
            }
        // Variables whose bounds matter: the original ones, the operands of an auxiliary, and the
        // auxiliaries of non-polynomial relations (their bounds feed HC4).
        std::vector<char> matters(columns_, 0);
        for (std::size_t j = 0; j < static_cast<std::size_t>(n); ++j)
            matters[j] = 1;
        for (std::size_t k = 0; k < form.auxiliaries().size(); ++k)
        {
            const AuxiliaryVariable &aux = form.auxiliaries()[k];
            const bool relaxed = aux.kind == AuxiliaryVariable::Kind::Square || aux.kind == AuxiliaryVariable::Kind::Bilinear;
            if (!relaxed)
                matters[static_cast<std::size_t>(n) + k] = 1;
            if (aux.first >= 0)
                matters[static_cast<std::size_t>(aux.first)] = 1;
            if (aux.second >= 0)
                matters[static_cast<std::size_t>(aux.second)] = 1;
        }
        for (std::size_t j = 0; j < columns_; ++j)
            if (used[j] && (options_.allVariables || matters[j]))
                shrunk_.push_back(static_cast<int>(j));
        for (std::size_t i = 0; i < relaxation_.size(); ++i)
            allRows_.push_back(static_cast<int>(i));
        const CoinPackedMatrix matrix(true, rowIndex.data(), columnIndex.data(), element.data(),
                                      static_cast<CoinBigIndex>(element.size()));
        std::vector<double> columnLower(columns_), columnUpper(columns_), objective(columns_, 0.0);
        for (std::size_t j = 0; j < columns_; ++j)
        {
            columnLower[j] = clpBound(box[j].lo);
            columnUpper[j] = clpBound(box[j].hi);
        }
        std::vector<double> rowLower(m), rowUpper(m);
        for (std::size_t r = 0; r < m; ++r)
        {
            rowLower[r] = clpBound(rowLower_[r]);
            rowUpper[r] = clpBound(rowUpper_[r]);
        }
        template_ = std::make_unique<ClpSimplex>();
        template_->setLogLevel(0);
        template_->messageHandler()->setLogLevel(0);
        template_->loadProblem(matrix, columnLower.data(), columnUpper.data(), objective.data(), rowLower.data(),
                               rowUpper.data());
        template_->setMaximumIterations(options_.maxIterations);
        template_->setOptimizationDirection(1.0);
        // CoinFactorization allocates about a megabyte per solve whatever the size of the LP; for
        // the small LPs of a box the simple factorization is several times faster.
        if (m <= kSmallLP)
            template_->factorization()->forceOtherFactorization(2);
        // Each primal re-solve is a few pivots from the previous optimum: Dantzig's pricing is
        // cheaper per pivot than steepest edge and takes as many of them here.
        ClpPrimalColumnDantzig dantzig;
        template_->setPrimalColumnPivotAlgorithm(dantzig);
        // Likewise for the dual simplex, which starts every box and follows every row rebuild:
        // its steepest-edge weights are re-initialised on each solve, Dantzig's need none.
        ClpDualRowDantzig dualDantzig;
        template_->setDualRowPivotAlgorithm(dualDantzig);
        // The relaxation rows are rewritten in place for every box, so CLP re-scales the matrix
        // on every solve; unscaled, the small LPs of a box take fewer instructions (−6% on the
        // double butterfly) and as many pivots. A badly scaled LP that fails only keeps its box
        // (Step::Failed), and the bounds are made safe either way (safeBound).
        template_->scaling(0);

        // Where each CSR entry lives among CLP's elements (rewritten in place per box).
        const CoinPackedMatrix *clp = template_->matrix();
        elementOf_.assign(rowColumn_.size(), -1);
        for (std::size_t r = 0; r < m; ++r)
            for (int e = rowStart_[r]; e < rowStart_[r + 1]; ++e)
            {
                const int j = rowColumn_[static_cast<std::size_t>(e)];
                const CoinBigIndex start = clp->getVectorStarts()[j];
                const int length = clp->getVectorLengths()[j];
                for (CoinBigIndex p = start; p < start + length; ++p)
                    if (clp->getIndices()[p] == static_cast<int>(r))
                        elementOf_[static_cast<std::size_t>(e)] = static_cast<int>(p);
                if (r >= fixedRows_ && elementOf_[static_cast<std::size_t>(e)] < 0)
                    throw std::logic_error("LinearRelaxation: CLP dropped a relaxation coefficient");
            }
    }

    LinearRelaxation::~LinearRelaxation() = default;

    std::unique_ptr<ContractorWorkspace> LinearRelaxation::createWorkspace() const
    {
        auto ws = std::make_unique<Workspace>();
        ws->value = rowValue_;
        ws->rowLower = rowLower_;
        ws->rowUpper = rowUpper_;
        ws->reduced.resize(columns_);
        ws->reducedAbs.resize(columns_);
        ws->builtWidth.resize(columns_);
        ws->skipLower.resize(columns_);
        ws->skipUpper.resize(columns_);
        ws->stalledLower.resize(columns_);
        ws->stalledUpper.resize(columns_);
        return ws;
    }

    const LinearRelaxationCounters &LinearRelaxation::counters(const ContractorWorkspace &workspace)
    {
        return static_cast<const Workspace &>(workspace).counters;
    }

    void LinearRelaxation::setWarmStart(ContractorWorkspace &workspace, const LPBasis &basis)
    {
        auto &ws = static_cast<Workspace &>(workspace);
        ws.start = basis;
        ws.resume = false;
    }

    void LinearRelaxation::resume(ContractorWorkspace &workspace)
    {
        auto &ws = static_cast<Workspace &>(workspace);
        ws.start = ws.final;
        ws.resume = true;
    }

    const LPBasis &LinearRelaxation::finalBasis(const ContractorWorkspace &workspace)
    {
        return static_cast<const Workspace &>(workspace).final;
    }

    void LinearRelaxation::buildRows(const Box &box, const std::vector<int> &list, Workspace &ws) const
    {
        double *elements = ws.model.matrix()->getMutableElements();
        for (int index : list)
        {
            const RelaxationRow &rr = relaxation_[static_cast<std::size_t>(index)];
            const Interval &x = box[static_cast<std::size_t>(rr.x)];
            const Interval y = rr.y >= 0 ? box[static_cast<std::size_t>(rr.y)] : Interval{};
            double cx = 0.0;
            double cy = 0.0;
            double rhs = 0.0;
            bool upper = false;  // row ≤ rhs (else ≥ rhs)
            if (rr.y < 0)
            {
                // Triangle of p = x² (Fig. 3.3a): chord A1A2 above, tangents at A1 and A2 below.
                const double g = x.lo, h = x.hi;
                switch (rr.type)
                {
                    case 0:
                        cx = -(g + h);
                        rhs = -g * h;
                        upper = true;
                        break;
                    case 1:
                        cx = -2.0 * g;
                        rhs = -g * g;
                        break;
                    default:
                        cx = -2.0 * h;
                        rhs = -h * h;
                        break;
                }
            }
            else
            {
                // McCormick tetrahedron of b = x·y (Fig. 3.3b).
                switch (rr.type)
                {
                    case 0:
                        cx = -y.lo;
                        cy = -x.lo;
                        rhs = -x.lo * y.lo;
                        break;
                    case 1:
                        cx = -y.hi;
                        cy = -x.hi;
                        rhs = -x.hi * y.hi;
                        break;
                    case 2:
                        cx = -y.hi;
                        cy = -x.lo;
                        rhs = -x.lo * y.hi;
                        upper = true;
                        break;
                    default:
                        cx = -y.lo;
                        cy = -x.hi;
                        rhs = -x.hi * y.lo;
                        upper = true;
                        break;
                }
            }
            double lo = -kInfinity;
            double up = kInfinity;
            if (std::isfinite(cx) && std::isfinite(cy) && std::isfinite(rhs))
            {
                const double tolerance =
                    kRounding * (1.0 + std::abs(rhs) + std::abs(cx) * magnitude(x) + (rr.y >= 0 ? std::abs(cy) * magnitude(y) : 0.0));
                (upper ? up : lo) = upper ? rhs + tolerance : rhs - tolerance;
            }
            else
            {
                cx = 0.0;  // an unbounded operand: the row says nothing and is left free
                cy = 0.0;
            }
            ws.value[static_cast<std::size_t>(rr.xEntry)] = cx;
            elements[elementOf_[static_cast<std::size_t>(rr.xEntry)]] = clpElement(cx);
            if (rr.y >= 0)
            {
                ws.value[static_cast<std::size_t>(rr.yEntry)] = cy;
                elements[elementOf_[static_cast<std::size_t>(rr.yEntry)]] = clpElement(cy);
            }
            ws.rowLower[static_cast<std::size_t>(rr.row)] = lo;
            ws.rowUpper[static_cast<std::size_t>(rr.row)] = up;
            ws.model.setRowBounds(rr.row, clpBound(lo), clpBound(up));
        }
    }

    double LinearRelaxation::safeBound(int column, double sign, const Box &box, Workspace &ws) const
    {
        // For any y: c·x = yᵀ(Ax) + rᵀx with r = c − Aᵀy, and each term is bounded below by the
        // row bounds and the box (Neumaier & Shcherbina 2004).
        const double *dual = ws.model.dualRowSolution();
        std::fill(ws.reduced.begin(), ws.reduced.end(), 0.0);
        std::fill(ws.reducedAbs.begin(), ws.reducedAbs.end(), 0.0);
        ws.reduced[static_cast<std::size_t>(column)] = sign;
        double bound = 0.0;
        double error = 0.0;
        const std::size_t m = ws.rowLower.size();
        for (std::size_t r = 0; r < m; ++r)
        {
            const double y = dual[r];
            if (y == 0.0)
                continue;
            const double b = y > 0.0 ? ws.rowLower[r] : ws.rowUpper[r];
            if (!std::isfinite(b))
                continue;  // this y_r is taken as 0
            bound += y * b;
            error += std::abs(y * b);
            for (int e = rowStart_[r]; e < rowStart_[r + 1]; ++e)
            {
                const double ay = ws.value[static_cast<std::size_t>(e)] * y;
                const auto j = static_cast<std::size_t>(rowColumn_[static_cast<std::size_t>(e)]);
                ws.reduced[j] -= ay;
                ws.reducedAbs[j] += std::abs(ay);
            }
        }
        for (std::size_t j = 0; j < columns_; ++j)
        {
            const double r = ws.reduced[j];
            if (r == 0.0 && ws.reducedAbs[j] == 0.0)
                continue;
            const Interval &x = box[j];
            const double term = r > 0.0 ? r * x.lo : r < 0.0 ? r * x.hi : 0.0;
            const double slack = ws.reducedAbs[j] * magnitude(x);
            if (!std::isfinite(term) || !std::isfinite(slack))
                return -kInfinity;
            bound += term;
            error += std::abs(term) + slack;
        }
        return bound - kRounding * error - 1e-300;
    }

    bool LinearRelaxation::verifiedInfeasible(const double *ray, const Box &box, Workspace &ws) const
    {
        // Farkas: for any z, every feasible x has zᵀAx ≤ Σ z_r·(z_r > 0 ? upper_r : lower_r) and
        // zᵀAx = (Aᵀz)ᵀx ≥ Σ_j min((Aᵀz)_j l_j, (Aᵀz)_j u_j); a gap proves infeasibility. z is the
        // ray in either orientation, with the components that would multiply an infinite row
        // bound dropped (CLP's ray may carry noise there).
        const std::size_t m = ws.rowLower.size();
        for (const double orientation : {1.0, -1.0})
        {
            std::fill(ws.reduced.begin(), ws.reduced.end(), 0.0);
            std::fill(ws.reducedAbs.begin(), ws.reducedAbs.end(), 0.0);
            double rows = 0.0;
            double error = 0.0;
            for (std::size_t r = 0; r < m; ++r)
            {
                const double z = orientation * ray[r];
                if (z == 0.0 || !std::isfinite(z))
                    continue;
                const double b = z > 0.0 ? ws.rowUpper[r] : ws.rowLower[r];
                if (!std::isfinite(b))
                    continue;
                rows += z * b;
                error += std::abs(z * b);
                for (int e = rowStart_[r]; e < rowStart_[r + 1]; ++e)
                {
                    const double az = ws.value[static_cast<std::size_t>(e)] * z;
                    const auto j = static_cast<std::size_t>(rowColumn_[static_cast<std::size_t>(e)]);
                    ws.reduced[j] += az;
                    ws.reducedAbs[j] += std::abs(az);
                }
            }
            double columns = 0.0;
            for (std::size_t j = 0; j < columns_; ++j)
            {
                if (ws.reducedAbs[j] == 0.0)
                    continue;
                const double a = ws.reduced[j];
                const double term = a > 0.0 ? a * box[j].lo : a < 0.0 ? a * box[j].hi : 0.0;
                columns += term;
                error += std::abs(term) + ws.reducedAbs[j] * magnitude(box[j]);
            }
            if (!std::isfinite(columns) || !std::isfinite(error))
                continue;
            if (rows + kRounding * error + 1e-300 < columns)
                return true;
        }
        return false;
    }

    bool LinearRelaxation::provenInfeasible(const Box &box, Workspace &ws) const
    {
        const auto verified = [&]
        {
            double *ray = ws.model.infeasibilityRay();
            const bool proven = ray != nullptr && verifiedInfeasible(ray, box, ws);
            delete[] ray;
            return proven;
        };
        if (verified())
            return true;
        // The ray of a warm-started re-solve is not always a certificate; the ray of a cold
        // dual simplex on a fresh copy (current box and rows) is, in practice.
        ws.model = *template_;
        ws.model.setLogLevel(0);
        for (std::size_t j = 0; j < columns_; ++j)
            ws.model.setColumnBounds(static_cast<int>(j), clpBound(box[j].lo), clpBound(box[j].hi));
        buildRows(box, allRows_, ws);
        ws.model.dual();
        ++ws.counters.lpsSolved;
        return ws.model.status() == 1 && verified();
    }

    Contraction LinearRelaxation::contract(Box &box, ContractorWorkspace &workspace) const
    {
        auto &ws = static_cast<Workspace &>(workspace);
        // A fresh copy of the template (and the given start basis): the result depends on the box
        // and the basis alone, not on the boxes this workspace (thread) processed before.
        ws.model = *template_;
        ws.model.setLogLevel(0);
        if (!ws.start.empty())
            ws.model.copyinStatus(ws.start.data());
        std::copy(rowValue_.begin(), rowValue_.end(), ws.value.begin());
        std::copy(rowLower_.begin(), rowLower_.end(), ws.rowLower.begin());
        std::copy(rowUpper_.begin(), rowUpper_.end(), ws.rowUpper.begin());
        for (std::size_t j = 0; j < columns_; ++j)
        {
            ws.model.setColumnBounds(static_cast<int>(j), clpBound(box[j].lo), clpBound(box[j].hi));
            ws.builtWidth[j] = box[j].width();
            // A thin side is left alone, and so is one already narrower than minWidth.
            const bool thin = !(box[j].width() > 1e-12 * std::max(1.0, magnitude(box[j]))) || box[j].width() <= options_.minWidth;
            // A bound whose LP stalled in the previous pass over this box sits this pass out.
            ws.skipLower[j] = thin || (ws.resume && ws.stalledLower[j]);
            ws.skipUpper[j] = thin || (ws.resume && ws.stalledUpper[j]);
            ws.stalledLower[j] = 0;
            ws.stalledUpper[j] = 0;
        }
        buildRows(box, allRows_, ws);

        const Contraction result = shrink(box, ws);
        const std::size_t basisSize = columns_ + rowLower_.size();
        if (ws.model.statusArray() != nullptr)
            ws.final.assign(ws.model.statusArray(), ws.model.statusArray() + basisSize);
        else
            ws.final.clear();
        return result;
    }

    LinearRelaxation::Step LinearRelaxation::solve(int column, double sign, bool dual, Box &box, Workspace &ws) const
    {
        // CLP keeps its work areas and factorization between the LPs of one call (option 1);
        // after an objective change alone the primal simplex restarts from the old
        // factorization (option 2), after a change of rows or bounds the dual simplex does.
        if (dual)
            ws.model.dual(0, 1);
        else
            ws.model.primal(0, 3);
        ++ws.counters.lpsSolved;
        ws.counters.iterations += ws.model.getIterationCount();
        const int status = ws.model.status();
        if (status == 1)
        {
            if (provenInfeasible(box, ws))
            {
                ++ws.counters.infeasible;
                return Step::Empty;
            }
            ++ws.counters.unverified;
            return Step::Doubtful;
        }
        if (status != 0)
        {
            ++ws.counters.lpsFailed;
            return Step::Failed;
        }
        Interval &x = box[static_cast<std::size_t>(column)];
        const double bound = safeBound(column, sign, box, ws);
        const double gain = sign > 0.0 ? bound - x.lo : x.hi + bound;
        (sign > 0.0 ? ws.stalledLower : ws.stalledUpper)[static_cast<std::size_t>(column)] =
            !(gain >= options_.stallTolerance * x.width());
        Step step = Step::Solved;
        if (sign > 0.0)
        {
            if (bound > x.hi)
                return Step::Empty;  // every point of the relaxation has x > hi
            if (bound > x.lo)
            {
                x.lo = bound;
                step = Step::Tightened;
            }
        }
        else
        {
            if (-bound < x.lo)
                return Step::Empty;
            if (-bound < x.hi)
            {
                x.hi = -bound;
                step = Step::Tightened;
            }
        }
        // A bound already attained (nearly) by this LP point cannot move much: skip it.
        const double *point = ws.model.primalColumnSolution();
        for (int k : shrunk_)
        {
            const auto kk = static_cast<std::size_t>(k);
            const double tolerance = options_.skipTolerance * box[kk].width();
            if (point[k] <= box[kk].lo + tolerance)
                ws.skipLower[kk] = 1;
            if (point[k] >= box[kk].hi - tolerance)
                ws.skipUpper[kk] = 1;
        }
        return step;
    }

    Contraction LinearRelaxation::shrink(Box &box, Workspace &ws) const
    {
        bool changed = false;
        bool resolveDual = true;  // rows or bounds changed since the last solve
        int objective = -1;
        const double *point = nullptr;  // the last LP point, null before the first optimum
        while (true)
        {
            // The next LP: the pending bound (LP1 of x_j: its lower bound, LP2: its upper bound)
            // nearest, relative to the width, to the last LP point, so that the warm-started
            // simplex has the shortest way to go; the first pending one before any optimum.
            int j = -1;
            double sign = 1.0;
            double nearest = kInfinity;
            for (int k : shrunk_)
            {
                const auto kk = static_cast<std::size_t>(k);
                const Interval &x = box[kk];
                for (const double s : {1.0, -1.0})
                {
                    if (s > 0.0 ? ws.skipLower[kk] : ws.skipUpper[kk])
                        continue;
                    const double distance = point == nullptr ? 0.0 : (s > 0.0 ? point[k] - x.lo : x.hi - point[k]) / x.width();
                    if (distance < nearest)
                    {
                        nearest = distance;
                        j = k;
                        sign = s;
                    }
                }
                if (point == nullptr && j >= 0)
                    break;
            }
            if (j < 0)
                break;
            const auto jj = static_cast<std::size_t>(j);
            // Solved once, whatever the outcome: a failed LP is not retried in this call.
            (sign > 0.0 ? ws.skipLower[jj] : ws.skipUpper[jj]) = 1;
            // LP1 (sign +1) minimises x_j, LP2 (sign −1) minimises −x_j.
            if (objective >= 0)
                ws.model.setObjectiveCoefficient(objective, 0.0);
            ws.model.setObjectiveCoefficient(j, sign);
            objective = j;
            const Step step = solve(j, sign, resolveDual, box, ws);
            if (step == Step::Empty)
                return Contraction::Empty;
            if (step == Step::Doubtful)  // keep the box as it is now, stop relying on this model
                return changed ? Contraction::Contracted : Contraction::Unchanged;
            changed = changed || step == Step::Tightened;
            resolveDual = step == Step::Failed;
            point = step == Step::Failed ? nullptr : ws.model.primalColumnSolution();
            // CUIK's progressive tightening: rebuild the rows of x_j once it has shrunk enough.
            const Interval &xj = box[jj];
            if (xj.width() < (1.0 - options_.rebuildRatio) * ws.builtWidth[jj])
            {
                ws.model.setColumnBounds(j, clpBound(xj.lo), clpBound(xj.hi));
                buildRows(box, relaxationOf_[jj], ws);
                ws.builtWidth[jj] = xj.width();
                resolveDual = true;
            }
        }
        return changed ? Contraction::Contracted : Contraction::Unchanged;
    }
}
