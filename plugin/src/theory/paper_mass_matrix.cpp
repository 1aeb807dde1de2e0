#include "castor/theory/paper_mass_matrix.hpp"

namespace castor::theory {

Mat6 paperMassMatrixFull() {
  Mat6 M;
  M << 4.35, 0, 0, 0, 0, 0,      //
      0, 4.35, 0, 0, 0, 0,       //
      0, 0, 4.35, 0, 0, 0,       //
      0, 0, 0, 0.21, 0, 0.0015,  //
      0, 0, 0, 0, 0.28, 0,       //
      0, 0, 0, 0.0019, 0, 0.32;
  return M;
}

Mat6 paperMassMatrixDiagonal() {
  Vec6 d;
  d << 4.35, 4.35, 4.35, 0.21, 0.28, 0.32;
  return d.asDiagonal();
}

}  // namespace castor::theory
