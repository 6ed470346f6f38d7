hempdem: 1
name: shear_box_fibre
materials:
  ground_fibre: {density: 1480 kg/m^3, kn: 5e4 N/m}
contacts:
  - {between: [ground_fibre, ground_fibre], model: linear}
  - between: [ground_fibre, box_steel]
    model: "hertz_mindlin"
machine:
  plugin: shear_box
  params:
    kn: 5e4
