#pragma once
// The paper's rigid-body inertia of the whole robot about its centre of mass, body axes
// [translation, rotation] (Fossen 2011 eq. 3.44 ordering; SI units, kg and kg m^2).
//   (3-31) the full matrix as printed. It is not symmetric (K-N 0.0015, N-K 0.0019); a rigid
//          body's is. It is kept as printed because the option exists to reproduce the paper.
//   (3-32) its diagonal, the paper's "low swimming velocity" simplification.

#include "castor/core/types.hpp"

namespace castor::theory {

Mat6 paperMassMatrixFull();      // (3-31)
Mat6 paperMassMatrixDiagonal();  // (3-32)

}  // namespace castor::theory
