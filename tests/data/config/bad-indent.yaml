machine:
  plugin: shear_box
 params:
    kn: 5e4
