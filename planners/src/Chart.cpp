#include "singularis/planners/Chart.h"

namespace singularis::planners
{
    Chart::Chart(Eigen::VectorXd centre, Eigen::MatrixXd basis, double radius, bool inDomain)
      : centre_(std::move(centre))
      , basis_(std::move(basis))
      , radius_(radius)
      , inDomain_(inDomain)
      , domain_(static_cast<int>(basis_.cols()), radius)
    {
    }

    std::size_t Chart::memoryBytes() const
    {
        return sizeof(Chart) + static_cast<std::size_t>(centre_.size() + basis_.size()) * sizeof(double) +
               domain_.memoryBytes() + neighbours_.capacity() * sizeof(int);
    }

    bool Chart::frontier() const
    {
        for (std::size_t i = 0; i < domain_.vertexCount(); ++i)
            if (domain_.blocked(i))
                return true;
        return false;
    }
}
