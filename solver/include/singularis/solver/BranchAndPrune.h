#pragma once

#include <atomic>
#include <functional>
#include <limits>

#include "singularis/solver/BoxSet.h"
#include "singularis/solver/System.h"

namespace singularis::solver
{
    /** Parameters of Algorithm 3.1. */
    struct BranchAndPruneOptions
    {
        double sigma = 0.05;  ///< σ: a box whose widest side (auxiliaries excepted) is ≤ σ is a solution box
        double rho = 0.9;     ///< ρ: shrinking repeats while the volume ratio stays ≤ ρ
        unsigned threads = 1; ///< work-queue threads (Sect. 3.3.4); the solution set is identical for any N
        double timeLimit = std::numeric_limits<double>::infinity();  ///< seconds
        long maxBoxes = 0;    ///< bound on boxes processed; 0: none
        bool smear = false;   ///< bisect the dimension of largest smear instead of the widest
        const std::atomic<bool> *interrupt = nullptr;  ///< set to stop early, keeping what was found
        /** Called from the driver about every `progressInterval` seconds with the counters and the
            number of pending boxes (the CLI prints them on stderr). */
        std::function<void(const SolverStats &, long pending)> progress;
        double progressInterval = 0.5;
        bool linearRelaxation = true;  ///< shrink with the LP relaxation after HC4 (else HC4 alone)
        bool certify = true;           ///< run the Newton certification on every solution box
        int lpIterationLimit = 10000;  ///< simplex iterations per LP; a stopped LP changes nothing
        /** LP1/LP2 skip a variable narrower than lpWidthRatio·σ: shrinking it cannot make the box a
            solution box sooner. On the double butterfly curve this halves the LPs with the same
            solution boxes (up to 1%); at 0.8 and above the solution boxes start to multiply. 0:
            shrink every variable. */
        double lpWidthRatio = 0.7;
        /** Solve the reduced system of AffineElimination (the variables defined by the system's
            affine equations eliminated first), with the eliminated sides counted in the box size. */
        bool eliminateAffine = true;
    };

    /** Encloses every solution of `system` (equations and inequalities) inside its variable box by
        solution boxes of size ≤ σ (book Algorithm 3.1): the variables defined by affine equations
        are eliminated (AffineElimination, unless options.eliminateAffine is false), and the
        system is brought to the quadratic
        canonical form (3.18)–(3.20) (QuadraticForm); each box is shrunk by the interval HC4
        contractor, then repeatedly by the linear relaxation of Fig. 3.3 solved with CLP (LP1/LP2,
        LinearRelaxation) followed by HC4, while the volume ratio stays ≤ ρ and the box is wider
        than σ. A box whose widest side over the system's variables, the auxiliary ones
        (Variable::auxiliary) excepted, is ≤ σ is a solution box
        (certified by Newton, NewtonCertification.h); any other is bisected at the midpoint of its
        widest original variable (or of largest smear; when an eliminated variable is the widest,
        at the kept variable that contributes most to its side); auxiliaries are never bisected.
        The boxes returned are over all of `system`'s variables, the eliminated ones enclosed by
        interval evaluation of their definitions.

        Boxes are processed depth first by `threads` workers (Sect. 3.3.4); the outcome of a box
        depends on the box (and its parent's final LP basis) only, so the solution set is the same
        for any thread count, and it is returned sorted lexicographically by lower corner. A limit
        or the interrupt flag stops the run with stats.complete = false, keeping the solution boxes
        found. A box is never discarded unless it provably holds no solution. An exception of a
        worker is rethrown here. */
    BoxSet branchAndPrune(const System &system, const BranchAndPruneOptions &options);
}
