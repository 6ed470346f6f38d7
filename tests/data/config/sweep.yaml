hempdem: 1
machine:
  plugin: shear_box
  params:
    speed: 500 rpm
    normal_stress: 1 kPa
sweep:
  machine.params.normal_stress: [44.3 kPa, 67.8 kPa, 91.3 kPa]
  machine.params.speed: [1000 rpm, 2000 rpm]
