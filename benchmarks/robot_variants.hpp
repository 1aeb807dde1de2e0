#pragma once
// Scene variants for the scaling benchmarks: the paper robot with N links per hind leg, built
// programmatically as a RobotModel (no URDF), everything else of the scene kept.

#include "castor/scene/scene.hpp"

namespace castor::bench {

/// The scene with each hind leg (the chain from the body to a foot: hip, knee, ankle) replaced by
/// `links_per_leg` links, the foot last. The N - 1 links before the foot share the thigh and calf:
/// equal lengths summing to thigh + calf, equal shares of their mass and displaced volume, the
/// same radius of gyration as the thigh, centre of mass and of buoyancy at the same fraction of
/// the length as in the thigh. The first joint moves as the hip, the last as the ankle, and the
/// N - 2 between share the knee's offset and amplitude equally, so the total bend is the knee's.
/// links_per_leg = 3 gives back the paper leg's joints, names and gait (link lengths averaged).
/// Throws std::invalid_argument for links_per_leg < 3 or a foot whose chain is not three joints
/// along one straight line.
scene::Scene withLinksPerHindLeg(const scene::Scene& base, int links_per_leg);

}  // namespace castor::bench
