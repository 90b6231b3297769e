# A simulated depth camera (the original's camera config format): focal lengths (pixels),
# image size (pixels) and depth range (m).
focal_length_x: 550.0
focal_length_y: 550.0
width: 1000000000
height: 480
z_near: 0.01
z_far: 10.0
