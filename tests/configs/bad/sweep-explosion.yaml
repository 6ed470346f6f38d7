# expect: more than 10000 members
# at: 23:3
hempdem: 1
name: base
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}
  steel: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.0}
contacts:
  - {between: [grain, grain], model: linear}
  - {between: [grain, steel], model: linear}
solver:
  damping: {local: 0.7}
  gravity: [0, 0, -9.81 m/s^2]
  duration: 0.02 s
machine:
  plugin: scene
  params:
    walls:
      - {name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
    balls:
      - {position: [0, 0, 1 mm], radius: 1 mm, material: grain}
sweep:
  solver.damping.local: [0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16, 0.17, 0.18, 0.19, 0.2, 0.21, 0.22, 0.23, 0.24, 0.25, 0.26, 0.27, 0.28, 0.29, 0.3, 0.31, 0.32, 0.33, 0.34, 0.35, 0.36, 0.37, 0.38, 0.39, 0.4, 0.41, 0.42, 0.43, 0.44, 0.45, 0.46, 0.47, 0.48, 0.49]
  solver.duration: [1 ms, 2 ms, 3 ms, 4 ms, 5 ms, 6 ms, 7 ms, 8 ms, 9 ms, 10 ms, 11 ms, 12 ms, 13 ms, 14 ms, 15 ms, 16 ms, 17 ms, 18 ms, 19 ms, 20 ms, 21 ms, 22 ms, 23 ms, 24 ms, 25 ms, 26 ms, 27 ms, 28 ms, 29 ms, 30 ms, 31 ms, 32 ms, 33 ms, 34 ms, 35 ms, 36 ms, 37 ms, 38 ms, 39 ms, 40 ms, 41 ms, 42 ms, 43 ms, 44 ms, 45 ms, 46 ms, 47 ms, 48 ms, 49 ms, 50 ms]
  seed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49]
  name: [n0, n1, n2, n3, n4, n5, n6, n7, n8, n9, n10, n11, n12, n13, n14, n15, n16, n17, n18, n19, n20, n21, n22, n23, n24, n25, n26, n27, n28, n29, n30, n31, n32, n33, n34, n35, n36, n37, n38, n39, n40, n41, n42, n43, n44, n45, n46, n47, n48, n49]
output:
  history_every: 10
