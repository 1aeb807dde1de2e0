#pragma once
// The solids castor's CFD cases are made of: its canonical validation bodies, made here (a sphere,
// a square plate normal to the stream), and the robot's hull, read from the mesh of the root
// link's visual in the robot's URDF (the same file the buoyancy is computed from, physics.md §4.3).

#include <string>

#include "castor/cfd/cfd_case.hpp"
#include "castor/robot/robot_model.hpp"

namespace castor::cfd {

/// A sphere of `diameter_m` centred at the origin: a UV sphere of 48 x 96 facets (the facets'
/// chords are 0.05 % of the radius inside it). Reference length the diameter, area pi d^2 / 4.
BodyGeometry sphereBody(double diameter_m);

/// A square plate `side_m` wide, `thickness_m` thick, its faces normal to x, centred at the
/// origin; sharp edges. Reference length the side, area side^2.
BodyGeometry plateBody(double side_m, double thickness_m);
/// A rectangular plate, `width_m` along y, `length_m` along z, `thickness_m` along x (its normal),
/// centred at the origin; sharp edges. Reference length the shorter side (the a of the
/// rectangular plate's added-mass table), area width x length.
BodyGeometry rectangularPlateBody(double width_m, double length_m, double thickness_m);
/// That plate placed at a pose: its centre at p_B, its normal, width and length axes the columns
/// of R_B (a web in its first pose along the gait, web_trajectory.hpp); moments about moment_point_B.
BodyGeometry placedPlateBody(double width_m, double length_m, double thickness_m, const Vec3& p_B, const Mat3& R_B,
                             const Vec3& moment_point_B, const std::string& source);

/// The hull: the mesh of the root link's visual, placed by the visual's origin in the link frame
/// (the body frame B); moments about B's origin. Reference length its extent along x, area its
/// frontal area (the projection on the y-z plane, the sum of n_x A over the facets facing +x: exact
/// for a convex hull). InputError naming the URDF if the root link has no mesh visual, or the mesh
/// if it is not closed.
BodyGeometry hullBody(const robot::RobotModel& robot);

}  // namespace castor::cfd
