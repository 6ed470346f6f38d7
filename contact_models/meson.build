# each model's compiler arguments beyond the project's, by name (tests/isa builds
# baseline copies with the same ones)
contact_model_args = {}
foreach model : contact_model_names
  subdir(model)
endforeach
