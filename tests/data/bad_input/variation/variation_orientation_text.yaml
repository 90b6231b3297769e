# Variation of mbm's built-in box scene (the original's variation format): the whole box
# moves up to 5 cm and turns up to 0.3 rad about the vertical; the can moves up to 8 cm
# either way on the box floor.
- names: ["World"]
  position: [0.05, 0.05, 0]
  orientation: [0, zero, 0.3]
  type: "uniform"
- names: ["can"]
  position: [0.08, 0.08, 0]
  orientation: [0, 0, 0]
  type: "uniform"
