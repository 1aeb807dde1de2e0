#pragma once
// Private to the scene loader: the bounds of a scene's numbers, each with the physical reason for
// its ends. Every number a scene gives is read within one of these (or a narrower range of its
// own), so that no value reaches the simulators whose arithmetic overflows, underflows or asks
// for hours of steps: a value outside is refused with the reason, exit status 2, where it would
// otherwise diverge (exit 3) or run for years. docs/scene_keys.md lists each key's bounds and a
// test holds the loader to it. The ends are wide: they refuse what no swimming robot castor can
// describe would have, not what an unusual one might.

#include "toml_section.hpp"

namespace castor::scene::detail::bounds {

// ---- time ----
inline Range timeStep() {
  return Range::within(1e-6, 0.1, "s",
                       "under 1 us a step resolves nothing the model has, whose fastest times are milliseconds; over 0.1 s "
                       "it resolves no gait");
}
inline Range duration() { return Range::upTo(0.0, 1e7, "s", "10^7 s is 116 days, past any swim the model describes"); }
inline Range instant() { return Range::within(0.0, 1e7, "s", "a time within 10^7 s, the longest run"); }
inline Range timeConstant() {
  return Range::within(1e-3, 1e7, "s",
                       "1 ms to 10^7 s: shorter than a step it acts as no filter, longer than any run as no decay");
}

// ---- rates ----
inline Range sampleRate() { return Range::upTo(0.0, 1e6, "Hz", "at most once a step, and a step is at least 1 us"); }
inline Range gaitFrequency() {
  return Range::upTo(0.0, 20.0, "Hz", "paddling swimmers stroke at 0.5 to 5 Hz; past 20 Hz the stroke is a vibration");
}
inline Range disturbanceFrequency() {
  return Range::upTo(0.0, 100.0, "Hz", "a gust that moves a swimming body is slower than 100 Hz");
}
inline Range servoBandwidth() {
  return Range::upTo(0.0, 1000.0, "Hz", "a joint servo's closed loop; no actuator follows faster than 1 kHz");
}
inline Range filterFrequency() { return Range::upTo(0.0, 1000.0, "Hz", "a command filter, at most as fast as a servo"); }

// ---- speeds and motion ----
inline Range waterSpeed() { return Range::within(-10.0, 10.0, "m/s", "10 m/s is twice the fastest tidal races"); }
inline Range bodySpeed() {
  return Range::within(-10.0, 10.0, "m/s", "10 m/s is 40 lengths a second of a 0.25 m swimmer, past any paddler");
}
inline Range speedLimit() {
  return Range::upTo(0.0, 100.0, "m/s", "a divergence threshold: 100 m/s is 20 times the fastest fish");
}
inline Range angularSpeedLimit() {
  return Range::upTo(0.0, 1e4, "rad/s", "a divergence threshold: 10^4 rad/s is 1,600 turns a second");
}
inline Range gravity() { return Range::within(-100.0, 100.0, "m/s^2", "within 10 g of the Earth's"); }

// ---- geometry ----
inline Range position() {
  return Range::within(-1e4, 1e4, "m", "within 10 km of the origin, where single-precision positions still resolve 1 mm");
}
inline Range linkPoint() { return Range::within(-10.0, 10.0, "m", "a point of a swimming robot lies within 10 m of its links"); }
inline Range direction() {
  return Range::within(-1e3, 1e3, "", "a direction: its length is divided out, and must not overflow when squared");
}
inline Range length() { return Range::upTo(0.0, 10.0, "m", "a limb or web of a swimming robot is shorter than 10 m"); }
inline Range area() { return Range::upTo(0.0, 10.0, "m^2", "a web or fin of a swimming robot is smaller than 10 m^2"); }
inline Range volume() { return Range::within(0.0, 1000.0, "m^3", "a link of a robot within 10 m displaces at most 1000 m^3"); }
inline Range depth() { return Range::within(-1e4, 1e4, "m", "within 10 km of the surface, deeper than any ocean"); }

// ---- water and loads ----
inline Range density() {
  return Range::within(500.0, 2000.0, "kg/m^3", "a liquid a robot swims in: fresh water 1000, sea water 1025, brines to 1300");
}
inline Range kinematicViscosity() {
  return Range::within(1e-8, 0.1, "m^2/s", "from liquid metals (mercury 1.1e-7) to heavy oils and honey (1e-2)");
}
inline Range force() { return Range::within(-1e4, 1e4, "N", "10 kN tows a 1 t vehicle at 10 m/s^2"); }
inline Range fitCoefficient() {
  return Range::within(-1e4, 1e4, "", "each term of a hull's fit, in N, N s/m or N s^2/m^2, stays under 10 kN at 1 m/s");
}
inline Range damping() {
  return Range::within(0.0, 1e6, "", "10^6 N s/m or N m s/rad would hold any hull castor can model still in the water");
}
inline Range addedMass() {
  return Range::within(0.0, 1e4, "", "10^4 kg or kg m^2 is the water around a 10 m hull; a robot's is far less");
}
inline Range forceCoefficient() {
  return Range::within(0.0, 10.0, "", "a drag coefficient: a flat plate's is 2, the bluffest shapes stay under 3");
}
inline Range liftCoefficient() { return Range::within(-10.0, 10.0, "", "a lift coefficient: foils stall below 2 in magnitude"); }
inline Range mass() { return Range::within(-1e4, 1e4, "kg", "a weight or float of at most 10 t"); }

// ---- sensors and control ----
inline Range gyroNoise() {
  return Range::within(0.0, 1.0, "rad/s/sqrt(Hz)", "1 rad/s/sqrt(Hz) is 4,000 times a consumer MEMS gyroscope's noise");
}
inline Range gyroBias() {
  return Range::within(0.0, 1.0, "rad/s", "1 rad/s is 50,000 times a consumer MEMS gyroscope's bias instability");
}
inline Range accelNoise() {
  return Range::within(0.0, 10.0, "m/s^2/sqrt(Hz)", "10 m/s^2/sqrt(Hz) is 6,000 times a consumer MEMS accelerometer's noise");
}
inline Range accelBias() {
  return Range::within(0.0, 10.0, "m/s^2", "10 m/s^2 (1 g) is 25,000 times a consumer MEMS accelerometer's bias instability");
}
inline Range depthNoise() { return Range::within(0.0, 100.0, "m", "a depth sensor reads to better than 100 m"); }
inline Range gain() { return Range::within(0.0, 1e4, "", "a gain per unit error; past 10^4 the loop only chatters"); }
inline Range controlOutputLimit() {
  return Range::upTo(0.0, 10.0, "", "the output is an amplitude scale or a hip bias in rad, both of order 1");
}
inline Range slewRate() { return Range::upTo(0.0, 1e4, "per s", "a command's slew rate, at most 10^4 of its units a second"); }

}  // namespace castor::scene::detail::bounds
