# The presets: YAML only (their schema is run/'s RunConfig).
install(FILES basic.yaml complex.yaml complex_indoor.yaml DESTINATION share/trackgym/configs)
