robot: panda
