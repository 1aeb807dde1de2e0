#include "robot_variants.hpp"

#include <stdexcept>
#include <string>

namespace castor::bench {

namespace {

bool isPureTranslation(const robot::Pose& T) { return T.linear().isIdentity(1e-12); }

}  // namespace

scene::Scene withLinksPerHindLeg(const scene::Scene& base, int links_per_leg) {
  if (links_per_leg < 3) throw std::invalid_argument("withLinksPerHindLeg: need at least 3 links per leg (thigh, calf, foot)");
  const robot::RobotModel& old = base.robot;
  const int n = links_per_leg;

  // Which foot's leg each old joint belongs to (-1: not a hind leg).
  std::vector<int> leg_foot(old.numJoints(), -1);
  for (std::size_t k = 0; k < base.feet.size(); ++k) {
    const std::vector<int> chain = old.chainTo(base.feet[k].link);
    if (chain.size() != 3) throw std::invalid_argument("withLinksPerHindLeg: foot chain is not hip, knee, ankle");
    for (int j : chain) leg_foot[static_cast<std::size_t>(j)] = static_cast<int>(k);
  }

  scene::Scene sc = base;
  sc.limb_drag_segments.clear();  // rebuilt below with the new link indices
  auto limbDragOf = [&](int old_link) -> const scene::LimbDragSpec* {
    for (const scene::LimbDragSpec& l : base.limb_drag_segments)
      if (l.link == old_link) return &l;
    return nullptr;
  };
  robot::RobotModel& m = sc.robot;
  m.name = old.name + "_" + std::to_string(n) + "_links_per_leg";
  m.links.assign(1, old.links[0]);
  m.joints.clear();
  sc.joint_motions.clear();
  sc.link_buoyancy.assign(1, base.link_buoyancy[0]);
  std::vector<int> new_link(old.links.size(), -1);
  new_link[0] = 0;

  // Appends a link with its parent joint, gait motion and buoyancy; returns the new link index.
  auto add = [&](robot::Link link, robot::Joint joint, const gait::JointMotion& motion, scene::LinkBuoyancy b) {
    const int j = static_cast<int>(m.joints.size());
    joint.child_link = j + 1;
    link.parent_joint = j;
    b.link = j + 1;
    m.joints.push_back(std::move(joint));
    m.links.push_back(std::move(link));
    sc.joint_motions.push_back(motion);
    sc.link_buoyancy.push_back(b);
    return j + 1;
  };

  for (std::size_t j = 0; j < old.numJoints(); ++j) {
    const robot::Joint& oj = old.joints[j];
    const int k = leg_foot[j];
    if (k < 0) {
      robot::Joint copy = oj;
      copy.parent_link = new_link[static_cast<std::size_t>(oj.parent_link)];
      new_link[static_cast<std::size_t>(oj.child_link)] =
          add(old.links[static_cast<std::size_t>(oj.child_link)], copy, base.joint_motions[j],
              base.link_buoyancy[static_cast<std::size_t>(oj.child_link)]);
      if (const scene::LimbDragSpec* ld = limbDragOf(oj.child_link)) {
        scene::LimbDragSpec moved = *ld;
        moved.link = new_link[static_cast<std::size_t>(oj.child_link)];
        sc.limb_drag_segments.push_back(moved);
      }
      continue;
    }
    const int foot_link = base.feet[static_cast<std::size_t>(k)].link;
    const std::vector<int> chain = old.chainTo(foot_link);
    if (static_cast<int>(j) != chain[0]) continue;  // knee and ankle are rebuilt with the hip

    const auto hip = static_cast<std::size_t>(chain[0]), knee = static_cast<std::size_t>(chain[1]),
               ankle = static_cast<std::size_t>(chain[2]);
    const robot::Link& thigh = old.links[old.joints[hip].child_link];
    const robot::Link& calf = old.links[old.joints[knee].child_link];
    const scene::LinkBuoyancy& b_thigh = base.link_buoyancy[static_cast<std::size_t>(old.joints[hip].child_link)];
    const scene::LinkBuoyancy& b_calf = base.link_buoyancy[static_cast<std::size_t>(old.joints[knee].child_link)];
    const Vec3 p_knee = old.joints[knee].T_LpJ.translation(), p_ankle = old.joints[ankle].T_LpJ.translation();
    const double l_thigh = p_knee.norm(), l_calf = p_ankle.norm();
    const Vec3 d = p_knee / l_thigh;  // along the leg, in the thigh's (and calf's) frame
    if (!isPureTranslation(old.joints[knee].T_LpJ) || !p_ankle.normalized().isApprox(d, 1e-9))
      throw std::invalid_argument("withLinksPerHindLeg: the thigh and calf of '" +
                                  old.links[static_cast<std::size_t>(foot_link)].name + "' are not along one straight line");

    const double l = (l_thigh + l_calf) / (n - 1);
    robot::Link seg;
    seg.inertial.mass_kg = (thigh.inertial.mass_kg + calf.inertial.mass_kg) / (n - 1);
    seg.inertial.com_L = thigh.inertial.com_L.dot(d) / l_thigh * l * d;
    seg.inertial.inertia_com_L = thigh.inertial.inertia_com_L * (seg.inertial.mass_kg / thigh.inertial.mass_kg);
    scene::LinkBuoyancy seg_b;
    seg_b.volume_m3 = (b_thigh.volume_m3 + b_calf.volume_m3) / (n - 1);
    seg_b.centre_L = b_thigh.centre_L.dot(d) / l_thigh * l * d;
    seg_b.source = "generated";

    int parent = new_link[static_cast<std::size_t>(old.joints[hip].parent_link)];
    for (int s = 0; s < n - 1; ++s) {
      robot::Joint joint = old.joints[s == 0 ? hip : knee];
      gait::JointMotion motion = base.joint_motions[s == 0 ? hip : knee];
      if (s > 0) {
        if (n > 3) joint.name += "_" + std::to_string(s);
        joint.T_LpJ = robot::Pose::Identity();
        joint.T_LpJ.translation() = l * d;
        motion.offset_rad /= (n - 2);
        motion.amplitude_rad /= (n - 2);
      }
      joint.parent_link = parent;
      // Three links keep the paper leg's names; more are numbered segments of the thigh.
      seg.name = n == 3 ? (s == 0 ? thigh.name : calf.name) : thigh.name + "_segment_" + std::to_string(s);
      parent = add(seg, joint, motion, seg_b);
      // Each segment drags like the thigh's segment, over its own length along the leg.
      if (const scene::LimbDragSpec* ld = limbDragOf(old.joints[hip].child_link)) {
        scene::LimbDragSpec d_seg = *ld;
        d_seg.link = parent;
        d_seg.segment.start_L = Vec3::Zero();
        d_seg.segment.axis_L = d;
        d_seg.segment.length_m = l;
        sc.limb_drag_segments.push_back(d_seg);
      }
    }
    robot::Joint aj = old.joints[ankle];
    aj.T_LpJ.translation() = l * d;
    aj.parent_link = parent;
    new_link[static_cast<std::size_t>(foot_link)] =
        add(old.links[static_cast<std::size_t>(foot_link)], aj, base.joint_motions[ankle],
            base.link_buoyancy[static_cast<std::size_t>(foot_link)]);
  }
  for (scene::FootSpec& f : sc.feet) f.link = new_link[static_cast<std::size_t>(f.link)];
  return sc;
}

}  // namespace castor::bench
