#include <Eigen/QR>

#include <bdpgo/solver/riemannian.hpp>

namespace bdpgo::solver {

template <int D>
RotationMatrix<D> ProjectToTangent(const RotationMatrix<D>& y, const RotationMatrix<D>& gradient) {
  const RotationMatrix<D> ytg = y.transpose() * gradient;
  return gradient - y * (0.5 * (ytg + ytg.transpose()));
}

template <int D>
RotationMatrix<D> QfRetraction(const RotationMatrix<D>& y, const RotationMatrix<D>& step) {
  const Eigen::HouseholderQR<RotationMatrix<D>> qr(y + step);
  RotationMatrix<D> q = qr.householderQ();
  const RotationMatrix<D> r = qr.matrixQR().template triangularView<Eigen::Upper>();
  // Householder QR leaves signs free: flip Q's columns where R's diagonal is negative.
  for (int k = 0; k < D; ++k) {
    if (r(k, k) < 0.0) q.col(k) = -q.col(k);
  }
  return q;
}

template RotationMatrix<2> ProjectToTangent<2>(const RotationMatrix<2>&, const RotationMatrix<2>&);
template RotationMatrix<3> ProjectToTangent<3>(const RotationMatrix<3>&, const RotationMatrix<3>&);
template RotationMatrix<2> QfRetraction<2>(const RotationMatrix<2>&, const RotationMatrix<2>&);
template RotationMatrix<3> QfRetraction<3>(const RotationMatrix<3>&, const RotationMatrix<3>&);

}  // namespace bdpgo::solver
