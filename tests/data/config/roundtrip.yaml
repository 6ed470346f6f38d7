# comments are not kept, everything else is
hempdem: 1
name: "shear: box # 1"
plain_with_colon: a:b
hash_inside: 'not # a comment'
single: 'it''s'
empty_string: ""
null_value: ~
also_null:
quoted_null: "~"
quoted_number: "5e4"
empty_map: {}
empty_list: []
unicode: "µm – ünïcödé ✓ 日本"
unicode_plain: 35 °
"quoted key": 1
"~": a tilde key
"<<": not a merge key
multi_line: |
  line one
  line two: with colon
folded: >
  folded
  text
materials:
  ground_fibre: {density: 1480 kg/m^3, kn: 5e4 N/m, friction: 1.0}
  box_steel: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.0}
contacts:
  - {between: [ground_fibre, ground_fibre], model: linear}
  - between: [ground_fibre, box_steel]
    model: linear
    params: {}
solver:
  gravity: [0, 0, -9.81 m/s^2]
  damping: {local: 0.7}
nested: [[1, 2], [3, [4, {x: y, z: [a, "b, c", '[d]']}]], [], {}]
list_of_maps:
  - a: 1
    b: [x, "y: z", "#w"]
  - c: {d: {e: {f: g}}}
sweep:
  machine.params.normal_stress: [44.3 kPa, 67.8 kPa, 91.3 kPa]
