#pragma once
// The water a scene asks for, as the loads both simulators apply (castor/hydro/water_loads.hpp):
// [feet.*] with hydro.feet (and as webs with added mass with hydro.foot_added_mass), [limb_drag]
// with hydro.limb_drag, [links.*] volumes with hydro.buoyancy, [body] (CFD fit and damping with
// hydro.body, tow force always, added mass with hydro.added_mass, its Munk wrench with
// hydro.munk_moment too) and [fluid].

#include "castor/hydro/water_loads.hpp"
#include "castor/scene/scene.hpp"

namespace castor::scene {

hydro::WaterLoads waterLoads(const Scene& scene);

}  // namespace castor::scene
