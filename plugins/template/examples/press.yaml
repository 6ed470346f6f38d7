# The template's example: 100 balls settle in a 10 mm x 10 mm box and a lid
# presses them to 5 % strain. Both plugins come from this project:
#   contact model linear_rolling  (contact_models/linear_rolling/)
#   machine       lid_press       (machines/lid_press/)
# Run it from the template folder after `meson setup build && ninja -C build`:
#   hempdem run examples/press.yaml --out out/press
hempdem: 1
name: press
plugins: [../build]          # relative to this file: the template's build directory
materials:
  grain: {density: 1480 kg/m^3, kn: 1e4 N/m, ks: 1e4 N/m, friction: 0.5,
          restitution: 0.5, rolling_friction: 0.05}
  steel: {friction: 0.0}     # no kn/ks: rigid; frictionless sides (no Janssen arching)
contacts:
  - {between: [grain, grain], model: linear_rolling}
  - {between: [grain, steel], model: linear_rolling}
solver:
  timestep: auto
  damping: {local: 0.7}
  gravity: [0, 0, -9.81 m/s^2]
  duration: 1 s              # an upper bound: lid_press stops at max_strain
machine:
  plugin: lid_press
  params:
    box: {lo: [-5 mm, -5 mm, 0], hi: [5 mm, 5 mm, 16 mm]}
    count: 100
    radius: 1 mm
    material: grain
    wall_material: steel
    settle: 0.05 s
    settle_speed: 0.01 m/s
    approach_speed: 0.5 m/s
    speed: 0.02 m/s
    max_strain: 0.05
histories:                   # lid.force, lid.stress and lid.strain are always recorded
  - {name: floor_force, quantity: wall.force, wall: floor, component: z}
  - {name: ek, quantity: energy.kinetic}
output: {dir: out/press, history_every: 0.0005 s}
