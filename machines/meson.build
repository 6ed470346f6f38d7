foreach machine : machine_names
  subdir(machine)
endforeach
