// energy equation: placeholder until the heat fields land
