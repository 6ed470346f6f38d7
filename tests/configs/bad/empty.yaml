# expect: an experiment file is a map
# at: 1:1
