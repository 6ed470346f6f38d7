# Thesis ch. 6 (SWECO XS40 vibratory separator), a quick reduced run of Mixture 1:
# under a minute on 2 cores. See ch6_separator.yaml for the scalings and docs/machines.md
# ("vibratory_separator") for the machine. Reduced further than the full run: a
# 0.4 m body instead of the XS40's 40 in, 10 % of the 100 g sample (10 g: no Core A,
# whose 1.4 g pieces need 17 g of feed to get one), 0.45 s of vibration after a 0.15 s
# drop, report times 0.2 s and 0.45 s standing in for the thesis's 1.5 min and 3 min.
#
# Measured (2026-12-14, 2 threads on a loaded machine, 43 s wall): 861 balls, 26 clumps,
# dt = 1.67e-6 s, 359,228 steps; feed 9.8 g (chaff 2.4 g; 25 Fibre A, 11 Fibre B,
# 17 fibre-chaff strings, 2 Core B, 2 core-chaff blocks, 56 chaff balls, no Core A);
# passed 40.9 % at 0.2 s and 55.1 % at 0.45 s (thesis Mixture 1: 33 % after 3 min),
# eta = passed / chaff 166 % and 223 % (thesis 127 %); long pieces are 60 % of what
# passed (Fibre A 36 % of its feed passed, Fibre B 73 %, Core B 50 %; fibre chaff
# 100 %, core chaff 76 %). The gyratory reading throws pieces at 6.3 g: long pieces
# jump, stand up and pass end first, and nothing entangles. The same run with
# `--set machine.params.motion=thesis` (the literal eq. 6.4-6.6: a 31 um motion) passes
# 41.8 % by 0.2 s and 42.2 % by 0.45 s (eta 171 %, long share 41 %): nearly all of it
# during the drop (randomly oriented pieces falling end first: Fibre B 55 %, Core B
# 50 %, Fibre A 8 %), so the drop height and orientation matter as much as the motion.
# The other mixtures (`--set machine.params.mixture=2`, `=3`; gyratory, 39-50 s each):
#   mixture | passed at 0.2 s / 0.45 s | eta at 0.45 s | long share | thesis (3 min)
#   1       | 40.9 % / 55.1 %          | 223 %         | 60 %       | 33 %, 127 %
#   2       | 30.9 % / 41.8 %          | 291 %         | 66 %       | 27 % (16 % at 1.5 min), 168 %
#   3       | 59.7 % / 66.0 %          | 186 %         | 46 %       | about 33 %, 91 %
# The order of eta (2 > 1 > 3) and Mixture 2 passing least are the thesis's; the
# levels are higher: more long pieces pass (the drop onto the screen, a throw of 6.3 g,
# no entanglement).
hempdem: 1
name: ch6_separator_quick
seed: 1
materials:
  fibre: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0, damping_normal: 0.2}
  core: {density: 1480 kg/m^3, kn: 8e4 N/m, ks: 8e4 N/m, friction: 1.0, damping_normal: 0.2}
  steel: {friction: 0.5}
contacts:
  - {between: [fibre, fibre], model: linear}
  - {between: [fibre, core], model: linear}
  - {between: [core, core], model: linear}
  - {between: [fibre, steel], model: linear}
  - {between: [core, steel], model: linear}
bonds:
  core: {model: parallel_bond, params: {kn: 2.5e9 Pa/m, ks: 2.5e9 Pa/m,
         tensile_strength: 2.2 MPa, shear_strength: 2.2 MPa, radius_multiplier: 1}}
solver:
  timestep: auto
  safety: 0.3
  gravity: [0, 0, -9.81 m/s^2]
  duration: 0.6 s
machine:
  plugin: vibratory_separator
  params:
    diameter: 0.4 m
    height: 0.3 m
    opening: 20 mm
    wire_diameter: 1 mm
    motor_speed: 1200 rpm
    motion: gyratory
    amplitude_horizontal: 3.9 mm
    amplitude_vertical: 3.9 mm
    lead_angle: 35 deg
    settle_time: 0.15 s
    wall_material: steel
    fibre_material: fibre
    core_material: core
    mixture: 1
    total_mass: 100 g
    mass_scale: 0.1
    fibre_diameter: 2 mm
    fibre_as: clump
    core_as: clump            # cluster + core_bond: core for the thesis's bonded cores
    chaff_ball_min: 2 mm
    chaff_ball_max: 4 mm
    feed_radius: 0.12 m
    feed_height: 50 mm
    report_times: [0.2 s, 0.45 s]
output:
  dir: out/ch6_separator_quick
  history_every: 0.01 s
