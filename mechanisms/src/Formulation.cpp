#include "singularis/mechanisms/Formulation.h"
#include "singularis/mechanisms/Hexapod.h"

#include <atomic>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/QR>

namespace singularis::mechanisms
{
    Eigen::MatrixXd VelocityEquation::evaluate(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        Eigen::MatrixXd L;
        evaluate(q, L);
        return L;
    }

    void VelocityEquation::evaluate(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::MatrixXd &L) const
    {
        std::shared_ptr<const solver::ExpressionTape> tape = std::atomic_load(&tape_);
        if (!tape)
        {
            tape = std::make_shared<const solver::ExpressionTape>(entries);
            std::atomic_store(&tape_, tape);
        }
        thread_local std::vector<double> buffer;
        if (buffer.size() < tape->scratchSize() + entries.size())
            buffer.resize(tape->scratchSize() + entries.size());
        double *values = buffer.data() + tape->scratchSize();
        tape->evaluate(q.data(), values, buffer.data());
        L.resize(rows, cols);
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c)
                L(r, c) = values[static_cast<std::size_t>(r) * cols + c];
    }

    std::vector<int> VelocityEquation::yColumns() const
    {
        std::vector<int> y = outputColumns;
        y.insert(y.end(), passiveColumns.begin(), passiveColumns.end());
        return y;
    }

    std::vector<int> VelocityEquation::zColumns() const
    {
        std::vector<int> z = inputColumns;
        z.insert(z.end(), passiveColumns.begin(), passiveColumns.end());
        return z;
    }

    int Formulation::coordinateIndex(const std::string &coordinateName) const
    {
        for (std::size_t i = 0; i < coordinates_.size(); ++i)
            if (coordinates_[i].name == coordinateName)
                return static_cast<int>(i);
        return -1;
    }

    std::vector<std::string> Formulation::inputNames() const
    {
        std::vector<std::string> names;
        for (const auto &c : coordinates_)
            if (c.isInput)
                names.push_back(c.name);
        return names;
    }

    std::vector<std::string> Formulation::outputNames() const
    {
        std::vector<std::string> names;
        for (const auto &c : coordinates_)
            if (c.isOutput)
                names.push_back(c.name);
        return names;
    }

    bool Formulation::hasInputs() const
    {
        return !velocity_.inputColumns.empty();
    }

    bool Formulation::hasOutputs() const
    {
        return !velocity_.outputColumns.empty();
    }

    Eigen::Vector3d tiltTorsionAngles(const Eigen::Matrix3d &R)
    {
        const double theta = std::acos(std::clamp(R(2, 2), -1.0, 1.0));
        if (std::sin(theta) < 1e-12)
        {
            // θ = 0 (or π): the azimuth is undefined; take φ = 0 so that R = Rz(σ) Ry(θ).
            const double sigma = std::atan2(R(1, 0), R(0, 0) * (R(2, 2) >= 0 ? 1.0 : -1.0));
            return {0.0, theta, sigma};
        }
        const double phi = std::atan2(R(1, 2), R(0, 2));
        const double gamma = std::atan2(R(2, 1), -R(2, 0));
        return {phi, theta, wrapAngle(phi + gamma)};
    }

    Eigen::Matrix3d tiltTorsionRotation(double phi, double theta, double sigma)
    {
        return (Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(sigma - phi, Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    }

    double Formulation::coordinateValue(int index, const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        const NamedCoordinate &c = coordinates_[index];
        switch (c.type)
        {
            case NamedCoordinate::Type::Value:
                return c.value.evaluate(q.data());
            case NamedCoordinate::Type::Angle:  // atan2 gives −π for a sine of −0: (−π, π] as documented
                return wrapAngle(std::atan2(c.sine.evaluate(q.data()), c.cosine.evaluate(q.data())));
            case NamedCoordinate::Type::Orientation:
            {
                Eigen::Matrix3d R;
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j)
                        R(i, j) = outputRotation_[i][j].evaluate(q.data());
                return tiltTorsionAngles(R)[c.orientationComponent];
            }
        }
        return 0.0;
    }

    std::map<std::string, double> Formulation::coordinateValues(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                                bool outputs) const
    {
        std::map<std::string, double> values;
        for (std::size_t i = 0; i < coordinates_.size(); ++i)
            if (coordinates_[i].isOutput == outputs)
                values[coordinates_[i].name] = coordinateValue(static_cast<int>(i), q);
        return values;
    }

    bool Formulation::onFixedBranch(const std::map<std::string, double> &values,
                                    const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        for (const solver::Expression &g : fixingBranches(values))
            if (!(g.evaluate(q.data()) >= 0.0))
                return false;
        return true;
    }

    std::vector<solver::Expression> Formulation::fixingEquations(const std::map<std::string, double> &values) const
    {
        std::vector<solver::Expression> equations;
        double orientation[3] = {0.0, 0.0, 0.0};
        int orientationGiven = 0;
        for (const auto &[coordinateName, target] : values)
        {
            const int index = coordinateIndex(coordinateName);
            if (index < 0)
                throw std::invalid_argument("unknown coordinate '" + coordinateName + "'");
            const NamedCoordinate &c = coordinates_[index];
            switch (c.type)
            {
                case NamedCoordinate::Type::Value:
                    equations.push_back(c.value - target);
                    break;
                case NamedCoordinate::Type::Angle:
                    // sin(θ − θ*) = 0: one equation, so Φ stays of full rank.
                    equations.push_back(c.sine * std::cos(target) - c.cosine * std::sin(target));
                    break;
                case NamedCoordinate::Type::Orientation:
                    orientation[c.orientationComponent] = target;
                    ++orientationGiven;
                    break;
            }
        }
        if (orientationGiven != 0 && orientationGiven != 3)
            throw std::invalid_argument("the orientation angles phi, theta and sigma of a spatial pose output "
                                        "must be given together");
        if (orientationGiven == 3)
        {
            // R*^T R = I near the target: its skew part vanishes (three independent equations).
            const Eigen::Matrix3d target = tiltTorsionRotation(orientation[0], orientation[1], orientation[2]);
            solver::Expression M[3][3];
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    for (int k = 0; k < 3; ++k)
                        M[i][j] = M[i][j] + target(k, i) * outputRotation_[k][j];
            equations.push_back(M[2][1] - M[1][2]);
            equations.push_back(M[0][2] - M[2][0]);
            equations.push_back(M[1][0] - M[0][1]);
        }
        return equations;
    }

    std::vector<solver::Expression> Formulation::fixingBranches(const std::map<std::string, double> &values) const
    {
        fixingEquations(values);  // the same names, and a complete orientation
        std::vector<solver::Expression> inequalities;
        double orientation[3] = {0.0, 0.0, 0.0};
        bool orientationGiven = false;
        for (const auto &[coordinateName, target] : values)
        {
            const NamedCoordinate &c = coordinates_[coordinateIndex(coordinateName)];
            if (c.type == NamedCoordinate::Type::Angle)
                inequalities.push_back(c.cosine * std::cos(target) + c.sine * std::sin(target));  // cos(θ − θ*) ≥ 0
            if (c.type == NamedCoordinate::Type::Orientation)
            {
                orientation[c.orientationComponent] = target;
                orientationGiven = true;
            }
        }
        if (orientationGiven)
        {
            // tr(R*ᵀR) − 1 = 2 cos(angle of R*ᵀR) ≥ 0: not a half-turn away from R*.
            const Eigen::Matrix3d target = tiltTorsionRotation(orientation[0], orientation[1], orientation[2]);
            solver::Expression trace(-1.0);
            for (int i = 0; i < 3; ++i)
                for (int k = 0; k < 3; ++k)
                    trace = trace + target(k, i) * outputRotation_[k][i];
            inequalities.push_back(trace);
        }
        return inequalities;
    }

    int Formulation::reduceVelocityRows(const Eigen::Ref<const Eigen::VectorXd> &q)
    {
        if (velocity_.rows == 0)
            return 0;  // an open chain without outputs: no loop equations to reduce
        const Eigen::MatrixXd L = velocity_.evaluate(q);
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(L.transpose());
        qr.setThreshold(1e-9);
        const int rank = static_cast<int>(qr.rank());
        if (rank == velocity_.rows)
            return 0;
        std::vector<int> keep;
        for (int i = 0; i < rank; ++i)
            keep.push_back(qr.colsPermutation().indices()[i]);
        std::sort(keep.begin(), keep.end());
        std::vector<solver::Expression> entries;
        for (int r : keep)
            for (int c = 0; c < velocity_.cols; ++c)
                entries.push_back(velocity_.at(r, c));
        const int removed = velocity_.rows - rank;
        velocity_.entries = std::move(entries);
        velocity_.rows = rank;
        velocity_.invalidate();
        return removed;
    }
}
