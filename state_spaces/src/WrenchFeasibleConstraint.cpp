#include "singularis/state_spaces/WrenchFeasibleConstraint.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/LU>

namespace singularis::state_spaces
{
    namespace
    {
        using mechanisms::Matrix6d;
        using mechanisms::Vector6d;

        unsigned ambient(const PoseConstraints &p)
        {
            return static_cast<unsigned>(WrenchFeasibleConstraint::kOmega + p.parameterNames.size());
        }

        unsigned coDimension(const PoseConstraints &p)
        {
            return static_cast<unsigned>(84 + p.fixed.size() + p.equations.size());
        }

        /** Widening of the domain box, as MechanismConstraint's. */
        constexpr double kDomainMargin = 1e-9;
    }

    WrenchFeasibleConstraint::WrenchFeasibleConstraint(mechanisms::Hexapod hexapod, PoseConstraints pose,
                                                       WrenchFeasibleDomain domain)
      : MinimumNormConstraint(ambient(pose), coDimension(pose), 1e-9)
      , hexapod_(std::move(hexapod))
      , pose_(std::move(pose))
      , bounds_(n_)
    {
        const int k = static_cast<int>(pose_.parameterNames.size());
        if (static_cast<int>(pose_.parameterRanges.size()) != k)
            throw std::invalid_argument("one range per pose parameter is needed");
        for (const auto &[index, value] : pose_.fixed)
            if (index < 0 || index >= 6)
                throw std::invalid_argument("a fixed pose coordinate must be one of x, y, z, phi, theta, sigma");
        for (const auto &e : pose_.equations)
        {
            std::vector<solver::Expression> row;
            for (int v : e.variables())
                if (v >= 6 + k)
                    throw std::invalid_argument("a pose equation uses an undefined variable");
            for (int v = 0; v < 6 + k; ++v)
                row.push_back(e.derivative(v));
            userDerivatives_.push_back(std::move(row));
        }
        if (!(domain.lengthMargin > 0.0) || !(domain.forceMargin > 0.0))
            throw std::invalid_argument("the length and force margins must be positive");

        // E and w0 in the wrench frame: constant (Sect. 6.5).
        Ek_ = hexapod_.wrench.shape;
        w0k_ = hexapod_.wrench.center;
        // B = Jᵀ E J grows with E and the square of the moment arms about the wrench frame's
        // origin (1e8 for the Hexacrane in mm): the rows of (6.6), homogeneous, are divided by that
        // scale so that their round-off stays below the projection tolerance and F_x stays well
        // scaled for the atlas's rank test.
        double arm = 0.0;
        for (int i = 0; i < 6; ++i)
            switch (hexapod_.wrench.frame)
            {
                case mechanisms::WrenchFrame::Base:
                    arm = std::max(arm, hexapod_.base[i].norm());
                    break;
                case mechanisms::WrenchFrame::Platform:
                    arm = std::max(arm, hexapod_.platform[i].norm());
                    break;
                case mechanisms::WrenchFrame::Com:
                    arm = std::max(arm, (hexapod_.platform[i] - hexapod_.wrench.com).norm());
                    break;
            }
        kernelScale_ = 1.0 / (Ek_.cwiseAbs().maxCoeff() * std::max(1.0, arm * arm));

        double longest = 0.0, widestForce = 0.0;
        for (int i = 0; i < 6; ++i)
        {
            longest = std::max(longest, hexapod_.lengthLimits[i].hi);
            widestForce = std::max(widestForce, hexapod_.forceLimits[i].width());
        }
        auto set = [&](int i, double lo, double hi) {
            const double margin = kDomainMargin * std::max(1.0, hi - lo);
            bounds_.setLow(i, lo - margin);
            bounds_.setHigh(i, hi + margin);
        };
        poseRanges_ = domain.pose;
        for (int c = 0; c < 6; ++c)
            set(c, domain.pose[c].lo, domain.pose[c].hi);
        for (int i = 0; i < 18; ++i)
            set(kDvec + i, -longest, longest);
        for (int i = 0; i < 6; ++i)
        {
            const solver::Interval &l = hexapod_.lengthLimits[i];
            const double m = std::min(domain.lengthMargin, 0.49 * l.width());
            set(kD + i, l.lo, l.hi);
            lengthScale_[i] = 4.0 / (l.width() * l.width());  // (6.10) divided by its largest (Δ/2)²
            set(kG + i, 0.0, 1.0 / (m * (l.width() - m)));
            set(kF0 + i, hexapod_.forceLimits[i].lo, hexapod_.forceLimits[i].hi);
            set(kS + i, 0.0, 1.0 / domain.forceMargin);
            set(kT + i, 0.0, 1.0 / domain.forceMargin);
        }
        for (int i = 0; i < 36; ++i)
            set(kV + i, -widestForce, widestForce);
        // (6.5)–(6.6) hold for v_i and −v_i; the branch of M that (6.11)–(6.12) make wrench-feasible
        // is the one with v_ii = sqrt((B⁻¹)_ii) > 0 (Sect. 6.1). Newton may land on the other.
        for (int i = 0; i < 6; ++i)
            set(kV + 7 * i, 0.0, widestForce);
        for (int j = 0; j < k; ++j)
            set(kOmega + j, pose_.parameterRanges[j].lo, pose_.parameterRanges[j].hi);

        user_.resize(6 + k);
    }

    const double *WrenchFeasibleConstraint::userVariables(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        for (int c = 0; c < 6; ++c)
            user_[c] = x[c];
        for (std::size_t j = 6; j < user_.size(); ++j)
            user_[j] = x[kOmega + static_cast<int>(j) - 6];
        return user_.data();
    }

    void WrenchFeasibleConstraint::legJacobian(const Eigen::Ref<const Eigen::VectorXd> &x, bool derivatives) const
    {
        const Eigen::Vector3d p = x.segment<3>(kP);
        const Eigen::Matrix3d R = mechanisms::tiltTorsion(x[3], x[4], x[5]);
        Eigen::Matrix3d Rk;
        Eigen::Vector3d ok;
        hexapod_.wrenchFrame(p, R, Rk, ok);
        const mechanisms::WrenchFrame frame = hexapod_.wrench.frame;
        const std::array<Eigen::Matrix3d, 3> dR = mechanisms::tiltTorsionDerivatives(x[3], x[4], x[5]);
        const Eigen::Vector3d g = frame == mechanisms::WrenchFrame::Com ? hexapod_.wrench.com : Eigen::Vector3d::Zero();
        if (derivatives)
            for (auto &m : dJ_)
                m.setZero();
        for (int i = 0; i < 6; ++i)
        {
            const Eigen::Vector3d dvec = x.segment<3>(kDvec + 3 * i);
            const double d = x[kD + i];
            const Eigen::Vector3d u = dvec / d;  // the line of leg i, from A_i to B_i
            const Eigen::Vector3d r = p + R * hexapod_.platform[i] - ok;
            auto column = [&](const Eigen::Vector3d &du) {
                Vector6d c;
                c.head<3>() = Rk.transpose() * du;
                c.tail<3>() = Rk.transpose() * r.cross(du);
                return c;
            };
            J_.col(i) = column(u);
            if (!derivatives)
                continue;
            for (int c = 0; c < 3; ++c)
                dJ_[kDvec + 3 * i + c].col(i) = column(Eigen::Vector3d::Unit(c) / d);
            dJ_[kD + i].col(i) = column(-dvec / (d * d));
            if (frame == mechanisms::WrenchFrame::Base)  // r = p + R b_i: ∂r/∂p_j = e_j
                for (int j = 0; j < 3; ++j)
                    dJ_[kP + j].col(i).tail<3>() = Eigen::Vector3d::Unit(j).cross(u);
            for (int j = 0; j < 3; ++j)
            {
                const Eigen::Vector3d dr = dR[j] * (hexapod_.platform[i] - g);
                Vector6d c;
                c.head<3>() = Eigen::Vector3d::Zero();
                c.tail<3>() = Rk.transpose() * dr.cross(u);
                if (frame == mechanisms::WrenchFrame::Platform)  // R_k = R turns too
                {
                    c.head<3>() += dR[j].transpose() * u;
                    c.tail<3>() += dR[j].transpose() * r.cross(u);
                }
                dJ_[kPsi + j].col(i) = c;
            }
        }
    }

    Matrix6d WrenchFeasibleConstraint::wrenchJacobian(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        legJacobian(x, false);
        return J_;
    }

    void WrenchFeasibleConstraint::function(const Eigen::Ref<const Eigen::VectorXd> &x,
                                            Eigen::Ref<Eigen::VectorXd> out) const
    {
        const Eigen::Vector3d p = x.segment<3>(kP);
        const Eigen::Matrix3d R = mechanisms::tiltTorsion(x[3], x[4], x[5]);
        for (int i = 0; i < 6; ++i)
        {
            const Eigen::Vector3d dvec = x.segment<3>(kDvec + 3 * i);
            const double d = x[kD + i];
            const solver::Interval &l = hexapod_.lengthLimits[i];
            out.segment<3>(3 * i) = dvec - (p + R * hexapod_.platform[i] - hexapod_.base[i]);  // (6.1)
            out[18 + i] = d * d - dvec.squaredNorm();                                           // (6.2)
            out[24 + i] = ((d - l.lo) * (l.hi - d) * x[kG + i] - 1.0) * lengthScale_[i];       // (6.10)
        }
        legJacobian(x, false);
        const Vector6d f0 = x.segment<6>(kF0);
        out.segment<6>(30) = J_ * f0 - w0k_;  // (6.4)
        for (int i = 0; i < 6; ++i)
        {
            // B v = Jᵀ E (J v), never B itself: B's entries are large (the square of the moment
            // arms) and cancel in B v, while J v is small and accurate.
            const Vector6d v = x.segment<6>(kV + 6 * i);
            const Vector6d Jv = J_ * v;
            const Vector6d EJv = Ek_ * Jv;
            const Vector6d Bv = J_.transpose() * EJv;
            const int row = 36 + 6 * i;
            out[row] = Jv.dot(EJv) - 1.0;  // (6.5): vᵀ B v
            for (int j = 0, r = row + 1; j < 6; ++j)
                if (j != i)
                    out[r++] = kernelScale_ * Bv[j];  // (6.6)
            const double vii = v[i];
            const solver::Interval &f = hexapod_.forceLimits[i];
            out[72 + i] = (f0[i] - vii - f.lo) * x[kS + i] - 1.0;  // (6.11)
            out[78 + i] = (f.hi - f0[i] - vii) * x[kT + i] - 1.0;  // (6.12)
        }
        int row = 84;
        for (const auto &[index, value] : pose_.fixed)
            out[row++] = x[index] - value;  // (6.14)
        if (!pose_.equations.empty())
        {
            const double *u = userVariables(x);
            for (const auto &e : pose_.equations)
                out[row++] = e.evaluate(u);  // (6.15)
        }
    }

    void WrenchFeasibleConstraint::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                            Eigen::Ref<Eigen::MatrixXd> out) const
    {
        out.setZero();
        const std::array<Eigen::Matrix3d, 3> dR = mechanisms::tiltTorsionDerivatives(x[3], x[4], x[5]);
        for (int i = 0; i < 6; ++i)
        {
            const Eigen::Vector3d dvec = x.segment<3>(kDvec + 3 * i);
            const double d = x[kD + i];
            const solver::Interval &l = hexapod_.lengthLimits[i];
            // (6.1)
            out.block<3, 3>(3 * i, kDvec + 3 * i).setIdentity();
            out.block<3, 3>(3 * i, kP) = -Eigen::Matrix3d::Identity();
            for (int j = 0; j < 3; ++j)
                out.block<3, 1>(3 * i, kPsi + j) = -dR[j] * hexapod_.platform[i];
            // (6.2)
            out(18 + i, kD + i) = 2.0 * d;
            out.block<1, 3>(18 + i, kDvec + 3 * i) = -2.0 * dvec.transpose();
            // (6.10)
            out(24 + i, kD + i) = ((l.hi - d) - (d - l.lo)) * x[kG + i] * lengthScale_[i];
            out(24 + i, kG + i) = (d - l.lo) * (l.hi - d) * lengthScale_[i];
        }

        legJacobian(x, true);
        const Vector6d f0 = x.segment<6>(kF0);
        const Matrix6d EJ = Ek_ * J_;
        const Matrix6d B = J_.transpose() * EJ;
        // (6.4): ∂(J f0) = ∂J f0, and J with respect to f0.
        out.block<6, 6>(30, kF0) = J_;
        for (int k = 0; k < 30; ++k)
            out.block<6, 1>(30, k) = dJ_[k] * f0;
        // (6.5)–(6.6): ∂(vᵀBv) = 2 (∂J v)ᵀ E J v and ∂(B v) = ∂Jᵀ E J v + Jᵀ E ∂J v.
        for (int i = 0; i < 6; ++i)
        {
            const Vector6d v = x.segment<6>(kV + 6 * i);
            const Vector6d EJv = Ek_ * (J_ * v);
            const int row = 36 + 6 * i;
            out.block<1, 6>(row, kV + 6 * i) = 2.0 * (J_.transpose() * EJv).transpose();
            for (int k = 0; k < 30; ++k)
            {
                const Vector6d dJv = dJ_[k] * v;
                const Vector6d dBv = dJ_[k].transpose() * EJv + EJ.transpose() * dJv;
                out(row, k) = 2.0 * dJv.dot(EJv);
                for (int j = 0, r = row + 1; j < 6; ++j)
                    if (j != i)
                        out(r++, k) = kernelScale_ * dBv[j];
            }
            for (int j = 0, r = row + 1; j < 6; ++j)
                if (j != i)
                    out.block<1, 6>(r++, kV + 6 * i) = kernelScale_ * B.row(j);
            // (6.11)–(6.12)
            const solver::Interval &f = hexapod_.forceLimits[i];
            const double vii = v[i];
            out(72 + i, kF0 + i) = x[kS + i];
            out(72 + i, kV + 6 * i + i) = -x[kS + i];
            out(72 + i, kS + i) = f0[i] - vii - f.lo;
            out(78 + i, kF0 + i) = -x[kT + i];
            out(78 + i, kV + 6 * i + i) = -x[kT + i];
            out(78 + i, kT + i) = f.hi - f0[i] - vii;
        }
        int row = 84;
        for (const auto &[index, value] : pose_.fixed)
            out(row++, index) = 1.0;  // (6.14): a row of I_6
        if (!pose_.equations.empty())
        {
            const double *u = userVariables(x);
            for (const auto &derivatives : userDerivatives_)
            {
                for (int v = 0; v < static_cast<int>(derivatives.size()); ++v)
                    out(row, v < 6 ? v : kOmega + v - 6) = derivatives[v].evaluate(u);
                ++row;
            }
        }
    }

    std::optional<Eigen::VectorXd> WrenchFeasibleConstraint::lift(const Vector6d &pose, const Eigen::VectorXd &omega) const
    {
        if (omega.size() != static_cast<Eigen::Index>(pose_.parameterNames.size()))
            throw std::invalid_argument("one value per pose parameter is needed");
        Eigen::VectorXd x = Eigen::VectorXd::Zero(n_);
        x.head<6>() = pose;
        x.tail(omega.size()) = omega;
        const Eigen::Matrix<double, 3, 6> legs = hexapod_.legVectors(pose);
        for (int i = 0; i < 6; ++i)
        {
            const solver::Interval &l = hexapod_.lengthLimits[i];
            const double d = legs.col(i).norm();
            x.segment<3>(kDvec + 3 * i) = legs.col(i);
            x[kD + i] = d;
            x[kG + i] = 1.0 / ((d - l.lo) * (l.hi - d));
        }
        legJacobian(x, false);
        const Eigen::PartialPivLU<Matrix6d> lu(J_);
        if (!(std::abs(lu.determinant()) > 0.0))
            return std::nullopt;
        const Vector6d f0 = lu.solve(w0k_);
        // B⁻¹ = J⁻¹ E⁻¹ J⁻ᵀ; v_i = B⁻¹ e_i / sqrt((B⁻¹)_ii).
        const Matrix6d Jinv = lu.inverse();
        const Matrix6d Binv = Jinv * Ek_.inverse() * Jinv.transpose();
        x.segment<6>(kF0) = f0;
        for (int i = 0; i < 6; ++i)
        {
            const double vii = std::sqrt(Binv(i, i));
            x.segment<6>(kV + 6 * i) = Binv.col(i) / vii;
            const solver::Interval &f = hexapod_.forceLimits[i];
            x[kS + i] = 1.0 / (f0[i] - vii - f.lo);
            x[kT + i] = 1.0 / (f.hi - f0[i] - vii);
        }
        for (int i = 0; i < 6; ++i)
            if (!(x[kG + i] > 0.0) || !(x[kS + i] > 0.0) || !(x[kT + i] > 0.0) || !x.allFinite())
                return std::nullopt;
        return x;
    }

    int WrenchFeasibleConstraint::firstOutsideDomain(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        for (int i = 0; i < static_cast<int>(n_); ++i)
            if (!(x[i] >= bounds_.low[i] && x[i] <= bounds_.high[i]))
                return i;
        return -1;
    }

    bool WrenchFeasibleConstraint::inDomain(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        return firstOutsideDomain(x) < 0;
    }

    std::string WrenchFeasibleConstraint::domainViolation(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        const int i = firstOutsideDomain(x);
        if (i < 0)
            return {};
        std::ostringstream s;
        const auto range = [&s](const solver::Interval &r) { s << " outside its range [" << r.lo << ", " << r.hi << "]"; };
        const int leg = (i - kD) % 6 + 1;  // in the blocks of six per leg from kD on
        if (i < 6)
        {
            s << mechanisms::kPoseCoordinateNames[static_cast<std::size_t>(i)] << " = " << x[i];
            range(poseRanges_[static_cast<std::size_t>(i)]);
            if (i == 3)
                s << " (the azimuth lies in [0, pi], Sect. 6.4.1: (phi + pi, -theta) is the same rotation)";
        }
        else if (i >= kOmega)
        {
            const auto j = static_cast<std::size_t>(i - kOmega);
            s << "the parameter " << pose_.parameterNames[j] << " = " << x[i];
            range(pose_.parameterRanges[j]);
        }
        else if (i >= kD && i < kG)
            s << "leg " << leg << "'s length " << x[i] << " is outside its limits";
        else if (i >= kG && i < kF0)
            s << "leg " << leg << "'s length " << x[kD + leg - 1] << " is closer to a limit than 'length_margin'";
        else if (i >= kF0 && i < kV)
            s << "leg " << leg << "'s force " << x[i] << " (at the wrench centre) is outside its limits";
        else if (i >= kS && i < kT)
            s << "leg " << leg << "'s force range reaches nearer its lower limit than 'force_margin'";
        else if (i >= kT && i < kOmega)
            s << "leg " << leg << "'s force range reaches nearer its upper limit than 'force_margin'";
        else
            s << "variable " << i << " = " << x[i] << " of (6.13)";
        return s.str();
    }

    std::shared_ptr<ompl::base::RealVectorStateSpace> WrenchFeasibleConstraint::createAmbientSpace() const
    {
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(n_);
        space->setBounds(bounds_);
        return space;
    }
}
