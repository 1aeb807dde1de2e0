#pragma once
// Trim ballast (physics.md 4.7): a weight or a float carried by the body, applied to the scene's
// robot model and the body's buoyancy so that the reference and the theory, which both read
// them, see the same robot.

#include "castor/mesh/mesh_cache.hpp"
#include "castor/scene/scene.hpp"

namespace castor::scene {

/// The body's inertial with a point mass m at p_B added: mass, centre of mass and inertia about
/// the new centre (parallel-axis theorem). m >= 0.
robot::Inertial addPointMass(const robot::Inertial& body, double mass_kg, const Vec3& p_B);

/// The body's buoyancy with a volume V centred at p_B added (volume-weighted centre).
LinkBuoyancy addVolume(const LinkBuoyancy& body, double volume_m3, const Vec3& p_B);

/// The axis-aligned box, body frame, around the body link's first mesh visual (the hull): where
/// ballast can be carried. False if the body has no mesh visual. The mesh is read through `meshes`
/// if given.
bool hullBounds(const robot::RobotModel& model, Vec3& lo_B, Vec3& hi_B, mesh::MeshCache* meshes = nullptr);

/// Replaces the scene's ballast by `b`: the body's inertial and buoyancy become the unballasted
/// ones plus `b` (a weight adds mass, a float adds displaced volume |m| / density).
void setBallast(Scene& scene, const Ballast& b);

}  // namespace castor::scene
