#include <bdpgo/solver/riemannian.hpp>

namespace bdpgo::solver {

template <int D>
RotationMatrix<D> ProjectToTangent(const RotationMatrix<D>& y, const RotationMatrix<D>& gradient) {
  const RotationMatrix<D> ytg = y.transpose() * gradient;
  return gradient - y * (0.5 * (ytg + ytg.transpose()));
}

template <int D>
RotationMatrix<D> QfRetraction(const RotationMatrix<D>& y, const RotationMatrix<D>& step) {
  // Gram–Schmidt on the columns of Y + ξ (modified, twice-stable enough for the near-orthogonal
  // matrices of a gradient step) is the Q factor with R's diagonal positive, in a few dozen flops:
  // it is half the cost of an ASAPP step otherwise.
  RotationMatrix<D> q = y + step;
  for (int k = 0; k < D; ++k) {
    for (int j = 0; j < k; ++j) q.col(k) -= q.col(j).dot(q.col(k)) * q.col(j);
    q.col(k).normalize();
  }
  return q;
}

template RotationMatrix<2> ProjectToTangent<2>(const RotationMatrix<2>&, const RotationMatrix<2>&);
template RotationMatrix<3> ProjectToTangent<3>(const RotationMatrix<3>&, const RotationMatrix<3>&);
template RotationMatrix<2> QfRetraction<2>(const RotationMatrix<2>&, const RotationMatrix<2>&);
template RotationMatrix<3> QfRetraction<3>(const RotationMatrix<3>&, const RotationMatrix<3>&);

}  // namespace bdpgo::solver
