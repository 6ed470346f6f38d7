foreach model : contact_model_names
  subdir(model)
endforeach
