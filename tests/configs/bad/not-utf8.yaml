# expect: incomplete UTF-8 octet sequence
# at: 4:10
hempdem: 1
name: café
