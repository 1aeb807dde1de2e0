#pragma once
// Private: conversions between Eigen and Bullet types (double precision on both sides).

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

#include "castor/core/types.hpp"

namespace castor::reference::bt {

inline btVector3 toBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Vec3 toEigen(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
inline btQuaternion toBt(const Quat& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
inline Quat toEigen(const btQuaternion& q) { return Quat(q.w(), q.x(), q.y(), q.z()); }
inline btQuaternion toBtQuat(const Mat3& R) { return toBt(Quat(R).normalized()); }

}  // namespace castor::reference::bt
