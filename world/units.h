// The one boundary between SI units (everywhere outside world/) and Box2D's units.
// Box2D 2.4 is tuned for bodies of 0.1-10 units (linear slop 0.005 units): a 40 mm Swima in
// metres would sit below that, so the Box2D world runs in centimetres and grams.
#pragma once

namespace swima::world::units {

constexpr double kBox2dUnitsPerMetre = 100.0;  // 1 Box2D length unit = 1 cm
constexpr double kBox2dMassPerKg = 1000.0;     // 1 Box2D mass unit = 1 g

constexpr double ToBox2dLength(double m) {
  return m * kBox2dUnitsPerMetre;
}
constexpr double FromBox2dLength(double u) {
  return u / kBox2dUnitsPerMetre;
}
constexpr double ToBox2dMass(double kg) {
  return kg * kBox2dMassPerKg;
}
// force: N = kg m / s^2 -> g cm / s^2
constexpr double ToBox2dForce(double n) {
  return n * kBox2dMassPerKg * kBox2dUnitsPerMetre;
}
// torque: N m -> g cm^2 / s^2
constexpr double ToBox2dTorque(double nm) {
  return nm * kBox2dMassPerKg * kBox2dUnitsPerMetre * kBox2dUnitsPerMetre;
}
// moment of inertia: kg m^2 -> g cm^2
constexpr double ToBox2dInertia(double kgm2) {
  return kgm2 * kBox2dMassPerKg * kBox2dUnitsPerMetre * kBox2dUnitsPerMetre;
}

}  // namespace swima::world::units
